#include "image/part_record.h"

#include <array>
#include <cstdint>

#include <nlohmann/json.hpp>

#include "util/errors.h"

namespace smoothrt {

namespace {

// The record's kind and layout version: a record of another layout is refused
// by name rather than misread.
constexpr const char* kKind = "smoothrt partial image";
constexpr int kLayout = 1;

// A count or index: a whole number from 0 to 2^32 - 1 (get<uint32_t>
// would truncate 2.5 and wrap -20).
std::uint32_t whole(const nlohmann::json& value, const std::string& key, const std::string& name) {
  if (!value.is_number_unsigned() || value.get<std::uint64_t>() > UINT32_MAX)
    throw InputError(name, 0,
                     "broken placement record: \"" + key +
                         "\" must be a whole number from 0 to 4294967295, got " + value.dump());
  return value.get<std::uint32_t>();
}

std::array<std::uint32_t, 2> whole_pair(const nlohmann::json& j, const std::string& key,
                                        const std::string& name) {
  const nlohmann::json& value = j.at(key);
  if (!value.is_array() || value.size() != 2)
    throw InputError(name, 0,
                     "broken placement record: \"" + key + "\" must be two whole numbers, got " +
                         value.dump());
  return {whole(value[0], key, name), whole(value[1], key, name)};
}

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
    const auto tile = whole_pair(j, "tile", name);
    r.tile = {tile[0], tile[1]};
    const auto rows = whole_pair(j, "rows", name);
    r.rows = {rows[0], rows[1]};
    r.width = whole(j.at("width"), "width", name);
    r.height = whole(j.at("height"), "height", name);
    if (!j.at("frame").is_null()) r.frame = whole(j.at("frame"), "frame", name);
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
