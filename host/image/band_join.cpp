#include "image/band_join.h"

#include <memory>

#include <stb/stb_image.h>

#include "image/exr_io.h"
#include "image/image_io.h"
#include "util/errors.h"

namespace smoothrt {

namespace {

void check_size(const ImageBand& band, std::uint32_t width, std::uint32_t w, std::uint32_t h) {
  if (w != width || h != band.rows)
    throw InputError(band.name, 0,
                     "the image is " + std::to_string(w) + "x" + std::to_string(h) +
                         " but its placement record says " + std::to_string(width) + "x" +
                         std::to_string(band.rows));
}

std::uint32_t total_rows(std::span<const ImageBand> bands) {
  std::uint32_t rows = 0;
  for (const ImageBand& b : bands) rows += b.rows;
  return rows;
}

}  // namespace

std::string join_png_bands(std::uint32_t width, std::span<const ImageBand> bands) {
  std::vector<std::uint8_t> rgb;
  for (const ImageBand& band : bands) {
    int w = 0, h = 0, channels = 0;
    const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
        stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(band.bytes.data()),
                              int(band.bytes.size()), &w, &h, &channels, 3),
        stbi_image_free);
    if (!pixels)
      throw InputError(band.name, 0, std::string("not a readable PNG: ") + stbi_failure_reason());
    if (channels != 3 || stbi_is_16_bit_from_memory(
                             reinterpret_cast<const stbi_uc*>(band.bytes.data()),
                             int(band.bytes.size())))
      throw InputError(band.name, 0, "not an 8-bit RGB PNG as smoothrt writes them");
    check_size(band, width, std::uint32_t(w), std::uint32_t(h));
    rgb.insert(rgb.end(), pixels.get(), pixels.get() + std::size_t(w) * h * 3);
  }
  return encode_png_rgb8(width, total_rows(bands), rgb);
}

std::string join_pfm_bands(std::uint32_t width, std::span<const ImageBand> bands) {
  std::vector<float> values;
  int channels = 0;
  for (const ImageBand& band : bands) {
    PfmImage img;
    try {
      img = decode_pfm(band.bytes);
    } catch (const InputError& e) {
      throw InputError(band.name, 0, e.what());
    }
    check_size(band, width, img.width, img.height);
    if (channels != 0 && img.channels != channels)
      throw InputError(band.name, 0, "has " + std::to_string(img.channels) +
                                         " channels, the bands above it " +
                                         std::to_string(channels));
    channels = img.channels;
    values.insert(values.end(), img.values.begin(), img.values.end());
  }
  return encode_pfm(width, total_rows(bands), channels, values);
}

std::string join_exr_bands(std::uint32_t width, std::span<const ImageBand> bands) {
  std::vector<ExrChannel> joined;
  for (const ImageBand& band : bands) {
    ExrImage img = decode_exr(band.bytes, band.name);
    check_size(band, width, img.width, img.height);
    if (joined.empty() && &band == &bands.front()) {
      joined = std::move(img.channels);
      continue;
    }
    bool same = img.channels.size() == joined.size();
    for (std::size_t c = 0; same && c < joined.size(); ++c)
      same = img.channels[c].name == joined[c].name && img.channels[c].half == joined[c].half;
    if (!same) throw InputError(band.name, 0, "has other channels than the bands above it");
    for (std::size_t c = 0; c < joined.size(); ++c)
      joined[c].values.insert(joined[c].values.end(), img.channels[c].values.begin(),
                              img.channels[c].values.end());
  }
  return encode_exr(width, total_rows(bands), joined);
}

}  // namespace smoothrt
