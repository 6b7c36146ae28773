#include "mesh/mesh_header_check.h"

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

std::uint64_t ply_type_size(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "double" || type == "float64") return 8;
  return 4;  // int, uint, float and their sized names
}

// The leading digits of the next word, as assimp reads a count (strtoul10:
// "400000000'0" is 400000000); false when there are none.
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

void check_ply(const std::string& bytes, const std::string& name) {
  const std::size_t end = bytes.find("end_header");
  if (end == std::string::npos) return;
  const std::size_t body = bytes.find('\n', end);
  const std::size_t have = body == std::string::npos ? 0 : bytes.size() - body - 1;
  std::istringstream header(bytes.substr(0, end));
  std::string line;
  bool binary = false;
  std::uint64_t need = 0, count = 0, per_element = 0;
  auto close_element = [&] { need = plus(need, times(count, per_element)); };
  while (std::getline(header, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "format") {
      std::string format;
      words >> format;
      binary = format != "ascii";
    } else if (keyword == "element") {
      close_element();
      std::string element;
      words >> element;
      if (!read_count(words, count)) return;
      per_element = 0;
    } else if (keyword == "property") {
      std::string type;
      words >> type;
      if (type == "list") words >> type;  // the count's type: a list may be empty
      per_element += binary ? ply_type_size(type) : 2;
    }
  }
  close_element();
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

void check_declared_counts(const std::string& bytes, const std::string& name,
                           const std::string& extension) {
  if (extension == ".ply") check_ply(bytes, name);
  if (extension == ".off") check_off(bytes, name);
}

}  // namespace smoothrt
