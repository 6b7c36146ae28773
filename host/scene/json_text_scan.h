// Line numbers in raw JSON text, for error messages. nlohmann-json reports
// where a syntax error is but not where a value is; these walks of the text
// answer that, only when an error needs it (each is one linear pass).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace smoothrt {

// Where a byte of the text is: 1-based line and column (columns count bytes).
struct TextPosition {
  std::uint32_t line = 1;
  std::size_t column = 1;
};
TextPosition position_of_byte(std::string_view text, std::size_t offset);

// The line where the `ordinal`-th value of the text starts, counting every
// value (objects, arrays, strings that are not keys, numbers, literals) in
// document order from 0 for the top-level value: the order in which a JSON
// parser's SAX events see them. 0 when the text has fewer values. Correct for
// any text whose first `ordinal` values are valid JSON, so it may be asked
// about a prefix the parser accepted before it failed.
std::uint32_t line_of_value(std::string_view text, std::size_t ordinal);

}  // namespace smoothrt
