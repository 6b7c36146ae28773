// The placement record of a partial image (`render --tile K/N`, SPEC section
// 8): a sidecar JSON file beside the image, named IMAGE.json
// (tile3.png -> tile3.png.json), that `stitch` reads to put the band in its
// place and to refuse parts that do not belong together. A sidecar rather
// than a PNG text chunk so that PNG, PFM (which has no room for one) and EXR
// parts all carry it the same way; README "Splitting a render across
// machines" documents the fields.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "render/tiling.h"
#include "smoothrt/smoothrt.h"

namespace smoothrt {

struct PartRecord {
  std::string version;      // smoothrt's version (SMOOTHRT_VERSION)
  std::string binary;       // digest of the executable that rendered it
  std::string render_hash;  // digest of the scene's files and the options that shape pixels
  TileIndex tile;
  RowBand rows;                         // the rows of the frame the image holds
  std::uint32_t width = 0, height = 0;  // of the whole frame
  std::optional<std::uint32_t> frame;   // --frame K, or frame K of --frames
  std::string aov;                      // "color", "depth", ... "all"
  std::string format;                   // "png", "pfm" or "exr"
  // The engine that traced it, and why (if at all) that engine may give
  // other bits than the CPU reference: the conformance verdict of the
  // device with its --gpu-math (empty: bit identity promised).
  std::string backend, device, gpu_math;
  std::vector<std::string> caveats;
};

// The record's file beside `image_path`: part_record_path, in the public header.

std::string encode_part_record(const PartRecord& record);
// Throws InputError naming `name` for text that is not a complete record.
PartRecord decode_part_record(const std::string& text, const std::string& name);

}  // namespace smoothrt
