// The image a render writes: colour or one of the AOVs of SPEC section 5, or
// (`all`, OpenEXR only) every one of them in one file (SPEC section 8).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/trace_backend.h"

namespace smoothrt {

enum class Aov { Color, Depth, Normal, Primid, Objid, All };

// Every AOV's name, in the order --help lists them: the one list the CLI's
// --aov options check against (aov.cpp's kAovNames). `all` only where asked
// for (render has it; conform compares single AOVs).
const std::vector<std::string>& aov_names(bool with_all = false);
std::optional<Aov> parse_aov(const std::string& name);
const char* to_string(Aov aov);

// Whether a render of `aov` traces primary rays only (every AOV but colour
// and `all`, which holds the colour too).
bool primary_rays_only(Aov aov);

// The values of one single AOV, pixel by pixel, rows top to bottom, its
// channels interleaved: colour (linear RGB, 3), depth (+inf on a miss, 1),
// normal (3; 0 on a miss), primid and objid (the index as a float, -1 on a
// miss, 1). The PFM and EXR writers both take them from here, so the two
// files hold the same float bits.
std::vector<float> aov_values(const TraceResult& result, Aov aov);
int aov_channel_count(Aov aov);

// The file bytes of `aov` from a finished trace, in the format `path`'s
// extension names (render/output_format.h): colour as 8-bit sRGB PNG, linear
// float RGB PFM or linear half RGB EXR; a single AOV as PFM or EXR (float
// channels Z, N.X N.Y N.Z, primid, objid); `all` as one EXR with every
// channel. Throws InputError when the extension cannot hold `aov`.
std::string encode_aov(const TraceResult& result, Aov aov, const std::string& path);

// The EXR channels encode_aov writes for `aov` (`all`: every AOV's), in
// the order it writes them; a PFM of a single AOV has as many.
std::vector<std::string> aov_exr_channels(Aov aov);

// The linear colour of every pixel.
std::vector<glm::vec3> color_buffer(const TraceResult& result);

}  // namespace smoothrt
