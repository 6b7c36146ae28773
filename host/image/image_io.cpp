#include "image/image_io.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include <stb/stb_image_write.h>

#include "util/errors.h"

namespace smoothrt {

std::uint8_t linear_to_srgb8(float linear) {
  const double x = std::isfinite(linear) ? std::clamp(double(linear), 0.0, 1.0) : 0.0;
  const double encoded = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(encoded * 255.0));
}

std::string encode_png_rgb8(std::uint32_t width, std::uint32_t height,
                            const std::vector<std::uint8_t>& rgb) {
  std::string out;
  auto append = [](void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), size);
  };
  if (!stbi_write_png_to_func(append, &out, int(width), int(height), 3, rgb.data(),
                              int(width * 3)))
    throw RuntimeError("PNG encoding failed");
  return out;
}

std::string encode_png(std::uint32_t width, std::uint32_t height,
                       const std::vector<glm::vec3>& linear_rgb) {
  std::vector<std::uint8_t> rgb(linear_rgb.size() * 3);
  for (std::size_t i = 0; i < linear_rgb.size(); ++i)
    for (int c = 0; c < 3; ++c) rgb[3 * i + c] = linear_to_srgb8(linear_rgb[i][c]);
  return encode_png_rgb8(width, height, rgb);
}

std::string encode_pfm(std::uint32_t width, std::uint32_t height, int channels,
                       const std::vector<float>& values) {
  std::string out = (channels == 3 ? "PF\n" : "Pf\n") + std::to_string(width) + " " +
                    std::to_string(height) + "\n-1.0\n";  // negative scale: little-endian
  const std::size_t row = std::size_t(width) * channels;
  const std::size_t header = out.size();
  out.resize(header + row * height * sizeof(float));
  for (std::uint32_t y = 0; y < height; ++y)
    std::memcpy(out.data() + header + (height - 1 - y) * row * sizeof(float),
                values.data() + y * row, row * sizeof(float));
  return out;
}

PfmImage decode_pfm(const std::string& bytes) {
  std::istringstream in(bytes);
  std::string magic;
  PfmImage img;
  double scale = 0.0;
  in >> magic >> img.width >> img.height >> scale;
  if (!in || (magic != "PF" && magic != "Pf") || scale >= 0.0)
    throw InputError("not a little-endian PFM image");
  in.get();  // the single whitespace after the scale
  img.channels = magic == "PF" ? 3 : 1;
  const std::size_t row = std::size_t(img.width) * img.channels;
  const std::size_t header = static_cast<std::size_t>(in.tellg());
  if (bytes.size() < header + row * img.height * sizeof(float))
    throw InputError("truncated PFM image");
  img.values.resize(row * img.height);
  for (std::uint32_t y = 0; y < img.height; ++y)
    std::memcpy(img.values.data() + y * row,
                bytes.data() + header + (img.height - 1 - y) * row * sizeof(float),
                row * sizeof(float));
  return img;
}

}  // namespace smoothrt
