// The public API's mesh arrays (positions, face sizes, face vertices) as a
// PolyMesh, checked once for smooth() and Scene::from_mesh alike.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "mesh/poly_mesh.h"

namespace smoothrt::api {

// Every index and count checked: InputError "NAME: face F uses vertex V of N"
// and the like, `name` standing for the arrays and each face named by its
// index.
PolyMesh poly_mesh_from_arrays(std::span<const float> positions,
                               std::span<const std::uint32_t> face_sizes,
                               std::span<const std::uint32_t> face_vertices,
                               const std::string& name);

}  // namespace smoothrt::api
