// The camera of every frame of a render (SPEC section 8's --up, --view,
// --vfov and --frames, as the public CameraSettings).
#pragma once

#include <cstdint>
#include <optional>

#include "render/packed_scene.h"
#include "scene/camera_setup.h"
#include "scene/scene_builder.h"
#include "scene/scene_desc.h"
#include "smoothrt/smoothrt.h"

namespace smoothrt::api {


// The orbit of a bare mesh's camera that `settings` ask for. Throws
// InputError for a malformed --up, --view or --vfov and --frames out of
// range: everything about them that needs no scene.
OrbitView orbit_view(const CameraSettings& settings);

// The camera (and, for a scene without lights, the key light) of every
// frame of a render. A scene without a "camera" (a bare mesh) is framed by
// orbit_camera from --up and --view, the default light carried with the
// view; a scene's own camera keeps its place, takes --vfov, and turns about
// its up vector through its target for --frames (its lights stay).
class FrameViews {
 public:
  // Throws InputError for a malformed --view or --vfov, and for --up or
  // --view on a scene whose camera is its own.
  FrameViews(const CameraSettings& settings, const SceneDesc& desc);

  std::uint32_t count() const { return frames_; }
  bool turntable() const { return turntable_; }
  // Sets frame `frame`'s camera and default light in the packed scene
  // (build_scene framed frame 0 of the default view); leaves it untouched
  // when no camera flag was given.
  void apply(std::uint32_t frame, PackedScene& scene, const SceneStats& stats) const;
  // Throws InputError when the field of view the frames use (--vfov, else
  // the scene's, else the auto camera's) is too narrow for `height` rows
  // (vfov_precision_problem): before any work, naming where it came from.
  void check_vfov(const SceneDesc& desc, std::uint32_t height) const;

 private:
  std::optional<CameraDesc> scene_camera_;
  bool default_lights_ = false;
  bool touched_ = false;  // any camera flag given
  bool turntable_ = false;
  OrbitView orbit_;
  std::optional<float> vfov_;
  std::uint32_t frames_ = 1;
};

}  // namespace smoothrt::api
