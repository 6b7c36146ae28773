#include "scene/scene_size_estimate.h"

#include <cmath>

#include "bvh/bvh_ordered.h"
#include "gpu_layout/gpu_layout.h"
#include "scene/scene_builder.h"

namespace smoothrt {

std::uint64_t estimate_scene_bytes(const SceneCounts& c) {
  const auto nodes =
      static_cast<std::uint64_t>(std::ceil(double(c.triangles) * kBvhNodesPerTriangleEstimate));
  // The choice pack_geometry makes on the real tree.
  const bool ordered = c.ordered_bvh.value_or(nodes * kBvhOrders <= kMaxOrderedBvhNodes);
  const std::uint64_t copies = ordered ? kBvhOrders : 1;
  return c.triangles * (sizeof(gpu::TriGeom) + sizeof(gpu::TriShade)) +
         nodes * copies * sizeof(gpu::BvhNode) + c.materials * sizeof(gpu::Material) +
         c.lights * sizeof(gpu::Light) + c.samples * sizeof(glm::vec2) + sizeof(gpu::FrameParams);
}

}  // namespace smoothrt
