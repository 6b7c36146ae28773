#include "render/tiling.h"

#include <charconv>

#include "util/errors.h"

namespace smoothrt {

namespace {

bool parse_u32(const char* first, const char* last, std::uint32_t& out) {
  const auto [end, error] = std::from_chars(first, last, out);
  return first != last && error == std::errc() && end == last;
}

}  // namespace

TileIndex parse_tile(const std::string& text) {
  const std::size_t slash = text.find('/');
  TileIndex tile;
  const char* s = text.data();
  if (slash == std::string::npos || !parse_u32(s, s + slash, tile.index) ||
      !parse_u32(s + slash + 1, s + text.size(), tile.count) || tile.count == 0 ||
      tile.index >= tile.count)
    throw InputError("--tile '" + text +
                     "': expected K/N with 0 <= K < N (e.g. --tile 0/8 for the top band of 8)");
  return tile;
}

RowBand tile_rows(TileIndex tile, std::uint32_t height) {
  if (tile.count > height)
    throw InputError("--tile " + std::to_string(tile.index) + "/" + std::to_string(tile.count) +
                     ": " + std::to_string(tile.count) + " bands of a " + std::to_string(height) +
                     "-row image would leave some empty; use at most " + std::to_string(height));
  auto edge = [&](std::uint64_t k) { return std::uint32_t(k * height / tile.count); };
  return {edge(tile.index), edge(std::uint64_t(tile.index) + 1)};
}

}  // namespace smoothrt
