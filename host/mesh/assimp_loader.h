// Every mesh format but OBJ, through assimp (Debian's libassimp 5.2): PLY,
// STL, OFF, glTF 2 (.gltf/.glb), FBX, Collada (.dae) and whatever else it
// reads. Polygons stay polygons (no triangulation); the meshes of a file are
// joined into one object (see load_with_assimp).
#pragma once

#include <string>

#include "mesh/obj_loader.h"

namespace smoothrt {

// Whether assimp has an importer for `extension` (lower case, with the dot:
// ".ply"). ".obj" is true too, but OBJ goes through obj_loader.h.
bool assimp_reads_extension(const std::string& extension);

// Loads `path`. Every mesh the file's node tree places is added once per
// node that names it, with the node's transforms applied (so a glTF, FBX or
// Collada scene keeps its layout, and Collada's Z_UP is turned to Y-up as
// assimp does); normals, UVs, materials, points and lines are ignored.
// assimp joins the vertices of each mesh that agree in every attribute
// (aiProcess_JoinIdenticalVertices); mesh_cleanup then welds equal positions
// across attributes and meshes (unless `options.weld` is off) as for OBJ.
// Throws InputError naming the file for anything that cannot be a mesh:
// missing, unreadable or empty file, a file assimp cannot read (binary
// garbage, a truncated file), an index out of range, a coordinate that is not
// a finite number (in the file or after a node's transform), no faces.
LoadedMesh load_with_assimp(const std::string& path, const CleanupOptions& options = {});

// The same from bytes in memory; `name` stands for the file in messages and
// its extension tells assimp the format (by content when it does not fit).
// External files (a .gltf's separate .bin) cannot be found from memory.
LoadedMesh parse_with_assimp(const std::string& bytes, const std::string& name,
                             const CleanupOptions& options = {});

}  // namespace smoothrt
