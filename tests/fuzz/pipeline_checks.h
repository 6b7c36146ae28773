// What every fuzz target over the mesh pipeline checks once a mesh is
// accepted: smoothing and tessellating it keeps its own promises (the
// triangle count predicted, indices in range, finite positions and unit
// normals). A broken promise aborts, as a crash would.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "mesh/obj_loader.h"
#include "tessellate/surface_pipeline.h"
#include "tessellate/tessellator.h"
#include "util/errors.h"

namespace smoothrt::fuzz {

// Keeps every run well under a second: a mutated face can ask for a very
// large fan, which is valid input but not what the fuzzer is after.
constexpr std::uint64_t kMaxTriangles = 200000;

[[noreturn]] inline void broken(const char* what, std::size_t index) {
  std::fprintf(stderr, "fuzz: %s (at %zu)\n", what, index);
  std::abort();
}

inline void check_mesh(const TriMesh& out, std::uint64_t predicted) {
  if (out.triangles.size() != predicted)
    broken("triangle count differs from predicted_triangle_count", out.triangles.size());
  if (out.normals.empty() && !out.triangles.empty()) broken("no normals", 0);
  for (std::size_t t = 0; t < out.triangles.size(); ++t) {
    const glm::uvec3 tri = out.triangles[t], nrm = out.normal_index(t);
    for (int k = 0; k < 3; ++k) {
      if (tri[k] >= out.positions.size()) broken("vertex index out of range", t);
      if (nrm[k] >= out.normals.size()) broken("normal index out of range", t);
    }
  }
  for (std::size_t v = 0; v < out.positions.size(); ++v)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(out.positions[v][k])) broken("position is not finite", v);
  for (std::size_t n = 0; n < out.normals.size(); ++n) {
    const glm::vec3 normal = out.normals[n];
    const float length = std::sqrt(normal.x * normal.x + normal.y * normal.y + normal.z * normal.z);
    if (!(std::fabs(length - 1.0f) < 1e-3f)) broken("normal is not unit length", n);
  }
}

// The options a fuzz input runs with, from its size, so that every seed is
// tried in every mode as the fuzzer grows and shrinks it, and a replay is
// reproducible.
inline SurfaceOptions options_for_size(std::size_t size) {
  static constexpr SmoothingMode kModes[] = {SmoothingMode::Auto, SmoothingMode::Flat,
                                             SmoothingMode::Bezier, SmoothingMode::Pn};
  SurfaceOptions options;
  options.smooth.mode = kModes[size % 4];
  options.level = 1 + static_cast<std::uint32_t>(size / 4 % 3);
  options.weld = size % 7 != 0;
  return options;
}

// Smooths and tessellates an accepted mesh and checks the result; an
// InputError on the way is a refusal, which is fine.
inline void smooth_and_check(LoadedMesh& loaded, const SurfaceOptions& options, const char* name) {
  try {
    const std::uint64_t predicted =
        predicted_triangle_count(loaded.mesh, options.smooth.mode, options.level);
    if (predicted > kMaxTriangles) return;
    check_memory_budget(predicted, name);
    const TriMesh out = build_surface(loaded.mesh, options, loaded.diagnostics);
    check_mesh(out, predicted);
  } catch (const InputError&) {
  }
}

}  // namespace smoothrt::fuzz
