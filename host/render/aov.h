// The image a render writes: colour or one of the AOVs of SPEC section 5.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/trace_backend.h"

namespace smoothrt {

enum class Aov { Color, Depth, Normal, Primid, Objid };

// Every AOV's name, in the order --help lists them: the one list the CLI's
// --aov options check against (aov.cpp's kAovNames).
const std::vector<std::string>& aov_names();
std::optional<Aov> parse_aov(const std::string& name);
const char* to_string(Aov aov);

// The file bytes of `aov` from a finished trace, in the format `path`'s
// extension names (render/output_format.h): colour as 8-bit sRGB PNG or
// linear float RGB PFM; depth (+inf on a miss), normal, primid and objid (-1
// on a miss) as PFM. Throws InputError when the extension cannot hold `aov`.
std::string encode_aov(const TraceResult& result, Aov aov, const std::string& path);

// The linear colour of every pixel.
std::vector<glm::vec3> color_buffer(const TraceResult& result);

}  // namespace smoothrt
