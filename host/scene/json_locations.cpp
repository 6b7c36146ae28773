#include "scene/json_locations.h"

#include <charconv>
#include <vector>

#include "scene/json_text_scan.h"

namespace smoothrt {
namespace {

// The reference tokens of `pointer`, unescaped; none for "" (the root).
std::vector<std::string> pointer_tokens(const std::string& pointer) {
  std::vector<std::string> tokens;
  if (pointer.empty()) return tokens;
  for (std::size_t i = 1;; ++i) {  // pointer[0] is '/'
    std::string token;
    for (; i < pointer.size() && pointer[i] != '/'; ++i) {
      if (pointer[i] == '~' && i + 1 < pointer.size()) {
        token += pointer[i + 1] == '1' ? '/' : '~';
        ++i;
      } else {
        token += pointer[i];
      }
    }
    tokens.push_back(std::move(token));
    if (i >= pointer.size()) return tokens;
  }
}

// Values in the subtree of `value`, itself included: how far the next
// sibling is from it in document order.
std::size_t value_count(const SceneJson& value) {
  std::size_t n = 1;
  if (value.is_structured())
    for (const SceneJson& child : value) n += value_count(child);
  return n;
}

// The child of `container` that `token` names and, added to `ordinal`, the
// values before it; nullptr where there is none.
const SceneJson* child_named(const SceneJson& container, const std::string& token,
                             std::size_t& ordinal) {
  std::size_t before = 1;  // the container itself
  if (container.is_object()) {
    for (auto it = container.begin(); it != container.end(); ++it) {
      if (it.key() == token) {
        ordinal += before;
        return &it.value();
      }
      before += value_count(it.value());
    }
  } else if (container.is_array()) {
    std::size_t index = 0;
    const char* end = token.data() + token.size();
    if (token.empty() || std::from_chars(token.data(), end, index).ptr != end ||
        index >= container.size())
      return nullptr;
    for (std::size_t i = 0; i < index; ++i) before += value_count(container[i]);
    ordinal += before;
    return &container[index];
  }
  return nullptr;
}

}  // namespace

std::string escape_pointer_token(std::string_view key) {
  std::string out;
  out.reserve(key.size());
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string JsonPointer::str() const {
  if (!parent_) return "";
  return parent_->str() + "/" +
         (index_plus_one_ > 0 ? std::to_string(index_plus_one_ - 1) : escape_pointer_token(key_));
}

std::uint32_t line_of_pointer(const SceneJson& root, std::string_view text,
                              const std::string& pointer) {
  const SceneJson* value = &root;
  std::size_t ordinal = 0;
  for (const std::string& token : pointer_tokens(pointer)) {
    value = child_named(*value, token, ordinal);
    if (!value) break;
  }
  return line_of_value(text, ordinal);
}

}  // namespace smoothrt
