// Helpers of the --tile / stitch tests (tile_stitch_test.cpp,
// vulkan_tile_stitch_test.cpp): render a frame whole or as bands, stitch.
#pragma once

#include <string>
#include <vector>

#include "test_support.h"

namespace smoothrt::test {

// A small view of the demo scene, quick on every backend.
inline const std::string kTileArgs = " --width 40 --height 12 --level 2 --quiet";

// Renders band k of n for every k into dir/PREFIXk.EXT with `args` (plus
// --threads 1 or 3 in turn: the bytes must not depend on it); returns the
// part names, top band first. `backend_of(k)` picks each band's backend.
template <typename BackendOf>
std::vector<std::string> render_tiles_by(const TempDir& dir, const std::string& prefix,
                                         const std::string& ext, std::uint32_t n,
                                         const std::string& args, BackendOf backend_of) {
  std::vector<std::string> parts;
  for (std::uint32_t k = 0; k < n; ++k) {
    const std::string part = dir.file(prefix + std::to_string(k) + "." + ext);
    const CommandResult r = run_smoothrt("render" + args + " --backend " + backend_of(k) +
                                         " --threads " + (k % 2 ? "3" : "1") + " --tile " +
                                         std::to_string(k) + "/" + std::to_string(n) + " -o " +
                                         part);
    EXPECT_EQ(r.exit_code, 0) << part << ": " << r.output;
    parts.push_back(part);
  }
  return parts;
}

inline std::vector<std::string> render_tiles(const TempDir& dir, const std::string& prefix,
                                             const std::string& ext, std::uint32_t n,
                                             const std::string& args,
                                             const std::string& backend = "cpu") {
  return render_tiles_by(dir, prefix, ext, n, args, [&](std::uint32_t) { return backend; });
}

inline CommandResult stitch(const std::vector<std::string>& parts, const std::string& out) {
  std::string args = "stitch";
  for (const std::string& p : parts) args += " " + p;
  return run_smoothrt(args + " -o " + out);
}

// The bytes of a one-process render to dir/NAME.
inline std::string render_whole(const TempDir& dir, const std::string& name,
                                const std::string& args, const std::string& backend = "cpu") {
  const CommandResult r =
      run_smoothrt("render" + args + " --backend " + backend + " -o " + dir.file(name));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return read_file(dir.file(name));
}

}  // namespace smoothrt::test
