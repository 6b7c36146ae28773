#include "image/part_record.h"

#include <nlohmann/json.hpp>

#include "util/errors.h"

namespace smoothrt {

namespace {

// The record's kind and layout version: a record of another layout is refused
// by name rather than misread.
constexpr const char* kKind = "smoothrt partial image";
constexpr int kLayout = 1;

}  // namespace

std::string part_record_path(const std::string& image_path) { return image_path + ".json"; }

std::string encode_part_record(const PartRecord& r) {
  nlohmann::json j;
  j["kind"] = kKind;
  j["layout"] = kLayout;
  j["version"] = r.version;
  j["binary"] = r.binary;
  j["render_hash"] = r.render_hash;
  j["tile"] = {r.tile.index, r.tile.count};
  j["rows"] = {r.rows.y0, r.rows.y1};
  j["width"] = r.width;
  j["height"] = r.height;
  j["frame"] = r.frame ? nlohmann::json(*r.frame) : nlohmann::json(nullptr);
  j["aov"] = r.aov;
  j["format"] = r.format;
  j["backend"] = r.backend;
  j["device"] = r.device;
  j["gpu_math"] = r.gpu_math;
  j["caveats"] = r.caveats;
  return j.dump(2) + "\n";
}

PartRecord decode_part_record(const std::string& text, const std::string& name) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object())
    throw InputError(name, 0, "not a JSON placement record of a partial image");
  if (j.value("kind", "") != kKind || j.value("layout", 0) != kLayout)
    throw InputError(name, 0,
                     std::string("not a placement record of layout ") + std::to_string(kLayout) +
                         " (\"kind\": \"" + kKind + "\"); render the part again with this smoothrt");
  try {
    PartRecord r;
    r.version = j.at("version").get<std::string>();
    r.binary = j.at("binary").get<std::string>();
    r.render_hash = j.at("render_hash").get<std::string>();
    const auto tile = j.at("tile").get<std::array<std::uint32_t, 2>>();
    r.tile = {tile[0], tile[1]};
    const auto rows = j.at("rows").get<std::array<std::uint32_t, 2>>();
    r.rows = {rows[0], rows[1]};
    r.width = j.at("width").get<std::uint32_t>();
    r.height = j.at("height").get<std::uint32_t>();
    if (!j.at("frame").is_null()) r.frame = j.at("frame").get<std::uint32_t>();
    r.aov = j.at("aov").get<std::string>();
    r.format = j.at("format").get<std::string>();
    r.backend = j.at("backend").get<std::string>();
    r.device = j.at("device").get<std::string>();
    r.gpu_math = j.at("gpu_math").get<std::string>();
    r.caveats = j.at("caveats").get<std::vector<std::string>>();
    // The rows must be the ones --tile gives the band, so that the bands
    // of N cover the frame exactly.
    if (r.tile.count == 0 || r.tile.index >= r.tile.count || r.tile.count > r.height ||
        r.rows != tile_rows(r.tile, r.height))
      throw InputError(name, 0,
                       "tile or rows out of range: rows [" + std::to_string(r.rows.y0) + ", " +
                           std::to_string(r.rows.y1) + ") are not band " +
                           std::to_string(r.tile.index) + " of " + std::to_string(r.tile.count) +
                           " of " + std::to_string(r.height) + " rows");
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(name, 0, std::string("incomplete placement record: ") + e.what());
  }
}

}  // namespace smoothrt
