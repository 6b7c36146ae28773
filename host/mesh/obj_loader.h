// Wavefront OBJ loading with validation that names the file and line.
#pragma once

#include <string>

#include "mesh/mesh_cleanup.h"
#include "mesh/poly_mesh.h"

namespace smoothrt {

// What loading repairs: welding and duplicate faces (mesh_cleanup.h).
using ObjLoadOptions = CleanupOptions;

struct LoadedMesh {
  PolyMesh mesh;
  MeshDiagnostics diagnostics;
};

// Loads `path`, keeping faces as authored (quads stay quads). Throws
// InputError for anything that cannot be a mesh: missing or unreadable file,
// binary data, no faces, a face with fewer than three vertices, an index out of
// range, a coordinate that is not a finite number. Tolerated problems
// (degenerate faces, repeated indices, unreferenced vertices) are repaired and
// counted in the diagnostics.
LoadedMesh load_obj(const std::string& path, const ObjLoadOptions& options = {});

// The same, from text already in memory; `name` stands for the file in messages.
LoadedMesh parse_obj(const std::string& text, const std::string& name,
                     const ObjLoadOptions& options = {});

}  // namespace smoothrt
