#include "scene/camera_setup.h"

#include <algorithm>
#include <cmath>

namespace smoothrt {

CameraDesc auto_frame_camera(const Aabb& bounds, float aspect) {
  CameraDesc camera;
  if (bounds.empty()) return camera;
  const glm::dvec3 center = glm::dvec3(bounds.centroid());
  // Only 0 is guarded against: an absolute floor would frame a tiny object as a dot.
  const double radius = std::max(0.5 * glm::length(glm::dvec3(bounds.extent())), 1e-30);
  const double half_v = glm::radians(double(camera.vfov_degrees)) / 2.0;
  const double half_h = std::atan(std::tan(half_v) * double(aspect));
  const double distance = radius / std::sin(std::min(half_v, half_h)) * 1.02;
  const glm::dvec3 view = glm::normalize(glm::dvec3(0.25, 0.3, 1.0));
  camera.eye = glm::vec3(center + view * distance);
  camera.target = glm::vec3(center);
  camera.up = {0.0f, 1.0f, 0.0f};
  return camera;
}

void set_camera(gpu::FrameParams& frame, const CameraDesc& camera) {
  const glm::dvec3 eye(camera.eye), target(camera.target), up(camera.up);
  const glm::dvec3 f = glm::normalize(target - eye);
  const glm::dvec3 r = glm::normalize(glm::cross(f, up));
  const glm::dvec3 u = glm::cross(r, f);
  frame.cam_eye = camera.eye;
  frame.cam_forward = glm::vec3(f);
  frame.cam_right = glm::vec3(r);
  frame.cam_up = glm::vec3(u);
  frame.tan_half_vfov = float(std::tan(glm::radians(double(camera.vfov_degrees)) / 2.0));
  frame.aspect = float(double(frame.width) / double(frame.height));
}

std::vector<glm::vec2> sample_offsets(std::uint32_t spp) {
  const double g = 1.32471795724474602596;
  const double a1 = 1.0 / g, a2 = 1.0 / (g * g);
  std::vector<glm::vec2> out(spp);
  for (std::uint32_t k = 0; k < spp; ++k) {
    const double x = 0.5 + a1 * k, y = 0.5 + a2 * k;
    out[k] = glm::vec2(float(x - std::floor(x)), float(y - std::floor(y)));
  }
  return out;
}

}  // namespace smoothrt
