// The public API's meshes: reading, smoothing and tessellating to arrays,
// writing OBJ.
#include <cmath>
#include <map>
#include <sstream>
#include <utility>

#include "api/api_options.h"
#include "mesh/mesh_cleanup.h"
#include "mesh/mesh_import.h"
#include "smoothrt/smoothrt.h"
#include "tessellate/surface_pipeline.h"
#include "tessellate/obj_writer.h"
#include "tessellate/tessellator.h"
#include "util/atomic_file.h"
#include "util/errors.h"

namespace smoothrt {
namespace {

// The arrays as a PolyMesh, every index and count checked; `name` stands for
// the arrays in messages, and each face is named by its index.
PolyMesh poly_mesh_from_arrays(std::span<const float> positions,
                               std::span<const std::uint32_t> face_sizes,
                               std::span<const std::uint32_t> face_vertices,
                               const std::string& name) {
  if (positions.size() % 3 != 0)
    throw InputError(name, 0, "positions hold " + std::to_string(positions.size()) +
                                  " floats, not 3 per vertex");
  if (face_sizes.empty()) throw InputError(name, 0, "no faces");
  PolyMesh mesh;
  const std::size_t vertex_count = positions.size() / 3;
  mesh.positions.reserve(vertex_count);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const glm::vec3 p(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw InputError(name, 0, "vertex " + std::to_string(v) + " is not a finite point");
    mesh.positions.push_back(p);
  }
  std::size_t next = 0;
  for (std::size_t f = 0; f < face_sizes.size(); ++f) {
    const std::uint32_t n = face_sizes[f];
    if (n < 3)
      throw InputError(name, 0, "face " + std::to_string(f) + " has " + std::to_string(n) +
                                    " corners; a face needs at least 3");
    if (n > face_vertices.size() - next)
      throw InputError(name, 0, "face_sizes add up to more than the " +
                                    std::to_string(face_vertices.size()) + " face_vertices");
    const std::span<const std::uint32_t> corners = face_vertices.subspan(next, n);
    for (std::uint32_t v : corners)
      if (v >= vertex_count)
        throw InputError(name, 0, "face " + std::to_string(f) + " uses vertex " +
                                      std::to_string(v) + " of " + std::to_string(vertex_count));
    mesh.add_face(corners);
    next += n;
  }
  if (next != face_vertices.size())
    throw InputError(name, 0, "face_sizes add up to " + std::to_string(next) + ", not the " +
                                  std::to_string(face_vertices.size()) + " face_vertices");
  return mesh;
}

// The tessellation as the public arrays. With `split`, one vertex per
// distinct (position, normal) pair, so that the three arrays share one index:
// where TriMesh gives a triangle corner a normal index of its own (sharp
// edges, flat faces) that corner becomes a vertex of its own. Without, the
// normal indices are kept as they are.
SmoothMesh arrays_from_tri_mesh(const TriMesh& mesh, std::vector<std::uint32_t> face_ids,
                                bool split) {
  SmoothMesh out;
  out.face_ids = std::move(face_ids);
  auto flatten = [](const auto& vectors, auto& into) {
    into.reserve(3 * vectors.size());
    for (const auto& v : vectors) into.insert(into.end(), {v.x, v.y, v.z});
  };
  if (mesh.normal_indices.empty() || !split) {
    flatten(mesh.positions, out.positions);
    flatten(mesh.normals, out.normals);
    flatten(mesh.triangles, out.triangles);
    flatten(mesh.normal_indices, out.normal_triangles);
    return out;
  }
  out.triangles.reserve(3 * mesh.triangles.size());
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> vertex_of;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      const std::pair key{mesh.triangles[t][c], mesh.normal_indices[t][c]};
      auto [it, added] = vertex_of.try_emplace(key, std::uint32_t(out.positions.size() / 3));
      if (added) {
        const glm::vec3 p = mesh.positions[key.first], n = mesh.normals[key.second];
        out.positions.insert(out.positions.end(), {p.x, p.y, p.z});
        out.normals.insert(out.normals.end(), {n.x, n.y, n.z});
      }
      out.triangles.push_back(it->second);
    }
  return out;
}

SmoothReport report_of(std::size_t input_faces, const MeshDiagnostics& d,
                       const SurfaceTimings& timings) {
  return SmoothReport{input_faces,   d.triangles,        d.quads,
                      d.ngons,       d.warnings(),       timings.smooth_ms,
                      timings.tessellate_ms};
}

// The input face of every triangle: of the surface's patches, or of the
// polygons themselves when flat.
std::vector<std::uint32_t> source_faces(const std::optional<SmoothSurface>& surface,
                                        const PolyMesh& mesh, std::uint32_t level) {
  return surface ? triangle_source_faces(*surface, level) : triangle_source_faces_flat(mesh);
}

}  // namespace

