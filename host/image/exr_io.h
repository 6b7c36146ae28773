// OpenEXR files (SPEC section 8), in memory so that they go through the same
// atomic writer as PNG and PFM: one scan-line image of named channels, each
// 16-bit half or 32-bit float, ZIP-compressed (lossless).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace smoothrt {

struct ExrChannel {
  std::string name;           // "R", "Z", "N.X", "primid"
  bool half = false;          // stored as half; 32-bit float otherwise
  std::vector<float> values;  // width * height, rows top to bottom
};

struct ExrImage {
  std::uint32_t width = 0, height = 0;
  std::vector<ExrChannel> channels;  // in the file's order (sorted by name, as EXR keeps them)
};

// The file's bytes; rows are stored top to bottom (INCREASING_Y), as EXR's y
// axis runs. A half channel rounds each float to the nearest half (Imath).
std::string encode_exr(std::uint32_t width, std::uint32_t height,
                       const std::vector<ExrChannel>& channels);

// Reads any scan-line or tiled EXR's data window back (half channels widened
// to float, which is exact). Throws InputError on bytes that are not one.
ExrImage decode_exr(const std::string& bytes, const std::string& name = "the EXR data");

}  // namespace smoothrt
