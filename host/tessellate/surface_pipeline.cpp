#include "tessellate/surface_pipeline.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <utility>

#include "mesh/mesh_import.h"
#include "smooth/smooth_surface.h"
#include "tessellate/tessellator.h"
#include "util/errors.h"

namespace smoothrt {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

std::uint64_t physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? std::uint64_t(pages) * std::uint64_t(page) : 0;
}

// Smoothing bulges past the input corners, so coordinates near the float
// limit can leave it: refuse rather than hand infinities to the tracer.
void check_finite(const TriMesh& mesh) {
  for (const glm::vec3& p : mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(
          "the smoothed surface does not fit in single precision (the coordinates are too "
          "close to 3.4e38); scale the mesh down");
}

}  // namespace

void check_memory_budget(std::uint64_t triangles, const std::string& what) {
  const std::uint64_t need = triangles * kBytesPerTriangleEstimate;
  const std::uint64_t have = physical_memory_bytes();
  // Leave a quarter of the machine to everything else.
  const std::uint64_t limit = have / 4 * 3;
  if (have > 0 && need > limit) {
    std::ostringstream msg;
    msg << "would produce " << triangles << " triangles, needing about " << (need >> 20)
        << " MiB, more than the " << (limit >> 20) << " MiB allowed (3/4 of this machine's "
        << (have >> 20) << " MiB); lower --level";
    throw InputError(what, 0, msg.str());
  }
}

void check_level(std::uint32_t level) {
  if (level < 1 || level > kMaxLevel)
    throw InputError("the tessellation level must be between 1 and " + std::to_string(kMaxLevel) +
                     ", got " + std::to_string(level));
}

TriMesh build_surface(const PolyMesh& mesh, const SurfaceOptions& options,
                      MeshDiagnostics& diagnostics, SurfaceTimings* timings,
                      std::optional<SmoothSurface>* surface_out) {
  check_level(options.level);
  auto start = Clock::now();
  report_stage(options.stage,
               options.smooth.mode == SmoothingMode::Flat ? "triangulating" : "smoothing");
  HalfEdgeMesh topology = analyse_input_topology(mesh, diagnostics);
  TriMesh out;
  if (options.smooth.mode == SmoothingMode::Flat) {
    if (timings) timings->smooth_ms = ms_since(start);
    start = Clock::now();
    out = tessellate_flat(mesh, topology);
  } else {
    SmoothSurface surface =
        build_smooth_surface(mesh, std::move(topology), options.smooth, &diagnostics);
    if (timings) timings->smooth_ms = ms_since(start);
    start = Clock::now();
    if (!options.patches()) {
      report_stage(options.stage, "tessellating at level " + std::to_string(options.level));
      out = tessellate(surface, options.level, options.normals);
    }
    if (surface_out) *surface_out = std::move(surface);
  }
  if (timings) timings->tessellate_ms = ms_since(start);
  check_finite(out);
  return out;
}

namespace {

ObjLoadOptions load_options(const SurfaceOptions& options) {
  return ObjLoadOptions{options.weld, options.keep_duplicates};
}

template <typename Load>
SurfaceInput read_surface_with(const std::string& path, const SurfaceOptions& options,
                               Load&& load) {
  check_level(options.level);
  report_stage(options.stage, path + ": loading");
  SurfaceInput input;
  input.name = path;
  const auto start = Clock::now();
  input.loaded = load();
  input.load_ms = ms_since(start);
  input.predicted_triangles =
      options.patches()
          ? 0
          : predicted_triangle_count(input.loaded.mesh, options.smooth.mode, options.level);
  check_memory_budget(input.predicted_triangles, path);
  return input;
}

}  // namespace

SurfaceInput read_surface_input(const std::string& path, const SurfaceOptions& options) {
  return read_surface_with(path, options, [&] { return load_mesh(path, load_options(options)); });
}

SurfaceInput read_surface_input_text(const std::string& text, const std::string& name,
                                     const SurfaceOptions& options) {
  return read_surface_with(name, options,
                           [&] { return parse_obj(text, name, load_options(options)); });
}

SurfaceResult build_surface_from_input(SurfaceInput input, const SurfaceOptions& options) {
  const std::string& path = input.name;
  // The stages of this mesh, named by its file.
  SurfaceOptions named = options;
  if (options.stage)
    named.stage = [&](const std::string& label) { options.stage(path + ": " + label); };
  SurfaceResult result;
  result.timings.load_ms = input.load_ms;
  result.diagnostics = input.loaded.diagnostics;
  result.input_faces = input.loaded.mesh.face_count();
  try {
    result.mesh = build_surface(input.loaded.mesh, named, result.diagnostics, &result.timings,
                                options.keep_surface || options.patches() ? &result.surface
                                                                          : nullptr);
  } catch (const InputError& e) {
    throw InputError(path, 0, e.what());  // name the file
  }
  if (options.keep_surface) result.input = std::move(input.loaded.mesh);
  return result;
}

SurfaceResult build_surface_from_file(const std::string& path, const SurfaceOptions& options) {
  return build_surface_from_input(read_surface_input(path, options), options);
}

SurfaceResult build_surface_from_text(const std::string& text, const std::string& name,
                                      const SurfaceOptions& options) {
  return build_surface_from_input(read_surface_input_text(text, name, options), options);
}

}  // namespace smoothrt
