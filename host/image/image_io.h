// Image files: one path from a linear float buffer to PNG or PFM, shared by
// both backends so identical pixels give identical bytes.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace smoothrt {

// IEC 61966-2-1 sRGB encoding of a linear value in [0,1], to 8 bits (rounded).
std::uint8_t linear_to_srgb8(float linear);

// 8-bit sRGB PNG of linear RGB, rows top to bottom.
std::string encode_png(std::uint32_t width, std::uint32_t height,
                       const std::vector<glm::vec3>& linear_rgb);
// 8-bit PNG of already-encoded RGB bytes.
std::string encode_png_rgb8(std::uint32_t width, std::uint32_t height,
                            const std::vector<std::uint8_t>& rgb);
// Portable float map with 1 or 3 channels; `values` holds rows top to bottom
// and is written bottom to top, little-endian, as the format says.
std::string encode_pfm(std::uint32_t width, std::uint32_t height, int channels,
                       const std::vector<float>& values);

struct PfmImage {
  std::uint32_t width = 0, height = 0;
  int channels = 0;
  std::vector<float> values;  // rows top to bottom
};
PfmImage decode_pfm(const std::string& bytes);

}  // namespace smoothrt
