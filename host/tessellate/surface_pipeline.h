// Load -> smooth -> tessellate for one mesh: what `smoothrt tessellate` writes
// and what every scene object is made of.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "mesh/obj_loader.h"
#include "scene/scene_desc.h"
#include "smooth/smooth_surface.h"
#include "smooth/smoothing_options.h"
#include "tessellate/tri_mesh.h"
#include "util/stage_callback.h"

namespace smoothrt {

struct SurfaceOptions {
  SmoothOptions smooth;
  std::uint32_t level = kDefaultLevel;
  NormalsMode normals = NormalsMode::Interpolated;  // flat mode: face normals either way
  bool weld = true;
  bool keep_duplicates = false;  // keep faces with the same corners as an earlier one
  bool keep_surface = false;  // also return the input mesh and the smooth surface (overlays)
  // Patches: smooth only, no tessellation (the surface is returned, the
  // mesh left empty), unless the mode is flat, which is triangles either way.
  GeometryKind geometry = GeometryKind::Triangles;
  bool patches() const {
    return geometry == GeometryKind::Patches && smooth.mode != SmoothingMode::Flat;
  }
  StageCallback stage;        // told as loading, smoothing and tessellating begin
};

struct SurfaceTimings {
  double load_ms = 0.0, smooth_ms = 0.0, tessellate_ms = 0.0;
};

struct SurfaceResult {
  TriMesh mesh;
  MeshDiagnostics diagnostics;
  std::size_t input_faces = 0;
  SurfaceTimings timings;
  // Only with SurfaceOptions::keep_surface (`surface` also in patch mode);
  // `surface` stays empty in flat mode.
  PolyMesh input;
  std::optional<SmoothSurface> surface;
};

// Bytes one output triangle costs at the peak of the pipeline (tessellated
// mesh, packed buffers, BVH build), used to refuse work that cannot fit.
inline constexpr std::uint64_t kBytesPerTriangleEstimate = 320;

// Smooths and tessellates an already loaded mesh; `surface_out`, when given,
// receives the smooth surface (untouched in flat mode). Throws InputError
// when the level is out of range, the result would not fit in memory, or the
// smoothed surface leaves single precision (coordinates near 3.4e38).
TriMesh build_surface(const PolyMesh& mesh, const SurfaceOptions& options,
                      MeshDiagnostics& diagnostics, SurfaceTimings* timings = nullptr,
                      std::optional<SmoothSurface>* surface_out = nullptr);

// `path` is any mesh format mesh/mesh_import.h reads, picked by its extension.
SurfaceResult build_surface_from_file(const std::string& path, const SurfaceOptions& options);
// The same from OBJ text in memory; `name` stands for the file in messages.
SurfaceResult build_surface_from_text(const std::string& text, const std::string& name,
                                      const SurfaceOptions& options);

// The same in two steps, for a scene: every object's mesh read and its
// output counted first, so that work the scene's meshes cannot fit together
// is refused before any of it is smoothed.
struct SurfaceInput {
  std::string name;  // the file, or what a text stands for, in messages
  LoadedMesh loaded;
  double load_ms = 0.0;
  std::uint64_t predicted_triangles = 0;  // what tessellation will make (0: patches)
};
// Each throws InputError as build_surface_from_* does for the mesh alone
// (its file's errors, more than the memory limit by itself).
SurfaceInput read_surface_input(const std::string& path, const SurfaceOptions& options);
SurfaceInput read_surface_input_text(const std::string& text, const std::string& name,
                                     const SurfaceOptions& options);
SurfaceResult build_surface_from_input(SurfaceInput input, const SurfaceOptions& options);

// Throws InputError unless 1 <= level <= kMaxLevel.
void check_level(std::uint32_t level);

// Throws InputError when `triangles` output triangles would need more memory
// than the limit applied (3/4 of this machine's); `what` names the input in
// the message.
void check_memory_budget(std::uint64_t triangles, const std::string& what);

}  // namespace smoothrt
