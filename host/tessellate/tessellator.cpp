#include "tessellate/tessellator.h"

#include "mesh/mesh_cleanup.h"
#include "mesh/polygon_triangulation.h"
#include "smooth/vertex_normals.h"

namespace smoothrt {
namespace {

glm::vec3 unit_normal(const glm::dvec3& n, const glm::dvec3& fallback) {
  return glm::vec3(normalize_or(n, fallback));
}

// Output vertex ids of one patch's (L+1) x (L+1) lattice, resolved to the
// shared corner and edge vertices where the lattice point lies on them.
class LatticeIds {
 public:
  explicit LatticeIds(std::uint32_t level) : n_(level + 1), ids_(std::size_t(n_) * n_) {}
  std::uint32_t& at(std::uint32_t i, std::uint32_t j) { return ids_[std::size_t(j) * n_ + i]; }

 private:
  std::uint32_t n_;
  std::vector<std::uint32_t> ids_;
};

class Tessellator {
 public:
  Tessellator(const SmoothSurface& s, std::uint32_t level) : s_(s), L_(level), ids_(level) {
    for (std::uint32_t k = 0; k <= L_; ++k) basis_.push_back(bernstein3(double(k) / double(L_)));
  }

  TriMesh run() {
    reserve();
    emit_corners();
    emit_edges();
    for (std::uint32_t f = 0; f < s_.patches.patch_count(); ++f) {
      if (s_.patches.patch_size(f) == 4)
        emit_quad(f);
      else
        emit_triangle(f);
    }
    return std::move(out_);
  }

 private:
  // Every vector gets its final size up front: no reallocation while emitting.
  void reserve() {
    std::size_t vertices = s_.patches.positions.size() + s_.curves.size() * (L_ - 1);
    std::size_t triangles = 0;
    for (std::uint32_t f = 0; f < s_.patches.patch_count(); ++f) {
      const bool quad = s_.patches.patch_size(f) == 4;
      vertices += quad ? std::size_t(L_ - 1) * (L_ - 1) : std::size_t(L_ - 1) * (L_ - 2) / 2;
      triangles += (quad ? 2u : 1u) * std::size_t(L_) * L_;
    }
    out_.positions.reserve(vertices);
    out_.normals.reserve(vertices);
    out_.triangles.reserve(triangles);
  }

  std::uint32_t add_vertex(const glm::dvec3& p, const glm::vec3& n) {
    out_.positions.emplace_back(p);
    out_.normals.push_back(n);
    return static_cast<std::uint32_t>(out_.positions.size() - 1);
  }

  void emit_corners() {
    corner_id_.assign(s_.patches.positions.size(), 0);
    std::vector<bool> used(s_.patches.positions.size(), false);
    for (std::uint32_t v : s_.patches.face_vertices) used[v] = true;
    for (std::uint32_t v = 0; v < used.size(); ++v)
      if (used[v])
        corner_id_[v] = add_vertex(s_.patches.positions[v], glm::vec3(s_.patches.normals[v]));
  }

  void emit_edges() {
    edge_base_ = static_cast<std::uint32_t>(out_.positions.size());
    for (const EdgeCurve& c : s_.curves)
      for (std::uint32_t k = 1; k < L_; ++k) {
        const double u = double(k) / double(L_);
        add_vertex(evaluate_position(c, u), unit_normal(evaluate_normal(c, u), c.normal_start));
      }
  }

  // Id of sample k (0..L) along patch edge `local` (corner local -> local+1).
  std::uint32_t edge_sample(std::uint32_t patch, std::uint32_t local, std::uint32_t k) {
    const HalfEdge& he = s_.topology.half_edges[s_.topology.face_offsets[patch] + local];
    const auto& ends = s_.topology.edge_vertices[he.edge];
    const bool forward = he.origin == ends[0];
    const std::uint32_t kc = forward ? k : L_ - k;  // sample index in canonical direction
    if (kc == 0) return corner_id_[ends[0]];
    if (kc == L_) return corner_id_[ends[1]];
    return edge_base_ + he.edge * (L_ - 1) + (kc - 1);
  }

