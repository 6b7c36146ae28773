// A file's own counts checked against its size before assimp reads it:
// assimp's PLY and OFF readers allocate what the header declares, so a
// 200-byte file declaring 4e9 vertices asks for 48 GB (std::bad_alloc at
// best, the machine's memory at worst).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace smoothrt {

// Throws InputError naming `name` when a PLY header (recognised by its
// content, "ply" in any case, as assimp does)'s elements (or an OFF
// header's vertex and face counts) need more bytes than follow the header:
// at least the sum of the property sizes per element in binary PLY, two
// characters per property in ASCII PLY, "0 0 0\n" per OFF vertex and
// "3 0 0 0\n" per OFF face; and a PLY header without end_header or with a
// property type PLY does not have (assimp's reader crashes on both). Other
// formats, and headers it cannot make out, pass (assimp's reader then has
// its say).
void check_declared_counts(const std::string& bytes, const std::string& name,
                           const std::string& extension);

// Whether the bytes start with `magic` (lower case), in any case: assimp
// picks its reader by content too ("plY" is a PLY to it, whatever the file's
// name).
bool starts_with_any_case(const std::string& bytes, const char* magic);

// A PLY header as read_ply_header finds it.
struct PlyProperty {
  std::string name;
  bool list = false;
  std::uint64_t min_bytes = 0;  // the least one value takes: its size in binary, 2 in ASCII
};
struct PlyElement {
  std::string name;
  std::uint64_t count = 0;  // saturating at 2^64 - 1
  std::vector<PlyProperty> properties;
};
struct PlyHeader {
  bool binary = false;
  std::vector<PlyElement> elements;
  std::size_t body = 0;  // the offset of the data after end_header
  int body_line = 0;     // and its line number
};

// The header of a PLY file, held to the format's grammar; throws InputError
// naming `name` where it breaks it (see check_declared_counts).
PlyHeader read_ply_header(const std::string& bytes, const std::string& name);

}  // namespace smoothrt
