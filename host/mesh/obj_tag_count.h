// What `smoothrt info` reports of an OBJ's sharpness statements: smoothing
// groups (`s`) and OpenSubdiv crease tags (`t crease`), counted from the text
// only (what they do to the surface is the smoothing code's business).
#pragma once

#include <cstddef>
#include <string>

namespace smoothrt {

struct ObjTagCounts {
  std::size_t smoothing_statements = 0;  // `s` lines
  std::size_t smoothing_groups = 0;      // distinct group numbers other than 0
  std::size_t smoothing_off = 0;         // `s off` and `s 0` lines
  std::size_t crease_tags = 0;           // `t crease` lines
  std::size_t crease_edges = 0;          // edges they name: n - 1 for n vertex arguments
};

ObjTagCounts count_obj_tags(const std::string& text);

}  // namespace smoothrt
