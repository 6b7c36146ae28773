// Vulkan entry point of the tracer: binds the buffers to the names the kernel
// reads (the same macros cpu_ref/kernel_prelude.h defines for C++) and runs
// render_pixel once per pixel of the tile given in push constants.
#version 450
#extension GL_GOOGLE_include_directive : require

#include "gpu_layout/gpu_layout.h"
#include "vulkan/trace_bindings.h"

layout(local_size_x = kWorkgroupSizeX, local_size_y = kWorkgroupSizeY, local_size_z = 1) in;

// log2 of the elements per chunk; the host sets it from maxStorageBufferRange
// (tests force tiny chunks to exercise the split).
layout(constant_id = kSpecChunkShift) const uint kChunkShift = 20u;

layout(std430, set = 0, binding = kBindingFrame) readonly buffer FrameBlock {
  FrameParams frame_params;
};
layout(std430, set = 0, binding = kBindingNodes) readonly buffer NodeChunk {
  BvhNode v[];
} node_chunks[kMaxChunks];
layout(std430, set = 0, binding = kBindingTriGeom) readonly buffer TriGeomChunk {
  TriGeom v[];
} tri_geom_chunks[kMaxChunks];
layout(std430, set = 0, binding = kBindingTriShade) readonly buffer TriShadeChunk {
  TriShade v[];
} tri_shade_chunks[kMaxChunks];
layout(std430, set = 0, binding = kBindingMaterials) readonly buffer MaterialBlock {
  Material materials[];
};
layout(std430, set = 0, binding = kBindingLights) readonly buffer LightBlock {
  Light lights[];
};
layout(std430, set = 0, binding = kBindingSamples) readonly buffer SampleBlock {
  vec2 sample_offsets[];
};
layout(std430, set = 0, binding = kBindingPixels) writeonly buffer PixelBlock {
  PixelOut pixels[];
};
layout(std430, set = 0, binding = kBindingRays) writeonly buffer RayBlock {
  uint pixel_rays[];
};
layout(push_constant) uniform TileBlock {
  TileParams tile;
};

// Element i of a chunked array: chunk i >> kChunkShift, slot i & mask. The
// chunk is picked with constant indices only, so no descriptor-indexing
// feature is needed; when a scene fits one chunk the branch is uniform.
#define SMOOTHRT_CHUNKED_READ(T, name, chunks)       \
  T name(uint i) {                                   \
    uint c = i >> kChunkShift;                       \
    uint j = i & ((1u << kChunkShift) - 1u);         \
    if (c == 0u) return chunks[0].v[j];              \
    if (c == 1u) return chunks[1].v[j];              \
    if (c == 2u) return chunks[2].v[j];              \
    if (c == 3u) return chunks[3].v[j];              \
    if (c == 4u) return chunks[4].v[j];              \
    if (c == 5u) return chunks[5].v[j];              \
    if (c == 6u) return chunks[6].v[j];              \
    return chunks[7].v[j];                           \
  }
SMOOTHRT_CHUNKED_READ(BvhNode, read_node, node_chunks)
SMOOTHRT_CHUNKED_READ(TriGeom, read_tri_geom, tri_geom_chunks)
SMOOTHRT_CHUNKED_READ(TriShade, read_tri_shade, tri_shade_chunks)
#undef SMOOTHRT_CHUNKED_READ

// The kernel's vocabulary (cpu_ref/kernel_prelude.h is the C++ twin). GLSL
// has `precise` itself; the kernel context is the global bindings above.
#define IN(T) in T
#define OUT(T) out T
#define INOUT(T) inout T
#define KCTX_DECL
#define KCTX
#define FRAME frame_params
#define NODE(i) read_node(i)
#define TRI_GEOM(i) read_tri_geom(i)
#define TRI_SHADE(i) read_tri_shade(i)
#define MATERIAL(i) materials[i]
#define LIGHT(i) lights[i]
#define SAMPLE(i) sample_offsets[i]

#include "kernel/render_pixel.glsl"

void main() {
  uvec2 local_px = gl_GlobalInvocationID.xy;
  if (local_px.x >= tile.width || local_px.y >= tile.height) {
    return;
  }
  uint rays;
  PixelOut p = render_pixel(tile.x0 + local_px.x, tile.y0 + local_px.y, rays);
  // The output buffers hold this tile only (bound at a dynamic offset).
  uint slot = local_px.y * tile.width + local_px.x;
  pixels[slot] = p;
  pixel_rays[slot] = rays;
}
