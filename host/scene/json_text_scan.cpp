#include "scene/json_text_scan.h"

#include <algorithm>
#include <cctype>
#include <vector>

namespace smoothrt {

TextPosition position_of_byte(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  const std::string_view before = text.substr(0, offset);
  TextPosition at;
  at.line = static_cast<std::uint32_t>(1 + std::count(before.begin(), before.end(), '\n'));
  const std::size_t last_newline = before.rfind('\n');
  at.column = offset - (last_newline == std::string_view::npos ? 0 : last_newline + 1) + 1;
  return at;
}

std::uint32_t line_of_value(std::string_view text, std::size_t ordinal) {
  // Whether each open container is an object, and whether an object expects
  // a key next (so that a string there is not a value).
  struct Container {
    bool is_object;
    bool expect_key;
  };
  std::vector<Container> open;
  std::size_t seen = 0;
  std::uint32_t line = 1;
  auto value_starts = [&] { return seen++ == ordinal; };
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (c == '"') {
      const bool is_key = !open.empty() && open.back().is_object && open.back().expect_key;
      if (!is_key && value_starts()) return line;
      for (++i; i < n && text[i] != '"'; ++i) {
        if (text[i] == '\\' && i + 1 < n) ++i;
        if (text[i] == '\n') ++line;  // invalid JSON, but keep counting honestly
      }
      ++i;
    } else if (c == '{' || c == '[') {
      if (value_starts()) return line;
      open.push_back({c == '{', c == '{'});
      ++i;
    } else if (c == '}' || c == ']') {
      if (!open.empty()) open.pop_back();
      ++i;
    } else if (c == ',' || c == ':') {
      if (!open.empty() && open.back().is_object) open.back().expect_key = (c == ',');
      ++i;
    } else if (c == '-' || (c >= '0' && c <= '9') || c == 't' || c == 'f' || c == 'n') {
      // A number or true/false/null: skip the whole token.
      if (value_starts()) return line;
      while (i < n && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '+' ||
                       text[i] == '-' || text[i] == '.'))
        ++i;
    } else {
      ++i;  // white space, or a byte order mark
    }
  }
  return 0;
}

}  // namespace smoothrt
