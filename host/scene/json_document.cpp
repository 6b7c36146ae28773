// The tree is built by our own SAX handler rather than nlohmann's parse():
// its callback parser, which a line-number tracker would need, scans the
// whole parent array each time an object ends (quadratic in the number of
// lights), and ordered_json's operator[] searches every member before adding
// one (quadratic in the number of materials). Here members are appended and
// duplicates found by a hash set, so parsing is linear in the text.
#include "scene/json_document.h"

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <unordered_set>
#include <utility>
#include <vector>

#include "scene/json_locations.h"
#include "scene/json_text_scan.h"
#include "util/errors.h"

namespace smoothrt {
namespace {

using Json = SceneJson;

// A pointer into the text that calls `report` each time it crosses a MiB
// boundary: nlohmann's input adapter takes any forward iterator over chars,
// and its SAX events say nothing about where the parser is.
class ProgressIterator {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  struct Reporter {
    const char* begin;
    double size;
    const std::function<void(double)>* report;
  };
  static constexpr std::uintptr_t kStepMask = (std::uintptr_t(1) << 20) - 1;

  ProgressIterator() = default;
  ProgressIterator(const char* at, const Reporter* reporter) : at_(at), reporter_(reporter) {}
  reference operator*() const { return *at_; }
  ProgressIterator& operator++() {
    ++at_;
    if ((reinterpret_cast<std::uintptr_t>(at_) & kStepMask) == 0 && reporter_)
      (*reporter_->report)(double(at_ - reporter_->begin) / reporter_->size);
    return *this;
  }
  ProgressIterator operator++(int) {
    ProgressIterator before = *this;
    ++*this;
    return before;
  }
  bool operator==(const ProgressIterator& other) const { return at_ == other.at_; }

 private:
  const char* at_ = nullptr;
  const Reporter* reporter_ = nullptr;
};

// nlohmann's message without its "[json.exception...] parse error at line L,
// column C: " prefix, which we state our own way.
std::string strip_nlohmann_prefix(const std::string& what) {
  std::size_t column = what.find("column ");
  if (column == std::string::npos) return what;
  std::size_t colon = what.find(": ", column);
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

// Objects with fewer members than this are searched for a duplicate key
// member by member; larger ones keep a hash set of their keys.
constexpr std::size_t kKeysSearchedInPlace = 8;

// Elements or members a new array or object has room for.
constexpr std::size_t kElementsReserved = 4;

// Builds the tree from nlohmann's SAX events (the interface of
// nlohmann::json_sax) and counts the values it has seen, which is all the
// error messages need to find a line (json_text_scan.h).
class TreeBuilder {
 public:
  TreeBuilder(std::string_view text, const std::string& path, int max_depth)
      : text_(text), path_(path), max_depth_(static_cast<std::size_t>(max_depth)) {}

  Json take_root() { return std::move(root_); }

  bool null() { return add(nullptr); }
  bool boolean(bool v) { return add(v); }
  bool number_integer(Json::number_integer_t v) { return add(v); }
  bool number_unsigned(Json::number_unsigned_t v) { return add(v); }
  bool number_float(Json::number_float_t v, const Json::string_t&) { return add(v); }
  bool string(Json::string_t& v) { return add(std::move(v)); }
  bool binary(Json::binary_t& v) { return add(std::move(v)); }  // not in JSON text
  bool start_object(std::size_t) { return open(Json::value_t::object); }
  bool start_array(std::size_t) { return open(Json::value_t::array); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(Json::string_t& key) {
    Open& object = open_.back();
    Json::object_t& members = object.value->get_ref<Json::object_t&>();
    if (is_duplicate(object, members, key))
      throw InputError(path_, line_of_value(text_, values_),
                       pointer_of_open() + "/" + escape_pointer_token(key) + ": duplicate key '" +
                           key + "'");
    // std::vector's emplace_back: ordered_map's own emplace would search.
    members.emplace_back(std::move(key), nullptr);
    member_ = &members.back().second;
    return true;
  }

  bool parse_error(std::size_t position, const std::string& token, const Json::exception& e) {
    // `position` counts the bytes read, so the offending one is at position - 1.
    const TextPosition at = position_of_byte(text_, position > 0 ? position - 1 : 0);
    // 406 is the one out_of_range of a parse: a number that overflows a double.
    if (e.id == 406) throw InputError(path_, at.line, "the number " + token + " is too large");
    throw InputError(path_, at.line,
                     "invalid JSON (column " + std::to_string(at.column) +
                         "): " + strip_nlohmann_prefix(e.what()));
  }

 private:
  struct Open {
    Json* value;
    std::unordered_set<std::string> keys;  // objects past kKeysSearchedInPlace only
  };

  template <class Value>
  bool add(Value&& v) {
    place(Json(std::forward<Value>(v)));
    return true;
  }

  // Stores a value where the parser is: the root, the end of the open array,
  // or the member whose key came last.
  Json* place(Json&& v) {
    ++values_;
    if (open_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    Json& parent = *open_.back().value;
    if (parent.is_array()) {
      Json::array_t& elements = parent.get_ref<Json::array_t&>();
      elements.push_back(std::move(v));
      return &elements.back();
    }
    *member_ = std::move(v);
    return member_;
  }

  bool open(Json::value_t type) {
    if (open_.size() >= max_depth_)
      throw InputError(path_, line_of_value(text_, values_),
                       "arrays and objects nested deeper than " + std::to_string(max_depth_) +
                           " levels");
    // A container's address is stable while it is open: only the innermost
    // open container grows.
    Json* container = place(Json(type));
    // Room for a vector or a light's members from the start: growing there
    // one by one was a third of the allocations.
    if (type == Json::value_t::array)
      container->get_ref<Json::array_t&>().reserve(kElementsReserved);
    else
      container->get_ref<Json::object_t&>().reserve(kElementsReserved);
    open_.push_back({container, {}});
    return true;
  }

  bool close() {
    open_.pop_back();
    return true;
  }

  static bool is_duplicate(Open& object, const Json::object_t& members, const std::string& key) {
    if (members.size() < kKeysSearchedInPlace)
      return std::any_of(members.begin(), members.end(),
                         [&](const auto& member) { return member.first == key; });
    if (object.keys.empty())
      for (const auto& member : members) object.keys.insert(member.first);
    return !object.keys.insert(key).second;
  }

  // The JSON pointer of the innermost open container: each open container is
  // the last element or member of the one around it.
  std::string pointer_of_open() const {
    std::string pointer;
    for (std::size_t i = 1; i < open_.size(); ++i) {
      const Json& parent = *open_[i - 1].value;
      pointer += "/" + (parent.is_array()
                            ? std::to_string(parent.size() - 1)
                            : escape_pointer_token(parent.get_ref<const Json::object_t&>().back().first));
    }
    return pointer;
  }

  std::string_view text_;
  const std::string& path_;
  std::size_t max_depth_;
  Json root_;
  std::vector<Open> open_;
  Json* member_ = nullptr;
  std::size_t values_ = 0;  // values started so far, in document order
};

}  // namespace

SceneJson parse_json_document(std::string_view text, const std::string& path, int max_depth,
                              const std::function<void(double)>& progress) {
  TreeBuilder builder(text, path, max_depth);
  const ProgressIterator::Reporter reporter{text.data(), double(std::max<std::size_t>(text.size(), 1)),
                                            &progress};
  const ProgressIterator::Reporter* report = progress ? &reporter : nullptr;
  Json::sax_parse(ProgressIterator(text.data(), report),
                  ProgressIterator(text.data() + text.size(), report), &builder);
  return builder.take_root();
}

}  // namespace smoothrt
