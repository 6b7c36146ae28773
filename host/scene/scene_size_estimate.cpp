#include "scene/scene_size_estimate.h"

#include <cmath>

#include "gpu_layout/gpu_layout.h"
#include "scene/scene_builder.h"

namespace smoothrt {

std::uint64_t estimate_scene_bytes(const SceneCounts& c) {
  const double per_triangle =
      c.bvh_width > 2 ? kWideNodesPerTriangleEstimate : kBinaryNodesPerTriangleEstimate;
  const auto nodes = static_cast<std::uint64_t>(std::ceil(double(c.triangles) * per_triangle));
  return c.triangles * (sizeof(gpu::TriGeom) + sizeof(gpu::TriShade)) +
         nodes * sizeof(gpu::WideNode) + c.materials * sizeof(gpu::Material) +
         c.lights * sizeof(gpu::Light) + c.samples * sizeof(glm::vec2) + sizeof(gpu::FrameParams);
}

}  // namespace smoothrt
