// The whole smoothing step: input polygons -> patches -> smart edges ->
// edge curves -> control nets.
#pragma once

#include "mesh/half_edge.h"
#include "mesh/poly_mesh.h"
#include "smooth/control_nets.h"
#include "smooth/patch_mesh.h"
#include "smooth/smart_edges.h"
#include "smooth/smoothing_options.h"

namespace smoothrt {

struct SmoothSurface {
  PatchMesh patches;
  HalfEdgeMesh topology;  // of the patches
  std::vector<std::uint8_t> sharp;  // per edge of `topology`: 1 on a sharp edge
  SmartEdges smart_edges;
  std::vector<EdgeCurve> curves;
  ControlNets nets;
};

// The input mesh's own connectivity decides the face orientations used for
// the blended normals and fills the edge counts of `diagnostics`.
HalfEdgeMesh analyse_input_topology(const PolyMesh& mesh, MeshDiagnostics& diagnostics);

// Builds the smooth surface of a non-flat mode. `input_topology` (from
// analyse_input_topology) becomes the surface's own when no face is split, so
// pass it with std::move where it is not needed afterwards. The sharp edges
// options.sharp finds are counted in `diagnostics`, when given.
SmoothSurface build_smooth_surface(const PolyMesh& mesh, HalfEdgeMesh input_topology,
                                   const SmoothOptions& options,
                                   MeshDiagnostics* diagnostics = nullptr);

}  // namespace smoothrt
