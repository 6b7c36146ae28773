#include "mesh/mesh_header_check.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <sstream>

#include "util/errors.h"

namespace smoothrt {
namespace {

// Saturating: counts come from the file.
std::uint64_t times(std::uint64_t a, std::uint64_t b) {
  return b != 0 && a > UINT64_MAX / b ? UINT64_MAX : a * b;
}
std::uint64_t plus(std::uint64_t a, std::uint64_t b) {
  return a > UINT64_MAX - b ? UINT64_MAX : a + b;
}

// The bytes of a PLY scalar type, 0 for a name that is none.
std::uint64_t ply_type_size(const std::string& type) {
  static const std::pair<const char*, std::uint64_t> kTypes[] = {
      {"char", 1},   {"uchar", 1},  {"int8", 1},    {"uint8", 1},   {"short", 2},
      {"ushort", 2}, {"int16", 2},  {"uint16", 2},  {"int", 4},     {"uint", 4},
      {"int32", 4},  {"uint32", 4}, {"float", 4},   {"float32", 4}, {"double", 8},
      {"float64", 8}};
  for (const auto& [name, size] : kTypes)
    if (type == name) return size;
  return 0;
}

bool read_count(std::istringstream& words, std::uint64_t& count) {
  std::string token;
  words >> token;
  count = 0;
  std::size_t digits = 0;
  for (; digits < token.size() && token[digits] >= '0' && token[digits] <= '9'; ++digits)
    count = plus(times(count, 10), std::uint64_t(token[digits] - '0'));
  return digits > 0;
}

void refuse(const std::string& name, std::uint64_t need, std::size_t have) {
  throw InputError(name, 0,
                   "the header declares more data than the file holds (at least " +
                       (need == UINT64_MAX ? std::string("2^64") : std::to_string(need)) +
                       " bytes of data, the file has " + std::to_string(have) + ")");
}

}  // namespace

// assimp 5.2.5's PLY reader crashes on a header without end_header or with
// a property type it does not know, and loops for ever on an element line
// without a count (found by assimp_import_fuzz), so the header is held to
// the format's grammar here: ply, format, element NAME COUNT, property TYPE
// NAME (or list TYPE TYPE NAME), comment, obj_info, end_header.
PlyHeader read_ply_header(const std::string& bytes, const std::string& name) {
  auto bad = [&](const std::string& what) { throw InputError(name, 0, "the PLY header " + what); };
  PlyHeader header;
  bool ended = false;
  std::size_t pos = bytes.find('\n') + 1;  // after "ply"
  header.body_line = 2;
  while (pos > 0 && pos < bytes.size() && !ended) {
    std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) eol = bytes.size();
    const std::string line = bytes.substr(pos, eol - pos);
    pos = eol + 1;
    ++header.body_line;
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "comment" || keyword == "obj_info") continue;  // free text
    for (char c : line)
      if ((static_cast<unsigned char>(c) < 0x20 && c != '\r' && c != '\t') ||
          static_cast<unsigned char>(c) >= 0x7f)
        bad("holds binary data");
    if (keyword == "end_header") {
      ended = true;
    } else if (keyword == "format") {
      std::string format;
      words >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        bad("names no format PLY has: '" + line + "'");
      header.binary = format != "ascii";
    } else if (keyword == "element") {
      PlyElement element;
      std::string digits;
      words >> element.name >> digits;
      std::istringstream count_word(digits);
      if (element.name.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
          !read_count(count_word, element.count))
        bad("has an element without a count: '" + line + "'");
      header.elements.push_back(element);
    } else if (keyword == "property") {
      PlyProperty property;
      std::string type, item;
      words >> type;
      property.list = type == "list";
      if (property.list) words >> type >> item;  // the count's type (a list may be empty), the items'
      words >> property.name;
      const std::uint64_t size = ply_type_size(type);
      if (size == 0 || (property.list && ply_type_size(item) == 0))
        bad("has a property of unknown type: '" + line + "'");
      property.min_bytes = header.binary ? size : 2;
      if (!header.elements.empty()) header.elements.back().properties.push_back(property);
    } else if (!keyword.empty()) {
      bad("has a line PLY does not define: '" + line + "'");
    }
  }
  if (!ended) bad("has no end_header line");
  header.body = std::min(pos, bytes.size());
  return header;
}

namespace {

void check_ply(const std::string& bytes, const std::string& name) {
  const PlyHeader header = read_ply_header(bytes, name);
  std::uint64_t need = 0;
  for (const PlyElement& element : header.elements) {
    std::uint64_t per_element = 0;
    for (const PlyProperty& property : element.properties)
      per_element = plus(per_element, property.min_bytes);
    need = plus(need, times(element.count, per_element));
  }
  const std::size_t have = bytes.size() - header.body;
  if (need > have) refuse(name, need, have);
}

void check_off(const std::string& bytes, const std::string& name) {
  std::istringstream text(bytes);
  std::string line;
  std::getline(text, line);  // "OFF" (maybe with the counts after it)
  std::istringstream first(line);
  std::string keyword;
  first >> keyword;
  if (keyword.find("OFF") == std::string::npos) return;
  std::string rest;
  std::getline(first, rest);
  if (rest.find_first_not_of(" \t\r") == std::string::npos) {
    while (std::getline(text, line) && (line.empty() || line[0] == '#')) {
    }
    rest = line;
  }
  std::istringstream words(rest);
  std::uint64_t vertices = 0, faces = 0;
  if (!read_count(words, vertices) || !read_count(words, faces)) return;
  const std::uint64_t need = plus(times(vertices, 6), times(faces, 8));
  if (need > bytes.size()) refuse(name, need, bytes.size());
}

}  // namespace

bool starts_with_any_case(const std::string& bytes, const char* magic) {
  for (std::size_t i = 0; magic[i]; ++i)
    if (i >= bytes.size() || std::tolower(static_cast<unsigned char>(bytes[i])) != magic[i])
      return false;
  return true;
}

void check_declared_counts(const std::string& bytes, const std::string& name,
                           const std::string& extension) {
  if (starts_with_any_case(bytes, "ply")) check_ply(bytes, name);
  if (extension == ".off" || starts_with_any_case(bytes, "off")) check_off(bytes, name);
}

}  // namespace smoothrt