  void emit_quad(std::uint32_t f) {
    const QuadPatch& q = s_.nets.quads[s_.nets.patch_slot[f]];
    const glm::dvec3 fallback = q.corner_normals[0];
    for (std::uint32_t j = 0; j <= L_; ++j) {
      // One row shares its t: the column points are summed once per row.
      const auto columns = quad_columns(q, basis_[j]);
      for (std::uint32_t i = 0; i <= L_; ++i) {
        std::uint32_t id;
        if (j == 0) id = edge_sample(f, 0, i);
        else if (i == L_) id = edge_sample(f, 1, j);
        else if (j == L_) id = edge_sample(f, 2, L_ - i);
        else if (i == 0) id = edge_sample(f, 3, L_ - j);
        else {
          const double s = double(i) / L_, t = double(j) / L_;
          id = add_vertex(quad_point(columns, basis_[i]),
                          unit_normal(evaluate_normal(q, s, t), fallback));
        }
        ids_.at(i, j) = id;
      }
    }
    for (std::uint32_t j = 0; j < L_; ++j)
      for (std::uint32_t i = 0; i < L_; ++i) {
        const std::uint32_t a = ids_.at(i, j), b = ids_.at(i + 1, j), c = ids_.at(i + 1, j + 1),
                            d = ids_.at(i, j + 1);
        out_.triangles.push_back({a, b, c});
        out_.triangles.push_back({a, c, d});
      }
  }

  // Lattice (i, j): weight i/L on corner 0, j/L on corner 1, the rest on corner 2.
  void emit_triangle(std::uint32_t f) {
    const TriPatch& p = s_.nets.triangles[s_.nets.patch_slot[f]];
    for (std::uint32_t j = 0; j <= L_; ++j)
      for (std::uint32_t i = 0; i + j <= L_; ++i) {
        std::uint32_t id;
        if (i + j == L_) id = edge_sample(f, 0, j);   // corner 0 -> 1
        else if (i == 0) id = edge_sample(f, 1, L_ - j);  // corner 1 -> 2
        else if (j == 0) id = edge_sample(f, 2, i);   // corner 2 -> 0
        else {
          const double a0 = double(i) / L_, a1 = double(j) / L_, a2 = double(L_ - i - j) / L_;
          id = add_vertex(evaluate_position(p, a0, a1, a2),
                          unit_normal(evaluate_normal(p, a0, a1, a2), p.n200));
        }
        ids_.at(i, j) = id;
      }
    for (std::uint32_t j = 0; j < L_; ++j)
      for (std::uint32_t i = 0; i + j < L_; ++i) {
        out_.triangles.push_back({ids_.at(i, j), ids_.at(i + 1, j), ids_.at(i, j + 1)});
        if (i + j + 1 < L_)
          out_.triangles.push_back({ids_.at(i + 1, j), ids_.at(i + 1, j + 1), ids_.at(i, j + 1)});
      }
  }

  const SmoothSurface& s_;
  const std::uint32_t L_;
  LatticeIds ids_;
  std::vector<std::array<double, 4>> basis_;  // bernstein3(k / L), k = 0..L
  TriMesh out_;
  std::vector<std::uint32_t> corner_id_;
  std::uint32_t edge_base_ = 0;
};

}  // namespace

TriMesh tessellate(const SmoothSurface& surface, std::uint32_t level) {
  return Tessellator(surface, level).run();
}

TriMesh tessellate_flat(const PolyMesh& mesh, const HalfEdgeMesh& topo) {
  TriMesh out;
  out.positions = mesh.positions;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    auto c = mesh.face(f);
    const auto n = static_cast<std::uint32_t>(out.normals.size());
    out.normals.emplace_back(polygon_normal(mesh, f) * double(topo.face_orientation[f]));
    auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t d) {
      out.triangles.push_back({a, b, d});
      out.normal_indices.push_back({n, n, n});
    };
    if (c.size() == 3) {
      add(c[0], c[1], c[2]);
    } else if (c.size() == 4) {
      add(c[0], c[1], c[2]);
      add(c[0], c[2], c[3]);
    } else {
      const PolygonTriangulation split = triangulate_polygon(mesh, f);
      const auto hub = static_cast<std::uint32_t>(out.positions.size());
      if (split.is_fan()) out.positions.emplace_back(split.hub);
      split.for_each_triangle(c, hub, add);
    }
  }
  return out;
}

std::uint64_t predicted_triangle_count(const PolyMesh& mesh, SmoothingMode mode,
                                       std::uint32_t level) {
  const std::uint64_t L2 = mode == SmoothingMode::Flat ? 1 : std::uint64_t(level) * level;
  std::uint64_t total = 0;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const std::uint32_t n = mesh.face_size(f);
    total += (n == 3   ? 1
              : n == 4 ? 2
                       : triangulate_polygon(mesh, f).triangle_count(n)) *
             L2;
  }
  return total;
}

}  // namespace smoothrt
