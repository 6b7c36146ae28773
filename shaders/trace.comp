// Vulkan entry point of the tracer: binds the buffers to the names the kernel
// reads (the same macros cpu_ref/kernel_prelude.h defines for C++) and runs
// render_pixel once per pixel of the tile given in push constants.
#version 450
#extension GL_GOOGLE_include_directive : require

#include "gpu_layout/gpu_layout.h"
#include "vulkan/trace_bindings.h"

layout(local_size_x = kWorkgroupSizeX, local_size_y = kWorkgroupSizeY, local_size_z = 1) in;

// log2 of the elements per chunk; the host sets it from maxTexelBufferElements
// (tests force tiny chunks to exercise the split).
layout(constant_id = kSpecChunkShift) const uint kChunkShift = 20u;
// Chunks the scene uses (1 to kMaxChunks): branches for the others fold away.
layout(constant_id = kSpecChunkCount) const uint kChunkCount = 1u;
// FrameParams.mode, fixed per pipeline: a primary-ray pipeline has no
// shading code, which llvmpipe would otherwise run under an empty mask.
layout(constant_id = kSpecMode) const uint kFrameMode = kModeColor;
// --gpu-math exact|native, and SMOOTHRT_VK_IMPRECISE (kernel/math.glsl).
layout(constant_id = kSpecExactMath) const bool kExactMath = true;
layout(constant_id = kSpecImpreciseUlps) const uint kImpreciseUlps = 0u;
// The scene's leaf kinds (kLeafKind* bits).
layout(constant_id = kSpecLeafKinds) const uint kLeafKinds = kLeafKindsAll;
// A later round of dispatches (each pixel resumes its saved state), or the first.
layout(constant_id = kSpecResumeRound) const bool kResumeRound = false;
layout(constant_id = kSpecExactCheck) const bool kExactCheck = true;

layout(set = 0, binding = kBindingFrame) uniform usamplerBuffer frame_texels;
// The frame, read once per invocation (main): the kernel reads FRAME fields in
// a dozen places, and each read of the texels is a gather.
FrameParams g_frame;
layout(set = 0, binding = kBindingNodes) uniform usamplerBuffer node_texels[kMaxChunks];
layout(set = 0, binding = kBindingTriGeom) uniform usamplerBuffer tri_geom_texels[kMaxChunks];
layout(set = 0, binding = kBindingTriShade) uniform usamplerBuffer tri_shade_texels[kMaxChunks];
layout(set = 0, binding = kBindingPatches) uniform usamplerBuffer patch_texels[kMaxChunks];
layout(set = 0, binding = kBindingSubPatches) uniform usamplerBuffer sub_patch_texels[kMaxChunks];
layout(set = 0, binding = kBindingMaterials) uniform usamplerBuffer material_texels;
layout(set = 0, binding = kBindingLights) uniform usamplerBuffer light_texels;
layout(set = 0, binding = kBindingSamples) uniform usamplerBuffer sample_texels;
// PixelOut and PixelState as their 16-byte words (trace_pixel_words.glsl):
// llvmpipe (Mesa 22) stores and loads a storage buffer in a loop over the
// lanes, a branch per lane, for every store or load instruction, and a vec3
// field and the scalar after it took two instructions where one uvec4 takes one.
layout(std430, set = 0, binding = kBindingPixels) writeonly buffer PixelBlock {
  uvec4 pixel_words[];
};
// Where each pixel of the tile stands between dispatches (kernel/render_pixel.glsl).
layout(std430, set = 0, binding = kBindingStates) buffer StateBlock {
  uvec4 state_words[];
};
// Pixels of this round left unfinished, and pixels a device limit broke.
layout(std430, set = 0, binding = kBindingStatus) buffer StatusBlock {
  uint unfinished_pixels;
  uint broken_pixels;
};
layout(push_constant) uniform TileBlock {
  TileParams tile;
};

