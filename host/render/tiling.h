// Splitting a frame across machines (SPEC section 8): the K-th of N
// horizontal bands of rows. The one mapping that `render --tile`, `stitch`
// and the cluster scripts (a Slurm array task id or a Kubernetes
// JOB_COMPLETION_INDEX passed as --tile K/N) all go through.
#pragma once

#include <cstdint>
#include <string>

namespace smoothrt {

// Rows [y0, y1) of a frame, row 0 the top.
struct RowBand {
  std::uint32_t y0 = 0, y1 = 0;
  std::uint32_t rows() const { return y1 - y0; }
  bool operator==(const RowBand&) const = default;
};

// Band K of N.
struct TileIndex {
  std::uint32_t index = 0, count = 1;
};

// "K/N" with 0 <= K < N. Throws InputError naming the flag otherwise.
TileIndex parse_tile(const std::string& text);

// Band K of N of a frame `height` rows tall: rows [floor(K*H/N),
// floor((K+1)*H/N)), so bands differ by at most one row, the top band is
// K = 0, and together the bands cover every row once. Throws InputError
// when N exceeds the height (a band would be empty).
RowBand tile_rows(TileIndex tile, std::uint32_t height);

}  // namespace smoothrt
