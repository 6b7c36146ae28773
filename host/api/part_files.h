// What the parts of a split render (Renderer::save_part, stitch) share.
#pragma once

#include <string>

namespace smoothrt::api {

// The digest of the bytes of the binary that holds smoothrt's code (the
// program, or libsmoothrt.so), for a part's record: the same binary, not
// just the same version number, gives the same bits.
const std::string& binary_digest();

}  // namespace smoothrt::api
