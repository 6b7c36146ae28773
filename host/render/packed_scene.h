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

}  // namespace smoothrt
