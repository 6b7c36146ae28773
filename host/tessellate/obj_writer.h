// Writes a tessellated mesh as Wavefront OBJ: v, vn and f lines, each shared
// vertex once.
#pragma once

#include <string>

#include "tessellate/tri_mesh.h"

namespace smoothrt {

// Text of the OBJ file. Positions and normals are printed with 9 significant
// digits, enough to read back the same float.
std::string format_obj(const TriMesh& mesh, const std::string& comment);

}  // namespace smoothrt