// Texel `k` of element i of a chunked array: chunk i >> kChunkShift, element
// i & mask there. Chunks are picked with constant indices only, so no
// descriptor-indexing feature is needed.
#define SMOOTHRT_CHUNKED_FETCH(name, texels, per_element)                  \
  uvec4 name(uint i, uint k) {                                             \
    uint c = i >> kChunkShift;                                             \
    int t = int((i & ((1u << kChunkShift) - 1u)) * per_element + k);      \
    if (kChunkCount <= 1u || c == 0u) return texelFetch(texels[0], t);     \
    if (kChunkCount <= 2u || c == 1u) return texelFetch(texels[1], t);     \
    if (kChunkCount <= 3u || c == 2u) return texelFetch(texels[2], t);     \
    if (kChunkCount <= 4u || c == 3u) return texelFetch(texels[3], t);     \
    if (kChunkCount <= 5u || c == 4u) return texelFetch(texels[4], t);     \
    if (kChunkCount <= 6u || c == 5u) return texelFetch(texels[5], t);     \
    if (kChunkCount <= 7u || c == 6u) return texelFetch(texels[6], t);     \
    return texelFetch(texels[7], t);                                       \
  }
SMOOTHRT_CHUNKED_FETCH(fetch_node, node_texels, kNodeTexels)
SMOOTHRT_CHUNKED_FETCH(fetch_tri_geom, tri_geom_texels, kTriGeomTexels)
SMOOTHRT_CHUNKED_FETCH(fetch_tri_shade, tri_shade_texels, kTriShadeTexels)
SMOOTHRT_CHUNKED_FETCH(fetch_patch_texel, patch_texels, 1u)
SMOOTHRT_CHUNKED_FETCH(fetch_sub_patch, sub_patch_texels, kSubPatchTexels)
#undef SMOOTHRT_CHUNKED_FETCH

// The structs of gpu_layout.h rebuilt from their texels, bit for bit.
WideNode read_node(uint i) {
  WideNode n;
  n.lo_x = uintBitsToFloat(fetch_node(i, 0u));
  n.hi_x = uintBitsToFloat(fetch_node(i, 1u));
  n.lo_y = uintBitsToFloat(fetch_node(i, 2u));
  n.hi_y = uintBitsToFloat(fetch_node(i, 3u));
  n.lo_z = uintBitsToFloat(fetch_node(i, 4u));
  n.hi_z = uintBitsToFloat(fetch_node(i, 5u));
  n.child = fetch_node(i, 6u);
  uvec4 tail = fetch_node(i, 7u);
  n.up = tail.x;
  n.child_count = tail.y;
  n.order_lo = tail.z;
  n.order_hi = tail.w;
  return n;
}
TriGeom read_tri_geom(uint i) {
  uvec4 a = fetch_tri_geom(i, 0u);
  uvec4 b = fetch_tri_geom(i, 1u);
  uvec4 c = fetch_tri_geom(i, 2u);
  return TriGeom(uintBitsToFloat(a.xyz), a.w, uintBitsToFloat(b.xyz), b.w,
                 uintBitsToFloat(c.xyz), c.w);
}
TriShade read_tri_shade(uint i) {
  uvec4 a = fetch_tri_shade(i, 0u);
  uvec4 b = fetch_tri_shade(i, 1u);
  uvec4 c = fetch_tri_shade(i, 2u);
  return TriShade(uintBitsToFloat(a.xyz), uintBitsToFloat(a.w), uintBitsToFloat(b.xyz),
                  uintBitsToFloat(b.w), uintBitsToFloat(c.xyz), uintBitsToFloat(c.w));
}

FrameParams read_frame_params() {
  uvec4 w[kFrameTexels];
  for (uint k = 0u; k < kFrameTexels; ++k) {
    w[k] = texelFetch(frame_texels, int(k));
  }
  FrameParams f;
  f.cam_eye = uintBitsToFloat(w[0].xyz);
  f.width = w[0].w;
  f.cam_forward = uintBitsToFloat(w[1].xyz);
  f.height = w[1].w;
  f.cam_right = uintBitsToFloat(w[2].xyz);
  f.spp = w[2].w;
  f.cam_up = uintBitsToFloat(w[3].xyz);
  f.max_bounces = w[3].w;
  f.background = uintBitsToFloat(w[4].xyz);
  f.light_count = w[4].w;
  f.ambient = uintBitsToFloat(w[5].xyz);
  f.mode = w[5].w;
  f.tan_half_vfov = uintBitsToFloat(w[6].x);
  f.aspect = uintBitsToFloat(w[6].y);
  f.node_count = w[6].z;
  f.tri_count = w[6].w;
  f.sub_patch_count = w[7].x;
  f.bvh_width = w[7].y;
  f.pad1 = w[7].z;
  f.pad2 = w[7].w;
  return f;
}

