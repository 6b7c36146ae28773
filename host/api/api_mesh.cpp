// The public API's meshes: reading, smoothing and tessellating to arrays,
// writing OBJ.
#include <cmath>
#include <map>
#include <utility>

#include "api/api_options.h"
#include "api/mesh_arrays.h"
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

// The tessellation as the public arrays. With `split`, one vertex per
// distinct (position, normal) pair, so that the three arrays share one index:
// where TriMesh gives a triangle corner a normal index of its own (sharp
// edges, flat faces) that corner becomes a vertex of its own. Without, the
// normal indices are kept as they are.
// `mesh` is consumed: each of its arrays is freed once flattened, so the
// peak holds little more than one copy of the mesh.
SmoothMesh arrays_from_tri_mesh(TriMesh&& mesh, std::vector<std::uint32_t> face_ids,
                                bool split) {
  SmoothMesh out;
  out.face_ids = std::move(face_ids);
  auto flatten = [](auto& vectors, auto& into) {
    into.reserve(3 * vectors.size());
    for (const auto& v : vectors) into.insert(into.end(), {v.x, v.y, v.z});
    std::remove_reference_t<decltype(vectors)>().swap(vectors);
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

// write_obj's inputs back as GLM vectors, each count and index checked;
// `what` names the array in messages about `path`.
std::vector<glm::vec3> vectors_from(const std::vector<float>& xyz, const std::string& path,
                                    const char* what) {
  if (xyz.size() % 3 != 0)
    throw InputError(path, 0, std::string("the mesh's ") + what + " are not 3 floats each");
  std::vector<glm::vec3> out(xyz.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  return out;
}

std::vector<glm::uvec3> triangles_from(const std::vector<std::uint32_t>& ids, std::size_t count,
                                       const std::string& path, const char* what) {
  if (ids.size() % 3 != 0)
    throw InputError(path, 0, std::string("the mesh's ") + what + "s are not 3 indices each");
  std::vector<glm::uvec3> out(ids.size() / 3);
  for (std::size_t t = 0; t < out.size(); ++t) {
    out[t] = {ids[3 * t], ids[3 * t + 1], ids[3 * t + 2]};
    if (out[t].x >= count || out[t].y >= count || out[t].z >= count)
      throw InputError(path, 0, std::string("the mesh's ") + what + " " + std::to_string(t) +
                                    " names an index past the " + std::to_string(count) +
                                    " there are");
  }
  return out;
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
  PolyMesh mesh = api::poly_mesh_from_arrays(positions, face_sizes, face_vertices, name);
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
  SmoothMesh out =
      arrays_from_tri_mesh(std::move(tri), std::move(faces), !settings.normal_indices);
  out.report = report_of(mesh.face_count(), diagnostics, timings);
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
  SmoothMesh out =
      arrays_from_tri_mesh(std::move(result.mesh), std::move(faces), !settings.normal_indices);
  out.report = report_of(result.input_faces, result.diagnostics, result.timings);
  return out;
}

void write_obj(const SmoothMesh& mesh, const std::string& path, const std::string& comment) {
  TriMesh tri;
  tri.positions = vectors_from(mesh.positions, path, "positions");
  tri.normals = vectors_from(mesh.normals, path, "normals");
  tri.triangles = triangles_from(mesh.triangles, tri.positions.size(), path, "triangle");
  tri.normal_indices =
      triangles_from(mesh.normal_triangles, tri.normals.size(), path, "normal triangle");
  if (tri.normal_indices.empty() ? tri.normals.size() != tri.positions.size()
                                 : tri.normal_indices.size() != tri.triangles.size())
    throw InputError(path, 0, "the mesh's normals do not match its positions and triangles");
  write_file_atomically(path, format_obj(tri, comment));
}

}  // namespace smoothrt
