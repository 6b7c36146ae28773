// The public API's option strings turned into the internal enums, with the
// CLI's choices and an InputError naming the option for anything else.
#pragma once

#include <string>

#include "render/aov.h"
#include "scene/scene_builder.h"
#include "smooth/smoothing_options.h"
#include "smoothrt/smoothrt.h"
#include "tessellate/surface_pipeline.h"

namespace smoothrt::api {

SurfaceOptions surface_options(const SmoothSettings& settings);
SceneOverrides scene_overrides(const RenderSettings& settings);
Aov render_aov(const std::string& name);
// "auto" | "vulkan" | "cpu", and "exact" | "native" for gpu_math.
void check_backend(const RenderSettings& settings);

}  // namespace smoothrt::api
