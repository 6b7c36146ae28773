// The faces of an ASCII PLY or OFF file checked before assimp reads them.
// assimp's readers take what they can from a bad face and say nothing: an
// index "-1" or "x" is read as vertex 0, an index past the vertices is
// replaced by the last one, and a face count past the data repeats the last
// face. Each of those silently changes the surface.
#pragma once

#include <string>

namespace smoothrt {

// Throws InputError naming `name` and the line when, in an ASCII PLY (known
// by its content, as assimp knows it) or an OFF file, a value is not a
// number, a face's vertex index is not a whole number from 0 to the vertex
// count - 1, or the data ends before the header's counts are met. Binary PLY
// and every other format pass (assimp's validator and check_declared_counts
// cover them).
void check_ascii_faces(const std::string& bytes, const std::string& name,
                       const std::string& extension);

}  // namespace smoothrt
