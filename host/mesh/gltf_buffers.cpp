#include "mesh/gltf_buffers.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mesh/mesh_import.h"

namespace smoothrt {
namespace {

// A URI's %XX escapes decoded (glTF writers escape spaces and the like).
std::string percent_decoded(const std::string& uri) {
  auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      out += char(hex(uri[i + 1]) * 16 + hex(uri[i + 2]));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

// The JSON text of a .gltf (the whole file) or a .glb (its first chunk,
// after the 12-byte header, when that chunk is JSON).
std::string gltf_json_text(const std::string& path, bool binary) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return {};
  if (!binary) return std::string(std::istreambuf_iterator<char>(file), {});
  unsigned char header[20];
  if (!file.read(reinterpret_cast<char*>(header), sizeof header)) return {};
  auto word = [&](int at) {
    return std::uint32_t(header[at]) | std::uint32_t(header[at + 1]) << 8 |
           std::uint32_t(header[at + 2]) << 16 | std::uint32_t(header[at + 3]) << 24;
  };
  constexpr std::uint32_t kMagic = 0x46546C67u, kJsonChunk = 0x4E4F534Au;  // "glTF", "JSON"
  // The header's lengths are the file's word: held to its real size before
  // any allocation (a 20-byte file may claim a 4 GiB chunk).
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  const std::uint32_t chunk_length = word(12);
  if (ec || word(0) != kMagic || word(16) != kJsonChunk || chunk_length > size) return {};
  std::string text(chunk_length, '\0');
  if (!file.read(text.data(), chunk_length)) return {};
  return text;
}

}  // namespace

std::vector<std::string> gltf_buffer_files(const std::string& path) {
  const std::string ext = mesh_extension(path);
  if (ext != ".gltf" && ext != ".glb") return {};
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return {};
  const nlohmann::json doc =
      nlohmann::json::parse(gltf_json_text(path, ext == ".glb"), nullptr, false);
  if (!doc.is_object() || !doc.contains("buffers") || !doc["buffers"].is_array()) return {};
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::vector<std::string> files;
  for (const nlohmann::json& buffer : doc["buffers"]) {
    if (!buffer.is_object() || !buffer.contains("uri") || !buffer["uri"].is_string()) continue;
    const std::string uri = buffer["uri"].get<std::string>();
    if (uri.empty() || uri.rfind("data:", 0) == 0) continue;
    const std::string file = (folder / percent_decoded(uri)).string();
    if (std::find(files.begin(), files.end(), file) == files.end()) files.push_back(file);
  }
  return files;
}

}  // namespace smoothrt
