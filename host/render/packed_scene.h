// The buffers both backends trace: built once on the host, uploaded as-is
// to the GPU or read in place by the CPU reference.
#pragma once

#include <vector>

#include "bvh/bvh_flatten.h"
#include "gpu_layout/gpu_layout.h"

namespace smoothrt {

struct PackedScene {
  WideNodeArray nodes;                   // 4-wide (or binary) BVH, depth first
  std::vector<gpu::TriGeom> tri_geom;    // in BVH leaf order
  std::vector<gpu::TriShade> tri_shade;  // parallel to tri_geom
  // Patch-mode objects (issue 13): the patches, and their pieces in BVH leaf order.
  std::vector<gpu::PatchGeom> patches;
  std::vector<gpu::SubPatch> sub_patches;
  std::vector<gpu::Material> materials;  // never empty
  std::vector<gpu::Light> lights;
  std::vector<glm::vec2> samples;        // sub-pixel offsets, one per sample (SPEC section 4)
  gpu::FrameParams frame{};
};

// Bytes of every buffer the scene puts on the device (FrameParams included),
// both geometry kinds: `bench --json`'s "device_bytes".
inline std::size_t scene_device_bytes(const PackedScene& s) {
  auto bytes = [](const auto& v) { return v.size() * sizeof(v[0]); };
  return bytes(s.nodes) + bytes(s.tri_geom) + bytes(s.tri_shade) + bytes(s.patches) +
         bytes(s.sub_patches) + bytes(s.materials) + bytes(s.lights) + bytes(s.samples) +
         sizeof(gpu::FrameParams);
}

}  // namespace smoothrt
