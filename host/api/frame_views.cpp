#include "api/frame_views.h"

#include <cmath>
#include <cstdlib>

#include "scene/scene_parser.h"
#include "util/errors.h"

namespace smoothrt::api {
namespace {

// "AZ,EL" in degrees; the elevation within [-90, 90].
void parse_view(const std::string& text, OrbitView& out) {
  auto fail = [&] {
    throw InputError("--view '" + text +
                     "': expected AZIMUTH,ELEVATION in degrees (e.g. --view 30,20), the "
                     "elevation between -90 and 90");
  };
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos) fail();
  auto number = [&](const std::string& part) {
    char* end = nullptr;
    const double value = std::strtod(part.c_str(), &end);
    if (part.empty() || *end != '\0' || !std::isfinite(value)) fail();
    return value;
  };
  out.azimuth_degrees = number(text.substr(0, comma));
  out.elevation_degrees = number(text.substr(comma + 1));
  if (std::abs(*out.elevation_degrees) > 90.0) fail();
}

}  // namespace

OrbitView orbit_view(const CameraSettings& o) {
  if (o.vfov && !(*o.vfov > 0.0f && *o.vfov < 180.0f))
    throw InputError("--vfov " + std::to_string(*o.vfov) +
                     ": the field of view must be between 0 and 180 degrees");
  if (o.frames && (*o.frames < 1 || *o.frames > kMaxFrames))
    throw InputError("--frames " + std::to_string(*o.frames) + " is outside 1 to " +
                     std::to_string(kMaxFrames));
  OrbitView orbit;
  if (o.up) {
    const std::optional<UpAxis> up = parse_up_axis(*o.up);
    if (!up) throw InputError("--up '" + *o.up + "': expected x | y | z | -x | -y | -z");
    orbit.up = *up;
  }
  if (o.view) parse_view(*o.view, orbit);
  if (o.vfov) orbit.vfov_degrees = *o.vfov;
  return orbit;
}

FrameViews::FrameViews(const CameraSettings& o, const SceneDesc& desc) : orbit_(orbit_view(o)) {
  scene_camera_ = desc.camera;
  default_lights_ = desc.lights.empty();
  touched_ = o.up || o.view || o.vfov || o.frames;
  turntable_ = o.frames.has_value();
  frames_ = o.frames.value_or(1);
  vfov_ = o.vfov;
  if (scene_camera_ && (o.up || o.view))
    throw InputError(desc.source, 0,
                     std::string(o.up ? "--up" : "--view") +
                         " places the camera of a bare mesh (or a scene without \"camera\"); "
                         "this scene has its own camera");
}

void FrameViews::check_vfov(const SceneDesc& desc, std::uint32_t height) const {
  const float vfov = vfov_           ? *vfov_
                     : scene_camera_ ? scene_camera_->vfov_degrees
                                     : orbit_.vfov_degrees;
  const std::optional<std::string> problem = vfov_precision_problem(vfov, height);
  if (!problem) return;
  if (vfov_ || !scene_camera_) throw InputError((vfov_ ? "--vfov: " : "") + *problem);
  throw InputError(desc.source, scene_line(desc, "/camera/vfov"), "/camera/vfov: " + *problem);
}

void FrameViews::apply(std::uint32_t frame, PackedScene& scene, const SceneStats& stats) const {
  if (!touched_) return;
  const double turn = turntable_degrees(frame, frames_);
  if (scene_camera_) {
    CameraDesc camera = turn_camera(*scene_camera_, turn);
    if (vfov_) camera.vfov_degrees = *vfov_;
    set_camera(scene.frame, camera);
    return;
  }
  OrbitView view = orbit_;
  view.turn_degrees = turn;
  const float aspect = float(scene.frame.width) / float(scene.frame.height);
  set_camera(scene.frame, orbit_camera(stats.object_bounds, aspect, view));
  if (default_lights_ && !scene.lights.empty())
    scene.lights[0] = pack_light(orbit_light(default_key_light(), view));
}

}  // namespace smoothrt::api
