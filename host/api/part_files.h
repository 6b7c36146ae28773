// What the parts of a split render (Renderer::save_part, stitch) share.
#pragma once

#include <string>

namespace smoothrt::api {

// The digest of the running executable's bytes, for a part's record: the
// same binary, not just the same version number, gives the same bits.
std::string binary_digest();

}  // namespace smoothrt::api
