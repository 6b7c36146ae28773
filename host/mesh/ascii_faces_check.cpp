#include "mesh/ascii_faces_check.h"

#include <cctype>
#include <cstdint>
#include <cstdlib>

#include "mesh/mesh_header_check.h"
#include "util/errors.h"

namespace smoothrt {
namespace {

// The whitespace-separated words of a text, each with its line number,
// from a starting offset; OFF's '#' comments (to the end of the line) left
// out where asked.
class Words {
 public:
  Words(const std::string& text, std::size_t pos, int line, bool comments)
      : text_(text), pos_(pos), line_(line), comments_(comments) {}

  // The next word, or false at the end of the text.
  bool next(std::string& word) {
    for (;;) {
      while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
        if (text_[pos_] == '\n') ++line_;
        ++pos_;
      }
      if (comments_ && pos_ < text_.size() && text_[pos_] == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        continue;
      }
      break;
    }
    if (pos_ >= text_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    word.assign(text_, start, pos_ - start);
    return true;
  }
  int line() const { return line_; }
  // The rest of the current line skipped (OFF: what follows a face's
  // indices, such as its colour).
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }

 private:
  const std::string& text_;
  std::size_t pos_;
  int line_;
  bool comments_;
};

// A decimal number. strtod reads hexadecimal too, which the readers do not;
// "nan" and "inf" pass here, for the loader's own message about them.
bool is_number(const std::string& word) {
  char* end = nullptr;
  std::strtod(word.c_str(), &end);
  return !word.empty() && end == word.c_str() + word.size() &&
         word.find_first_of("xX") == std::string::npos;
}

// A whole number from 0 to 2^32 - 1, as a vertex index or a list's length.
bool read_whole(const std::string& word, std::uint64_t& value) {
  if (word.empty() || word.size() > 10 || word.find_first_not_of("0123456789") != std::string::npos)
    return false;
  value = std::strtoull(word.c_str(), nullptr, 10);
  return value <= UINT32_MAX;
}

class FaceChecker {
 public:
  FaceChecker(const std::string& name, Words& words) : name_(name), words_(words) {}

  std::string next(const std::string& what) {
    std::string word;
    if (!words_.next(word))
      throw InputError(name_, words_.line(), "the file ends before " + what);
    return word;
  }
  void number(const std::string& what) {
    const std::string word = next(what);
    if (!is_number(word))
      throw InputError(name_, words_.line(), what + ": '" + word + "' is not a number");
  }
  std::uint64_t whole(const std::string& what) {
    const std::string word = next(what);
    std::uint64_t value = 0;
    if (!read_whole(word, value))
      throw InputError(name_, words_.line(), what + " '" + word + "' is not a whole number");
    return value;
  }
  // A face's corners: its length, then that many indices below `vertices`.
  void face(std::uint64_t f, std::uint64_t vertices) {
    const std::string what = "face " + std::to_string(f);
    const std::uint64_t corners = whole(what + "'s vertex count");
    for (std::uint64_t c = 0; c < corners; ++c) {
      const std::uint64_t index = whole(what + "'s vertex index");
      if (index >= vertices)
        throw InputError(name_, words_.line(),
                         what + "'s vertex index " + std::to_string(index) +
                             " is out of range: the file has " + std::to_string(vertices) +
                             " vertices" +
                             (vertices ? " (0 to " + std::to_string(vertices - 1) + ")" : ""));
    }
  }

 private:
  const std::string& name_;
  Words& words_;
};

// The header is read_ply_header's; check_declared_counts has held it to
// PLY's grammar already.
void check_ascii_ply(const std::string& bytes, const std::string& name) {
  const PlyHeader header = read_ply_header(bytes, name);
  if (header.binary) return;
  std::uint64_t vertices = 0;
  for (const PlyElement& e : header.elements)
    if (e.name == "vertex") vertices = e.count;
  Words words(bytes, header.body, header.body_line, false);
  FaceChecker check(name, words);
  // An element a line, as assimp reads them: what follows its properties
  // on the line is skipped.
  for (const PlyElement& e : header.elements) {
    for (std::uint64_t i = 0; i < e.count; ++i, words.skip_line()) {
      const std::string item = e.name + " " + std::to_string(i) + " of " + std::to_string(e.count);
      for (const PlyProperty& p : e.properties) {
        const bool indices = e.name == "face" && p.list &&
                             (p.name == "vertex_indices" || p.name == "vertex_index");
        if (indices) {
          check.face(i, vertices);
        } else if (p.list) {
          const std::uint64_t n = check.whole(item + ": the length of '" + p.name + "'");
          for (std::uint64_t k = 0; k < n; ++k) check.number(item + ": '" + p.name + "'");
        } else {
          check.number(item + ": '" + p.name + "'");
        }
      }
    }
  }
}

void check_off_faces(const std::string& bytes, const std::string& name) {
  Words words(bytes, 0, 1, true);
  FaceChecker check(name, words);
  const std::string keyword = check.next("the OFF keyword");
  if (keyword.find("OFF") == std::string::npos) return;
  // The plain layout only: the variants (COFF, NOFF, 4OFF, ...) add values
  // to every vertex line, which assimp's reader takes its own way.
  if (keyword != "OFF") return;
  const std::uint64_t vertices = check.whole("the vertex count");
  const std::uint64_t faces = check.whole("the face count");
  // One vertex, then one face, a line: what follows on a line (the edge
  // count, a face's colour) is skipped, as assimp's reader skips it.
  for (std::uint64_t v = 0; v < vertices; ++v) {
    words.skip_line();
    for (int k = 0; k < 3; ++k) check.number("vertex " + std::to_string(v));
  }
  for (std::uint64_t f = 0; f < faces; ++f) {
    words.skip_line();
    check.face(f, vertices);
  }
}

}  // namespace

void check_ascii_faces(const std::string& bytes, const std::string& name,
                       const std::string& extension) {
  if (starts_with_any_case(bytes, "ply")) {
    check_ascii_ply(bytes, name);
  } else if (extension == ".off") {
    check_off_faces(bytes, name);
  }
}

}  // namespace smoothrt
