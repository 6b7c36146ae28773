// Joining bands of rows into one image (`smoothrt stitch`, SPEC section 8):
// each band's file is decoded to the values it was encoded from and the
// whole image is encoded again by the same writer a one-machine render uses,
// so the result is the same bytes. Every decode checks the band's size and
// channels and throws InputError naming the band's file.
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace smoothrt {

struct ImageBand {
  std::string name;   // the file, for messages
  std::string bytes;  // its contents
  std::uint32_t rows = 0;
};

// `bands` top to bottom, each `width` wide; together they are the image.
std::string join_png_bands(std::uint32_t width, std::span<const ImageBand> bands);
std::string join_pfm_bands(std::uint32_t width, std::span<const ImageBand> bands);
std::string join_exr_bands(std::uint32_t width, std::span<const ImageBand> bands);

}  // namespace smoothrt
