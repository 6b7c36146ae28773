#include "api/api_options.h"

#include <optional>

#include "scene/scene_parser.h"
#include "util/errors.h"

namespace smoothrt::api {
namespace {

// `value` must be one of `choices` ("a | b | c"): the option's name and the
// choices in the message otherwise. (The CLI never gets here: CLI11 checks
// its flags' values first, in its own words.)
template <typename T>
T parse_or_throw(const std::optional<T>& parsed, const char* option, const std::string& value,
                 const char* choices) {
  if (!parsed)
    throw InputError(std::string(option) + ": '" + value + "' is not one of " + choices);
  return *parsed;
}

SmoothingMode smoothing_mode(const std::string& name) {
  return parse_or_throw(parse_smoothing_mode(name), "smoothing", name, "flat | bezier | pn | auto");
}

std::optional<double> crease_angle(std::optional<double> degrees) {
  if (degrees && !(*degrees >= 0.0 && *degrees <= 180.0))
    throw InputError("crease_angle: " + std::to_string(*degrees) + " is outside 0 to 180 degrees");
  return degrees;
}

}  // namespace

SurfaceOptions surface_options(const SmoothSettings& s) {
  check_level(s.level);
  SurfaceOptions out;
  out.level = s.level;
  out.smooth.mode = smoothing_mode(s.smoothing);
  out.smooth.weighting = parse_or_throw(parse_normal_weighting(s.normal_weighting),
                                        "normal_weighting", s.normal_weighting,
                                        "uniform | area | angle");
  out.smooth.sharp.crease_angle_degrees = crease_angle(s.crease_angle);
  out.normals = parse_or_throw(parse_normals_mode(s.normals), "normals", s.normals,
                               "interpolated | geometric");
  out.weld = s.weld;
  out.keep_duplicates = s.keep_duplicates;
  out.smooth.sharp.smoothing_groups = s.smoothing_groups;
  out.stage = s.stage;
  return out;
}

SceneOverrides scene_overrides(const RenderSettings& s) {
  SceneOverrides out;
  auto side = [](const char* name, std::optional<std::uint32_t> v) {
    if (v && (*v < 1 || *v > kMaxImageSide))
      throw InputError(std::string(name) + ": " + std::to_string(*v) + " is outside 1 to " +
                       std::to_string(kMaxImageSide));
    return v;
  };
  out.width = side("width", s.width);
  out.height = side("height", s.height);
  if (s.spp && (*s.spp < 1 || *s.spp > kMaxSpp))
    throw InputError("spp: " + std::to_string(*s.spp) + " is outside 1 to " +
                     std::to_string(kMaxSpp));
  out.spp = s.spp;
  if (s.level) check_level(*s.level);
  out.level = s.level;
  if (s.smoothing) out.smoothing = smoothing_mode(*s.smoothing);
  if (s.geometry)
    out.geometry = parse_or_throw(parse_geometry_kind(*s.geometry), "geometry", *s.geometry,
                                  "triangles | patches");
  if (s.bvh) {
    if (*s.bvh != "wide" && *s.bvh != "binary")
      throw InputError("bvh: '" + *s.bvh + "' is not one of wide | binary");
    out.bvh_width = *s.bvh == "binary" ? 2u : gpu::kBvhWidth;
  }
  out.weighting = parse_or_throw(parse_normal_weighting(s.normal_weighting), "normal_weighting",
                                 s.normal_weighting, "uniform | area | angle");
  out.crease_angle = crease_angle(s.crease_angle);
  if (s.normals)
    out.normals = parse_or_throw(parse_normals_mode(*s.normals), "normals", *s.normals,
                                 "interpolated | geometric");
  out.no_smoothing_groups = !s.smoothing_groups;
  out.no_weld = !s.weld;
  out.keep_duplicates = s.keep_duplicates;
  const Aov aov = render_aov(s.aov);
  out.primary_only = primary_rays_only(aov);
  out.primary_normals = aov == Aov::Normal;
  return out;
}

Aov render_aov(const std::string& name) {
  return parse_or_throw(parse_aov(name), "aov", name,
                        "color | depth | normal | primid | objid | all");
}

void check_backend(const RenderSettings& s) {
  if (s.backend != "auto" && s.backend != "vulkan" && s.backend != "cpu")
    throw InputError("backend: '" + s.backend + "' is not one of auto | vulkan | cpu");
  if (s.gpu_math != "exact" && s.gpu_math != "native")
    throw InputError("gpu_math: '" + s.gpu_math + "' is not one of exact | native");
}

}  // namespace smoothrt::api