Material read_material(uint i) {
  int t = int(i * kMaterialTexels);
  uvec4 a = texelFetch(material_texels, t);
  uvec4 b = texelFetch(material_texels, t + 1);
  uvec4 c = texelFetch(material_texels, t + 2);
  return Material(uintBitsToFloat(a.xyz), a.w, uintBitsToFloat(b.xyz), uintBitsToFloat(b.w),
                  uintBitsToFloat(c.xyz), uintBitsToFloat(c.w));
}
Light read_light(uint i) {
  int t = int(i * kLightTexels);
  uvec4 a = texelFetch(light_texels, t);
  uvec4 b = texelFetch(light_texels, t + 1);
  return Light(uintBitsToFloat(a.xyz), a.w, uintBitsToFloat(b.xyz), uintBitsToFloat(b.w));
}
vec2 read_sample(uint i) {
  uvec4 a = texelFetch(sample_texels, int(i / kSamplesPerTexel));
  return uintBitsToFloat(i % kSamplesPerTexel == 0u ? a.xy : a.zw);
}

SubPatch read_sub_patch(uint i) {
  uvec4 a = fetch_sub_patch(i, 0u);
  return SubPatch(a.x, uintBitsToFloat(a.y), uintBitsToFloat(a.z), uintBitsToFloat(a.w));
}
// Texel k of patch p's PatchGeom: the header is texels 0-1, the points 2-17,
// the normals 18-23.
vec4 patch_texel(uint p, uint k) {
  return uintBitsToFloat(fetch_patch_texel(p * kPatchTexels + k, 0u));
}
PatchHeader read_patch_header(uint p) {
  uvec4 a = fetch_patch_texel(p * kPatchTexels, 0u);
  uvec4 b = fetch_patch_texel(p * kPatchTexels + 1u, 0u);
  return PatchHeader(a.x, a.y, a.z, a.w, uintBitsToFloat(b.x), uintBitsToFloat(b.y),
                     uintBitsToFloat(b.z), b.w);
}
PatchPoints read_patch_points(uint p) {
  PatchPoints q;
  for (uint k = 0u; k < 16u; ++k) {
    q.p[k] = patch_texel(p, 2u + k);
  }
  return q;
}
PatchNormals read_patch_normals(uint p) {
  PatchNormals n;
  for (uint k = 0u; k < 6u; ++k) {
    n.n[k] = patch_texel(p, 18u + k);
  }
  return n;
}

