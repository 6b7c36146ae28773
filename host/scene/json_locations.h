// JSON pointers (RFC 6901) of a parsed scene and the lines of the text they
// name. Nothing is recorded while parsing: a line is looked up only for an
// error, by counting the values before the named one in the tree (members are
// in file order) and finding that value in the text.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "scene/json_document.h"

namespace smoothrt {

// One reference token: "~" is written "~0" and "/" is written "~1".
std::string escape_pointer_token(std::string_view key);

// A JSON pointer that is spelt out only when printed. A schema reader names
// every value it checks; building "/lights/123456/position/0" for each was
// most of the reading time of a scene with many lights. A pointer refers to
// its parent and its key: it must not outlive them.
class JsonPointer {
 public:
  JsonPointer() = default;  // "", the whole document
  JsonPointer operator/(std::string_view key) const { return JsonPointer(this, key, 0); }
  JsonPointer operator/(std::size_t index) const { return JsonPointer(this, {}, index + 1); }
  std::string str() const;

 private:
  JsonPointer(const JsonPointer* parent, std::string_view key, std::size_t index_plus_one)
      : parent_(parent), key_(key), index_plus_one_(index_plus_one) {}
  const JsonPointer* parent_ = nullptr;  // nullptr: the root
  std::string_view key_;                 // an object member's key, unescaped
  std::size_t index_plus_one_ = 0;       // an array element's index + 1; 0: a member
};

// The line where the value `pointer` names starts in `text`, the text `root`
// was parsed from. A pointer to something that is not in the file (a default
// found wrong) gets the line of its nearest enclosing value that is.
std::uint32_t line_of_pointer(const SceneJson& root, std::string_view text,
                              const std::string& pointer);

}  // namespace smoothrt
