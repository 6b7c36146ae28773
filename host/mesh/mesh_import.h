// One entry for every mesh file, by its extension (any case): OBJ through
// tinyobjloader (obj_loader.h, with line numbers in its errors), every other
// format assimp reads through assimp_loader.h.
#pragma once

#include <string>

#include "mesh/obj_loader.h"

namespace smoothrt {

// The extension of `path`, lower case, with the dot ("" when it has none).
std::string mesh_extension(const std::string& path);

// Whether `path` names a mesh format smoothrt reads.
bool is_mesh_path(const std::string& path);

// The formats named in messages and --help: ".obj, .ply, .stl, .off, .gltf,
// .glb, .fbx, .dae".
const char* mesh_formats_list();

// Loads the mesh at `path` with the loader its extension picks. Throws
// InputError naming the file for an extension no loader reads, and for
// everything the loaders refuse.
LoadedMesh load_mesh(const std::string& path, const CleanupOptions& options = {});

// The same from bytes in memory, `name`'s extension picking the loader.
LoadedMesh parse_mesh(const std::string& bytes, const std::string& name,
                      const CleanupOptions& options = {});

}  // namespace smoothrt
