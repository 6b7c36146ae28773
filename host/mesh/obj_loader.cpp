// OBJ parsing is tinyobjloader's; this file adds what it does not do: line
// numbers for every error, rejection of non-finite coordinates and binary
// data, and the repairs of mesh_cleanup.
#include "mesh/obj_loader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <tiny_obj_loader.h>

#include "mesh/mesh_cleanup.h"
#include "util/errors.h"
#include "util/input_file.h"

namespace smoothrt {
namespace {

// Where each `v` and `f` statement sits in the file, found by a first pass
// over the raw text, so errors found after tinyobjloader's parse can name a line.
struct LineIndex {
  std::vector<std::uint32_t> vertex_lines;
  std::vector<std::uint32_t> face_lines;
  std::vector<std::uint32_t> face_sizes;   // tinyobjloader keeps these in 8 bits
  std::vector<std::uint32_t> face_groups;  // the smoothing group in force at each face
  std::vector<CreaseTag> creases;          // 0-based vertex indices, as OpenSubdiv writes them
  // Where a comment starts on an `f` line, and its line's end: tinyobjloader
  // would read the '#' as a vertex index 0.
  std::vector<std::pair<std::size_t, std::size_t>> face_comments;
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Checks the coordinates of one `v` line: tinyobjloader reads "nan" as 0 and
// cannot report overflow, so the numbers are checked here with strtod.
void check_vertex_line(const std::string& name, std::uint32_t line_no, const char* p,
                       const char* end) {
  int coords = 0;
  while (p < end && coords < 3) {
    while (p < end && is_space(*p)) ++p;
    if (p >= end || *p == '#') break;
    const char* token_end = p;
    while (token_end < end && !is_space(*token_end)) ++token_end;
    std::string token(p, token_end);
    char* parsed_end = nullptr;
    errno = 0;
    double value = std::strtod(token.c_str(), &parsed_end);
    // strtod reads hexadecimal ("0x10") too, which tinyobjloader reads as 0.
    if (parsed_end == token.c_str() || *parsed_end != '\0' ||
        token.find_first_of("xX") != std::string::npos)
      throw InputError(name, line_no, "vertex coordinate '" + token + "' is not a number");
    if (!std::isfinite(value) || !std::isfinite(static_cast<float>(value)))
      throw InputError(name, line_no,
                       "vertex coordinate '" + token + "' is not a finite single-precision number");
    ++coords;
    p = token_end;
  }
  if (coords < 3) throw InputError(name, line_no, "a 'v' line needs three coordinates");
}

// Reads one OBJ index ([+-]digits) at p, or returns false. An index that
// does not fit an int is refused here: tinyobjloader reads it with atoi, and
// 99999999999999999999 would come back as -1, the last vertex.
bool read_index(const char*& p, const char* end, std::string& bad) {
  if (p < end && (*p == '-' || *p == '+')) ++p;
  const char* digits = p;
  long long value = 0;
  while (p < end && *p >= '0' && *p <= '9') {
    value = value * 10 + (*p - '0');
    if (value > 2147483647LL) {
      bad = "is too large";
      return false;
    }
    ++p;
  }
  if (p == digits) {
    bad = p < end && *p != '/' ? "is not an index" : "has a missing index";
    return false;
  }
  return true;
}

// Counts the vertex references of one `f` line, each of the form v, v/vt,
// v//vn or v/vt/vn; anything else is refused, naming the line (tinyobjloader
// would read "junk" as index 0 and report that instead).
int count_face_refs(const std::string& name, std::uint32_t line_no, const char* p,
                    const char* end) {
  int refs = 0;
  while (p < end) {
    while (p < end && is_space(*p)) ++p;
    if (p >= end || *p == '#') break;
    const char* token = p;
    const char* token_end = p;
    while (token_end < end && !is_space(*token_end) && *token_end != '#') ++token_end;
    std::string bad;
    bool ok = read_index(p, token_end, bad);  // v
    if (ok && p < token_end && *p == '/') {
      ++p;
      if (p == token_end || *p != '/') ok = read_index(p, token_end, bad);  // vt
      if (ok && p < token_end && *p == '/') {
        ++p;
        ok = read_index(p, token_end, bad);  // vn
      }
    }
    if (ok && p != token_end) {
      ok = false;
      bad = "is not of the form v, v/vt, v//vn or v/vt/vn";
    }
    if (!ok)
      throw InputError(name, line_no,
                       "face vertex '" + std::string(token, token_end) + "' " + bad);
    ++refs;
    p = token_end;
  }
  return refs;
}

// The whitespace-separated words of [p, end), up to a comment.
std::vector<std::string> words_of(const char* p, const char* end) {
  std::vector<std::string> words;
  while (p < end) {
    while (p < end && is_space(*p)) ++p;
    if (p >= end || *p == '#') break;
    const char* word_end = p;
    while (word_end < end && !is_space(*word_end)) ++word_end;
    words.emplace_back(p, word_end);
    p = word_end;
  }
  return words;
}

// A decimal integer in [0, 2^32 - 2] (the whole word), or nothing.
std::optional<std::uint32_t> whole_uint(const std::string& word) {
  std::uint32_t value = 0;
  auto [ptr, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || ptr != word.data() + word.size() || value == kDefaultSmoothingGroup)
    return std::nullopt;
  return value;
}

// `s off`, `s 0` or `s N`: the smoothing group of the faces that follow.
std::uint32_t parse_smoothing_line(const std::string& name, std::uint32_t line_no,
                                   const char* p, const char* end) {
  const std::vector<std::string> words = words_of(p, end);
  if (words.size() == 1) {
    std::string word = words[0];
    for (char& c : word) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (word == "off") return kSmoothingOff;
    if (auto group = whole_uint(word)) return *group;
  }
  throw InputError(name, line_no,
                   "a smoothing group statement must be 's off' or 's N' with N a "
                   "non-negative integer");
}

// `t crease 2/1/0 a b sharpness`: OpenSubdiv's crease tag, vertex pairs
// (a, b), (c, d), ... with one sharpness for all or one per pair. Pairs of
// sharpness > 0 become sharp edges (there is no semi-sharp: any crease is
// sharp). Other tags (corner, hole, interpolateboundary, ...) are ignored.
void parse_tag_line(const std::string& name, std::uint32_t line_no, const char* p,
                    const char* end, std::vector<CreaseTag>& creases) {
  const std::vector<std::string> words = words_of(p, end);
  if (words.empty() || words[0] != "crease") return;
  auto bad = [&](const std::string& what) {
    throw InputError(name, line_no, "crease tag: " + what +
                                        " (expected 't crease 2/1/0 VERTEX VERTEX SHARPNESS', "
                                        "0-based vertex indices)");
  };
  std::uint32_t counts[3] = {0, 0, 0};
  if (words.size() < 2 ||
      std::sscanf(words[1].c_str(), "%u/%u/%u", &counts[0], &counts[1], &counts[2]) != 3)
    bad("no argument counts");
  const std::uint32_t ints = counts[0], floats = counts[1];
  if (ints < 2 || ints % 2 != 0) bad("needs pairs of vertex indices");
  if (floats < 1) bad("needs a sharpness");
  if (words.size() < 2 + std::size_t(ints) + floats) bad("fewer arguments than its counts say");
  std::vector<double> sharpness(floats);
  for (std::uint32_t k = 0; k < floats; ++k) {
    const std::string& word = words[2 + ints + k];
    char* parsed_end = nullptr;
    sharpness[k] = std::strtod(word.c_str(), &parsed_end);
    if (parsed_end == word.c_str() || *parsed_end != '\0' || !std::isfinite(sharpness[k]))
      bad("sharpness '" + word + "' is not a number");
  }
  for (std::uint32_t j = 0; j < ints; j += 2) {
    const auto a = whole_uint(words[2 + j]), b = whole_uint(words[3 + j]);
    if (!a || !b) bad("vertex index '" + words[2 + j + (a ? 1 : 0)] + "' is not a 0-based index");
    if (sharpness[floats > 1 ? std::min(j / 2, floats - 1) : 0] > 0.0)
      creases.push_back({{*a, *b}, line_no});
  }
}

LineIndex index_lines(const std::string& text, const std::string& name) {
  LineIndex index;
  std::uint32_t group = kDefaultSmoothingGroup;
  std::uint32_t line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    ++line_no;
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    const char* p = text.data() + pos;
    const char* end = text.data() + eol;
    for (const char* c = p; c < end; ++c) {
      auto byte = static_cast<unsigned char>(*c);
      if (byte == 0 || (byte < 0x20 && !is_space(*c)))
        throw InputError(name, line_no, "binary data, not a Wavefront OBJ text file");
    }
    while (p < end && is_space(*p)) ++p;
    // A statement's keyword: followed by a space, or alone on its line (a
    // bare "v" or "f", which tinyobjloader would skip without a word).
    auto is_keyword = [&](char k) {
      return end - p >= 1 && p[0] == k && (end - p == 1 || is_space(p[1]));
    };
    if (is_keyword('v')) {
      index.vertex_lines.push_back(line_no);
      check_vertex_line(name, line_no, p + 1, end);
    } else if (is_keyword('f')) {
      index.face_lines.push_back(line_no);
      index.face_groups.push_back(group);
      if (const char* hash = std::find(p, end, '#'); hash != end)
        index.face_comments.emplace_back(hash - text.data(), end - text.data());
      int refs = count_face_refs(name, line_no, p + 1, end);
      index.face_sizes.push_back(static_cast<std::uint32_t>(refs));
      if (refs < 3)
        throw InputError(name, line_no,
                         "a face needs at least 3 vertices, this one has " + std::to_string(refs));
    } else if (end - p >= 2 && p[0] == 's' && is_space(p[1])) {
      group = parse_smoothing_line(name, line_no, p + 2, end);
    } else if (end - p >= 2 && p[0] == 't' && is_space(p[1])) {
      parse_tag_line(name, line_no, p + 2, end, index.creases);
    }
    pos = eol + 1;
  }
  return index;
}

// tinyobjloader's error text names a line as "line N."; pull it out so our
// message has the file:line: form of every other error.
std::size_t line_in_tinyobj_message(const std::string& message) {
  std::size_t at = message.find("line ");
  if (at == std::string::npos) return 0;
  return std::strtoul(message.c_str() + at + 5, nullptr, 10);
}

}  // namespace

LoadedMesh parse_obj(const std::string& text, const std::string& name,
                     const ObjLoadOptions& options) {
  // tinyobjloader does not expect a byte-order mark; drop it before either pass.
  const std::string body = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? text.substr(3) : text;
  LineIndex index = index_lines(body, name);
  if (index.face_lines.empty()) throw InputError(name, 0, "no faces ('f' lines) in the file");

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  // Comments on face lines blanked out (in a copy, and only when there are
  // any), so that tinyobjloader sees the faces the line index counted.
  std::string uncommented;
  if (!index.face_comments.empty()) {
    uncommented = body;
    for (const auto& [from, to] : index.face_comments)
      std::fill(uncommented.begin() + std::ptrdiff_t(from),
                uncommented.begin() + std::ptrdiff_t(to), ' ');
  }
  std::istringstream stream(index.face_comments.empty() ? body : uncommented);
  std::istringstream empty;  // materials are the scene file's business: mtllib is ignored
  tinyobj::MaterialStreamReader material_reader(empty);
  bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &stream,
                             &material_reader, /*triangulate=*/false);
  if (!ok || (!err.empty() && err.find("line") != std::string::npos)) {
    std::string what = err.empty() ? "cannot parse the file" : err;
    while (!what.empty() && (what.back() == '\n' || what.back() == '.')) what.pop_back();
    if (what.find("zero value for face index") != std::string::npos)
      what = "face index 0 is not valid (OBJ indices start at 1)";
    throw InputError(name, line_in_tinyobj_message(err), what);
  }

