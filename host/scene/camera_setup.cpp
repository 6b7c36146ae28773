#include "scene/camera_setup.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace smoothrt {
namespace {

// The default view direction in (right, up, front) coordinates.
const glm::dvec3 kDefaultView = glm::normalize(glm::dvec3(0.25, 0.3, 1.0));

// (right, up, front) coordinates to world.
glm::dvec3 to_world(const ViewBasis& b, const glm::dvec3& d) {
  return b.right * d.x + b.up * d.y + b.front * d.z;
}

// Turns (right, up, front) coordinates about `up` by `degrees`, from front
// toward right: the azimuth grows by `degrees`.
glm::dvec3 turn_about_up(const glm::dvec3& d, double degrees) {
  if (degrees == 0.0) return d;  // exactly: the default view stays bit for bit
  const double a = glm::radians(degrees), c = std::cos(a), s = std::sin(a);
  return {d.x * c + d.z * s, d.y, d.z * c - d.x * s};
}

// Direction from the target to the eye, and the camera's up, both in
// (right, up, front) coordinates.
struct ViewDirection {
  glm::dvec3 to_eye, up;
};

ViewDirection view_direction(const OrbitView& view) {
  if (!view.azimuth_degrees)
    return {turn_about_up(kDefaultView, view.turn_degrees), glm::dvec3(0.0, 1.0, 0.0)};
  const double az = glm::radians(*view.azimuth_degrees + view.turn_degrees);
  const double el = glm::radians(view.elevation_degrees.value_or(default_elevation_degrees()));
  const double ca = std::cos(az), sa = std::sin(az), ce = std::cos(el), se = std::sin(el);
  // The up of a camera tilted by `el`: never parallel to the view, even
  // looking straight down.
  return {{sa * ce, se, ca * ce}, {-sa * se, ce, -ca * se}};
}

}  // namespace

std::optional<UpAxis> parse_up_axis(const std::string& name) {
  static const std::pair<const char*, UpAxis> kNames[] = {
      {"x", UpAxis::PosX},  {"-x", UpAxis::NegX}, {"y", UpAxis::PosY},
      {"-y", UpAxis::NegY}, {"z", UpAxis::PosZ},  {"-z", UpAxis::NegZ}};
  for (const auto& [text, axis] : kNames)
    if (name == text) return axis;
  return std::nullopt;
}

ViewBasis view_basis(UpAxis up) {
  const glm::dvec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  switch (up) {
    case UpAxis::PosX: return {-y, x, z};
    case UpAxis::NegX: return {y, -x, z};
    case UpAxis::PosY: return {x, y, z};
    case UpAxis::NegY: return {x, -y, -z};
    case UpAxis::PosZ: return {x, z, -y};
    case UpAxis::NegZ: return {x, -z, y};
  }
  return {x, y, z};
}

double default_azimuth_degrees() {
  return glm::degrees(std::atan2(kDefaultView.x, kDefaultView.z));
}

double default_elevation_degrees() { return glm::degrees(std::asin(kDefaultView.y)); }

CameraDesc orbit_camera(const Aabb& bounds, float aspect, const OrbitView& view) {
  CameraDesc camera;
  camera.vfov_degrees = view.vfov_degrees;
  if (bounds.empty()) return camera;
  const glm::dvec3 center = glm::dvec3(bounds.centroid());
  // Only 0 is guarded against: an absolute floor would frame a tiny object as a dot.
  const double radius = std::max(0.5 * glm::length(glm::dvec3(bounds.extent())), 1e-30);
  const double half_v = glm::radians(double(camera.vfov_degrees)) / 2.0;
  const double half_h = std::atan(std::tan(half_v) * double(aspect));
  const double distance = radius / std::sin(std::min(half_v, half_h)) * 1.02;
  const ViewBasis basis = view_basis(view.up);
  const ViewDirection d = view_direction(view);
  camera.eye = glm::vec3(center + to_world(basis, d.to_eye) * distance);
  camera.target = glm::vec3(center);
  camera.up = glm::vec3(to_world(basis, d.up));
  return camera;
}

CameraDesc auto_frame_camera(const Aabb& bounds, float aspect) {
  return orbit_camera(bounds, aspect, OrbitView{});
}

CameraDesc turn_camera(const CameraDesc& camera, double degrees) {
  if (degrees == 0.0) return camera;
  // Rodrigues' rotation of the eye about the up axis through the target.
  const glm::dvec3 k = glm::normalize(glm::dvec3(camera.up));
  const glm::dvec3 v = glm::dvec3(camera.eye) - glm::dvec3(camera.target);
  const double a = glm::radians(degrees), c = std::cos(a), s = std::sin(a);
  const glm::dvec3 turned = v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.0 - c);
  CameraDesc out = camera;
  out.eye = glm::vec3(glm::dvec3(camera.target) + turned);
  return out;
}

LightDesc orbit_light(const LightDesc& light, const OrbitView& view) {
  const double turn =
      view.turn_degrees + (view.azimuth_degrees ? *view.azimuth_degrees - default_azimuth_degrees()
                                                : 0.0);
  if (turn == 0.0 && view.up == UpAxis::PosY) return light;
  const ViewBasis basis = view_basis(view.up);
  auto carry = [&](const glm::vec3& v) {
    return glm::vec3(to_world(basis, turn_about_up(glm::dvec3(v), turn)));
  };
  LightDesc out = light;
  out.direction = carry(light.direction);
  out.position = carry(light.position);
  return out;
}

std::optional<std::string> vfov_precision_problem(float vfov_degrees, std::uint32_t height) {
  const double rows = double(std::max<std::uint32_t>(height, 1));
  const double pixel = 2.0 * std::tan(glm::radians(double(vfov_degrees)) / 2.0) / rows;
  if (pixel >= kMinPixelOfDistance) return std::nullopt;
  // The least that works, rounded up in its second digit so that it works.
  const double least = glm::degrees(2.0 * std::atan(kMinPixelOfDistance * rows / 2.0));
  const double step = std::pow(10.0, std::floor(std::log10(least)) - 1.0);
  char what[320];
  std::snprintf(what, sizeof what,
                "vfov %g degrees at %u rows: a pixel spans %.2g of the distance to what it "
                "shows, finer than single precision places a hit (the image would break up); "
                "use a vfov of at least %g degrees at this height",
                double(vfov_degrees), height, pixel, std::ceil(least / step) * step);
  return std::string(what);
}

double turntable_degrees(std::uint32_t frame, std::uint32_t frames) {
  return frames == 0 ? 0.0 : 360.0 * double(frame) / double(frames);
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
