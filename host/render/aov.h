// The image a render writes: colour or one of the AOVs of SPEC section 5.
#pragma once

#include <optional>
#include <string>

#include "render/trace_backend.h"

namespace smoothrt {

enum class Aov { Color, Depth, Normal, Primid, Objid };

std::optional<Aov> parse_aov(const std::string& name);
const char* to_string(Aov aov);

// The file bytes of `aov` from a finished trace: colour as 8-bit sRGB PNG, or
// linear float RGB PFM when `path` ends in .pfm; depth (+inf on a miss), normal
// primid and objid (-1 on a miss) as PFM.
std::string encode_aov(const TraceResult& result, Aov aov, const std::string& path);

// The linear colour of every pixel.
std::vector<glm::vec3> color_buffer(const TraceResult& result);

}  // namespace smoothrt
