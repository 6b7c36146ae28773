// A file's own counts checked against its size before assimp reads it:
// assimp's PLY and OFF readers allocate what the header declares, so a
// 200-byte file declaring 4e9 vertices asks for 48 GB (std::bad_alloc at
// best, the machine's memory at worst).
#pragma once

#include <string>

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

}  // namespace smoothrt
