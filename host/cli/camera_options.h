// render's camera flags (SPEC section 8): --up, --view, --vfov, --frames,
// into the public API's CameraSettings.
#pragma once

#include <CLI/CLI.hpp>

#include "smoothrt/smoothrt.h"

namespace smoothrt::cli {

void add_camera_options(CLI::App& cmd, CameraSettings& options);

}  // namespace smoothrt::cli
