// The camera of SPEC section 4 turned into frame parameters, the framing of
// a bare mesh (up axis, view angles, turntable frames: SPEC section 8), and
// the sub-pixel sample pattern.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bvh/aabb.h"
#include "gpu_layout/gpu_layout.h"
#include "scene/scene_desc.h"

namespace smoothrt {

// `--up`: the axis that points up in the mesh's own coordinates.
enum class UpAxis { PosX, NegX, PosY, NegY, PosZ, NegZ };
std::optional<UpAxis> parse_up_axis(const std::string& name);  // "x", "-x", ... "-z"

// The directions a view is measured in: `up`; `right`, the image's right at
// azimuth 0; `front` = right x up, from the object toward the camera at
// azimuth 0, elevation 0. y: +x, +y, +z (the framing smoothrt always had);
// z: +x, +z, -y (Blender's front view of a Z-up model); the others are the
// rotations that take +y to their axis the same way.
struct ViewBasis {
  glm::dvec3 right, up, front;
};
ViewBasis view_basis(UpAxis up);

// The direction (normalize(0.25, 0.3, 1) in (right, up, front)) a bare mesh
// is seen from by default: azimuth 14.04 degrees, elevation 16.23.
double default_azimuth_degrees();
double default_elevation_degrees();

// How a camera looks at the objects' bounding box.
struct OrbitView {
  UpAxis up = UpAxis::PosY;
  // --view AZIMUTH,ELEVATION in degrees: azimuth about `up` from `front`
  // toward `right`, elevation above the plane across `up` (-90..90). Unset:
  // the default direction, exactly (the default render is unchanged).
  std::optional<double> azimuth_degrees, elevation_degrees;
  float vfov_degrees = 40.0f;
  double turn_degrees = 0.0;  // added to the azimuth: a turntable frame
};

// Looks at the centre of the box from `view`'s direction, far enough that its
// bounding sphere (the box's half diagonal) fits the vertical and horizontal
// fields of view; the distance does not depend on the direction, so the
// whole object stays in view at every angle of a turntable. The camera's up
// is `view.up`'s axis (at the poles, the direction the image's top faces).
CameraDesc orbit_camera(const Aabb& bounds, float aspect, const OrbitView& view);

// The default framing: orbit_camera with the default OrbitView.
CameraDesc auto_frame_camera(const Aabb& bounds, float aspect);

// A scene's own camera turned about its up vector through its target (a
// turntable of a scene file); 0 degrees returns it unchanged.
CameraDesc turn_camera(const CameraDesc& camera, double degrees);

// The default key light of a bare mesh carried with its camera: the light is
// given for the default view of a y-up mesh and turned with the view's
// azimuth (and the turntable's) about its up axis, so it lights the side the
// camera sees from the upper left. The default view returns it unchanged.
LightDesc orbit_light(const LightDesc& light, const OrbitView& view);

// Frame k of an n-frame turntable: 360 k / n degrees.
double turntable_degrees(std::uint32_t frame, std::uint32_t frames);

// Why a vertical field of view is too narrow for `height` rows, or nothing:
// a hit's position carries an error of a few 2^-24 of its distance from the
// eye, so a pixel must span at least kMinPixelOfDistance of it (4 float
// steps) for the picture to hold together.
inline constexpr double kMinPixelOfDistance = 0x1p-21;
std::optional<std::string> vfov_precision_problem(float vfov_degrees, std::uint32_t height);

// Writes the camera basis f, r, u and tan(vfov/2) into the frame, computed in
// double on the host once, so both backends read the same float bits.
void set_camera(gpu::FrameParams& frame, const CameraDesc& camera);

// Sub-pixel positions in [0,1)^2 of the spp samples. Sample 0 is the pixel
// centre (0.5, 0.5), the SPEC's single sample; sample k is
// frac(0.5 + k (1/g, 1/g^2)) with g = 1.32471795724474602596 (the plastic
// number: Roberts' R2 low-discrepancy sequence), computed in double.
std::vector<glm::vec2> sample_offsets(std::uint32_t spp);

}  // namespace smoothrt