  PolyMesh mesh;
  const std::size_t vertex_count = attrib.vertices.size() / 3;
  if (vertex_count != index.vertex_lines.size())
    throw InputError(name, 0, "the 'v' lines could not all be read");
  mesh.positions.resize(vertex_count);
  for (std::size_t v = 0; v < vertex_count; ++v)
    mesh.positions[v] = {attrib.vertices[3 * v], attrib.vertices[3 * v + 1],
                         attrib.vertices[3 * v + 2]};

  // Shapes come in file order, and so do their faces, so the k-th face seen
  // here is the k-th `f` line of the file. Face sizes come from the line
  // index: tinyobjloader stores them in an unsigned char.
  std::size_t face_no = 0;
  std::vector<std::uint32_t> corners;
  for (const tinyobj::shape_t& shape : shapes) {
    std::size_t offset = 0;
    for (std::size_t k = 0; k < shape.mesh.num_face_vertices.size(); ++k) {
      if (face_no >= index.face_lines.size())
        throw InputError(name, 0, "the 'f' lines could not all be read");
      const std::uint32_t line = index.face_lines[face_no];
      const std::uint32_t count = index.face_sizes[face_no];
      if (offset + count > shape.mesh.indices.size())
        throw InputError(name, line, "cannot read this face");
      corners.clear();
      for (std::size_t c = 0; c < count; ++c) {
        int vi = shape.mesh.indices[offset + c].vertex_index;
        if (vi < 0 || static_cast<std::size_t>(vi) >= vertex_count) {
          // tinyobjloader resolved negative indices relative to the vertices
          // read so far; report the index the way the file wrote it.
          throw InputError(name, line,
                           "vertex index out of range (the face refers to vertex " +
                               std::to_string(vi + 1) + " of " + std::to_string(vertex_count) +
                               ")");
        }
        corners.push_back(static_cast<std::uint32_t>(vi));
      }
      mesh.add_face(corners, line, index.face_groups[face_no]);
      offset += count;
      ++face_no;
    }
  }
  if (face_no != index.face_lines.size())
    throw InputError(name, 0, "the 'f' lines could not all be read");
  for (const CreaseTag& crease : index.creases)
    for (std::uint32_t v : crease.vertices)
      if (v >= vertex_count)
        throw InputError(name, crease.line,
                         "crease tag: vertex index " + std::to_string(v) +
                             " out of range (0-based, the file has " +
                             std::to_string(vertex_count) + " vertices)");
  mesh.creases = std::move(index.creases);

  LoadedMesh loaded;
  loaded.mesh = std::move(mesh);
  clean_mesh(loaded.mesh, options, loaded.diagnostics);
  if (loaded.mesh.face_count() == 0)
    throw InputError(name, loaded.diagnostics.first_degenerate_line,
                     "every face is degenerate; the first, on this line, " +
                         loaded.diagnostics.first_degenerate_reason);
  return loaded;
}

LoadedMesh load_obj(const std::string& path, const ObjLoadOptions& options) {
  return parse_obj(read_input_file(path), path, options);
}

}  // namespace smoothrt