const char* version() { return SMOOTHRT_VERSION; }

MeshArrays read_mesh(const std::string& path) {
  const LoadedMesh loaded = load_mesh(path);
  const PolyMesh& m = loaded.mesh;
  MeshArrays out;
  out.positions.reserve(3 * m.positions.size());
  for (const glm::vec3& p : m.positions) out.positions.insert(out.positions.end(), {p.x, p.y, p.z});
  for (std::size_t f = 0; f < m.face_count(); ++f) out.face_sizes.push_back(m.face_size(f));
  out.face_vertices = m.face_vertices;
  return out;
}

SmoothMesh smooth(std::span<const float> positions, std::span<const std::uint32_t> face_sizes,
                  std::span<const std::uint32_t> face_vertices, const SmoothSettings& settings) {
  const std::string name = "mesh";
  const SurfaceOptions options = api::surface_options(settings);
  PolyMesh mesh = poly_mesh_from_arrays(positions, face_sizes, face_vertices, name);
  MeshDiagnostics diagnostics;
  std::vector<std::uint32_t> kept;
  clean_mesh(mesh, CleanupOptions{options.weld, options.keep_duplicates}, diagnostics, &kept);
  if (mesh.face_count() == 0)
    throw InputError(name, 0, "every face is degenerate: " + diagnostics.first_degenerate_reason);
  check_memory_budget(predicted_triangle_count(mesh, options.smooth.mode, options.level), name);
  std::optional<SmoothSurface> surface;
  SurfaceTimings timings;
  TriMesh tri;
  try {
    tri = build_surface(mesh, options, diagnostics, &timings, &surface);
  } catch (const InputError& e) {
    throw InputError(name, 0, e.what());
  }
  std::vector<std::uint32_t> faces = source_faces(surface, mesh, options.level);
  for (std::uint32_t& f : faces) f = kept[f];
  SmoothMesh out = arrays_from_tri_mesh(tri, std::move(faces), !settings.normal_indices);
  out.report = report_of(face_sizes.size(), diagnostics, timings);
  return out;
}

SmoothMesh smooth(const MeshArrays& mesh, const SmoothSettings& settings) {
  return smooth(mesh.positions, mesh.face_sizes, mesh.face_vertices, settings);
}

SmoothMesh smooth_file(const std::string& path, const SmoothSettings& settings) {
  SurfaceOptions options = api::surface_options(settings);
  options.keep_surface = true;  // the patches' source faces, or the flat polygons
  SurfaceResult result = build_surface_from_file(path, options);
  std::vector<std::uint32_t> faces = source_faces(result.surface, result.input, options.level);
  result.surface.reset();
  result.input = PolyMesh{};
  SmoothMesh out = arrays_from_tri_mesh(result.mesh, std::move(faces), !settings.normal_indices);
  out.report = report_of(result.input_faces, result.diagnostics, result.timings);
  return out;
}

void write_obj(const SmoothMesh& mesh, const std::string& path, const std::string& comment) {
  auto points = [&path](const std::vector<float>& xyz, const char* what) {
    if (xyz.size() % 3 != 0)
      throw InputError(path, 0, std::string("the mesh's ") + what + " are not 3 floats each");
    std::vector<glm::vec3> out(xyz.size() / 3);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
    return out;
  };
  auto corners = [&path](const std::vector<std::uint32_t>& ids, std::size_t count, const char* what) {
    if (ids.size() % 3 != 0) throw InputError(path, 0, std::string("the mesh's ") + what + " are not 3 indices each");
    std::vector<glm::uvec3> out(ids.size() / 3);
    for (std::size_t t = 0; t < out.size(); ++t) {
      out[t] = {ids[3 * t], ids[3 * t + 1], ids[3 * t + 2]};
      if (out[t].x >= count || out[t].y >= count || out[t].z >= count)
        throw InputError(path, 0, std::string("the mesh's ") + what + " " + std::to_string(t) +
                                      " names an index past the " + std::to_string(count) + " there are");
    }
    return out;
  };
  TriMesh tri;
  tri.positions = points(mesh.positions, "positions");
  tri.normals = points(mesh.normals, "normals");
  tri.triangles = corners(mesh.triangles, tri.positions.size(), "triangle");
  tri.normal_indices = corners(mesh.normal_triangles, tri.normals.size(), "normal triangle");
  if (tri.normal_indices.empty() ? tri.normals.size() != tri.positions.size()
                                 : tri.normal_indices.size() != tri.triangles.size())
    throw InputError(path, 0, "the mesh's normals do not match its positions and triangles");
  write_file_atomically(path, format_obj(tri, comment));
}

}  // namespace smoothrt