// The kernel's vocabulary (cpu_ref/kernel_prelude.h is the C++ twin). GLSL
// has `precise` itself; the kernel context is the global bindings above.
#define IN(T) in T
#define OUT(T) out T
#define INOUT(T) inout T
#define KCTX_DECL
#define KCTX
#define FRAME g_frame
#define FRAME_MODE kFrameMode
#define NODE(i) read_node(i)
#define NODE_UP(i) fetch_node(i, 7u).x
#define TRI_GEOM(i) read_tri_geom(i)
#define TRI_SHADE(i) read_tri_shade(i)
#define SUB_PATCH(i) read_sub_patch(i)
#define PATCH_HEADER(i) read_patch_header(i)
#define PATCH_POINTS(i) read_patch_points(i)
#define PATCH_NORMALS(i) read_patch_normals(i)
#define MATERIAL(i) read_material(i)
#define LIGHT(i) read_light(i)
#define SAMPLE(i) read_sample(i)
#define K_NATIVE_SQRT(x) sqrt(x)
#define K_OCTANT_ORDER(node, octant) octant_order(node, octant)
#define K_NODE_PLANE(n, lo, hi, upper) ((upper) == 0u ? (n).lo : (n).hi)
// Four lanes at once, each lane exactly its scalar form: a * s - t, a - b,
// a * s and acc + a * s unfused, a < b ? a : b, a > b ? a : b (mix with a
// bvec selects, it does not blend), and a mask of a <= b.
#define K_MUL_SUB4(a, s, t) k_mul_sub4(a, s, t)
#define K_SUB4(a, b) k_sub4(a, b)
#define K_SCALE4(a, s) k_scale4(a, s)
#define K_ADD_SCALED4(acc, a, s) k_add_scaled4(acc, a, s)
#define K_MIN4(a, b) mix(b, a, lessThan(a, b))
#define K_MAX4(a, b) mix(b, a, greaterThan(a, b))
#define K_LE_MASK4(a, b) k_le_mask4(a, b)
vec4 k_mul_sub4(vec4 a, vec4 s, vec4 t) {
  precise vec4 r = a * s - t;
  return r;
}
vec4 k_sub4(vec4 a, vec4 b) {
  precise vec4 r = a - b;
  return r;
}
vec4 k_scale4(vec4 a, float s) {
  precise vec4 r = a * s;
  return r;
}
vec4 k_add_scaled4(vec4 acc, vec4 a, float s) {
  precise vec4 r = acc + a * s;
  return r;
}
uint k_le_mask4(vec4 a, vec4 b) {
  bvec4 le = lessThanEqual(a, b);
  return (le.x ? 1u : 0u) | (le.y ? 2u : 0u) | (le.z ? 4u : 0u) | (le.w ? 8u : 0u);
}
#define K_ORDERED_HITS(slot_hits, order) ordered_hits(slot_hits, order)
#define K_POSITIONS_AFTER(order, slot) positions_after(order, slot)
#define BUFFER_REF(T) T
#define K_CHILD(children, node_index, slot) (children)[slot]
#define K_LOWEST_BIT(m) uint(findLSB(m))
// llvmpipe reads the node whether or not a lane has it kept, as it runs both
// sides of the `if`, and keeping it made twelve more values live across the
// walk's loops (traverse.glsl).
#define K_KEEP_NODE false
// A select here, both sides run anyway: nothing to win (traverse.glsl).
#define K_GUESS_FIRST false
// Every dispatch has a budget (llvmpipe's loop limit, render_pixel.glsl).
#define K_BUDGETED true
#define K_LIKELY(c) (c)
#define K_EXACT_MATH kExactMath
#define K_EXACT_CHECK kExactCheck
#define K_HAS_TRIANGLES ((kLeafKinds & kLeafKindTriangles) != 0u)
#define K_HAS_SUB_PATCHES ((kLeafKinds & kLeafKindSubPatches) != 0u)
#define K_HAS_QUAD_PATCHES ((kLeafKinds & kLeafKindQuadPatches) != 0u)
#define K_HAS_TRI_PATCHES ((kLeafKinds & kLeafKindTriPatches) != 0u)
#define K_IMPRECISE_ULPS kImpreciseUlps

#include "kernel/render_pixel.glsl"

#include "trace_pixel_words.glsl"

void main() {
  // Invocation i of the 8x8 workgroup takes pixel (4 (v & 1) + (i & 3),
  // 2 (v >> 1) + ((i >> 2) & 1)), v = i >> 3: each eight consecutive
  // invocations (one llvmpipe vector) a 4x2 block rather than a row of 8.
  uint i = gl_LocalInvocationIndex;
  uint v = i >> 3u;
  uvec2 in_group = uvec2(4u * (v & 1u) + (i & 3u), 2u * (v >> 1u) + ((i >> 2u) & 1u));
  uvec2 local_px = gl_WorkGroupID.xy * uvec2(kWorkgroupSizeX, kWorkgroupSizeY) + in_group;
  if (local_px.x >= tile.width || local_px.y >= tile.height) {
    return;
  }
  g_frame = read_frame_params();
  // The buffers hold this tile only (bound at a dynamic offset).
  uint slot = local_px.y * tile.width + local_px.x;
  PixelState st;
  if (!kResumeRound) {
    st = begin_pixel(tile.x0 + local_px.x, tile.y0 + local_px.y);
  } else {
    if (stored_phase(slot) >= kPhaseDone) {
      return;
    }
    st = load_state(slot);
  }
  advance_pixel(st, tile.budget);
  if (st.phase == kPhaseDone) {
    store_pixel(slot, st.result);
    store_phase(slot, kPhaseDone);  // the rest of the state is not needed again
  } else {
    store_state(slot, st);
    if (st.phase == kPhaseCut) {
      atomicAdd(broken_pixels, 1u);
    } else {
      atomicAdd(unfinished_pixels, 1u);
    }
  }
}
