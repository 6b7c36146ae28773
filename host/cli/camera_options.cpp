#include "cli/camera_options.h"

namespace smoothrt::cli {

void add_camera_options(CLI::App& cmd, CameraSettings& o) {
  cmd.add_option("--up", o.up, "the mesh's up axis: x | y | z | -x | -y | -z (default y)")
      ->check(CLI::IsMember({"x", "y", "z", "-x", "-y", "-z"}));
  cmd.add_option("--view", o.view,
                 "AZIMUTH,ELEVATION in degrees around the up axis (default 14.04,16.23)");
  cmd.add_option("--vfov", o.vfov, "vertical field of view in degrees (default 40)");
  cmd.add_option("--frames", o.frames,
                 "render a turntable of N frames around the up axis; -o holds a %d "
                 "(frame%04d.png)")
      ->check(CLI::Range(1u, kMaxFrames));
}

}  // namespace smoothrt::cli
