#include "tessellate/tessellator.h"

#include <algorithm>

#include "mesh/mesh_cleanup.h"
#include "mesh/polygon_triangulation.h"
#include "smooth/vertex_normals.h"
#include "util/huge_pages.h"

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
  Tessellator(const SmoothSurface& s, std::uint32_t level, NormalsMode normals)
      : s_(s),
        L_(level),
        ids_(level),
        nids_(level),
        geometric_(normals == NormalsMode::Geometric),
        split_(geometric_ || std::find(s.sharp.begin(), s.sharp.end(), 1) != s.sharp.end()) {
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
    place_extra_normals();
    return std::move(out_);
  }

 private:
  // Every vector gets its final size up front: no reallocation while emitting
  // (the normals of split sides and corners excepted).
  void reserve() {
    std::size_t vertices = s_.patches.positions.size() + s_.curves.size() * (L_ - 1);
    std::size_t triangles = 0, lattice = 0;
    for (std::uint32_t f = 0; f < s_.patches.patch_count(); ++f) {
      const bool quad = s_.patches.patch_size(f) == 4;
      vertices += quad ? std::size_t(L_ - 1) * (L_ - 1) : std::size_t(L_ - 1) * (L_ - 2) / 2;
      triangles += (quad ? 2u : 1u) * std::size_t(L_) * L_;
      lattice += quad ? std::size_t(L_ + 1) * (L_ + 1) : std::size_t(L_ + 1) * (L_ + 2) / 2;
    }
    reserve_on_huge_pages(out_.positions, vertices);
    reserve_on_huge_pages(out_.normals, geometric_ ? 0 : vertices);
    if (geometric_) reserve_on_huge_pages(extra_normals_, lattice);
    reserve_on_huge_pages(out_.triangles, triangles);
    if (split_) reserve_on_huge_pages(out_.normal_indices, triangles);
  }

  // A position and, unless every patch writes normals of its own
  // (geometric), the normal of the same index.
  std::uint32_t add_vertex(const glm::dvec3& p, const glm::vec3& n) {
    out_.positions.emplace_back(p);
    if (!geometric_) out_.normals.push_back(n);
    return static_cast<std::uint32_t>(out_.positions.size() - 1);
  }
  // A normal of its own, written after those that share their vertex's
  // index; its id is marked until place_extra_normals knows where that is.
  // (The mark bit is free: the memory budget keeps vertices far below 2^31.)
  static constexpr std::uint32_t kExtra = 0x80000000u;
  std::uint32_t add_normal(const glm::vec3& n) {
    extra_normals_.push_back(n);
    return kExtra | static_cast<std::uint32_t>(extra_normals_.size() - 1);
  }
  void place_extra_normals() {
    const auto base = static_cast<std::uint32_t>(out_.normals.size());
    for (glm::uvec3& t : out_.normal_indices)
      for (int c = 0; c < 3; ++c)
        if (t[c] & kExtra) t[c] = base + (t[c] & ~kExtra);
    out_.normals.insert(out_.normals.end(), extra_normals_.begin(), extra_normals_.end());
  }

  void emit_corners() {
    const PatchMesh& pm = s_.patches;
    corner_id_.assign(pm.positions.size(), 0);
    default_normal_.assign(pm.positions.size(), kNoHalfEdge);
    for (std::size_t slot = 0; slot < pm.face_vertices.size(); ++slot) {
      std::uint32_t& id = default_normal_[pm.face_vertices[slot]];
      if (id == kNoHalfEdge) id = pm.corner_normals[slot];
    }
    for (std::uint32_t v = 0; v < pm.positions.size(); ++v)
      if (default_normal_[v] != kNoHalfEdge)
        corner_id_[v] = add_vertex(pm.positions[v], glm::vec3(pm.normals[default_normal_[v]]));
  }

  void emit_edges() {
    edge_base_ = static_cast<std::uint32_t>(out_.positions.size());
    for (const EdgeCurve& c : s_.curves)
      for (std::uint32_t k = 1; k < L_; ++k) {
        const double u = double(k) / double(L_);
        add_vertex(evaluate_position(c, u), unit_normal(evaluate_normal(c.normals, u), c.normals.start));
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

  // Normal id of the same sample, as the patch's side of the edge sees it:
  // its own where a sharp edge gives this side other normals than the shared
  // ones (those of the edge's first half-edge).
  std::uint32_t edge_sample_normal(std::uint32_t patch, std::uint32_t local, std::uint32_t k) {
    const std::uint32_t h = s_.topology.face_offsets[patch] + local;
    const HalfEdge& he = s_.topology.half_edges[h];
    if (k == 0) return corner_normal(h);
    if (k == L_) return corner_normal(he.next);
    const std::uint32_t position = edge_sample(patch, local, k);
    const EdgeCurve& c = s_.curves[he.edge];
    if (!c.sharp || same_side_normals(h, c.first_half_edge)) return position;
    if (side_base_.empty()) side_base_.assign(s_.topology.half_edges.size(), kNoHalfEdge);
    if (side_base_[h] == kNoHalfEdge) {
      const EdgeNormals n = edge_normals_from(s_.patches, s_.topology, c, h);
      side_base_[h] = kExtra | static_cast<std::uint32_t>(extra_normals_.size());
      for (std::uint32_t kc = 1; kc < L_; ++kc)
        add_normal(unit_normal(evaluate_normal(n, double(kc) / double(L_)), n.start));
    }
    const bool forward = he.origin == s_.topology.edge_vertices[he.edge][0];
    return side_base_[h] + (forward ? k : L_ - k) - 1;
  }

  // Whether half-edges a and b of one edge see the same normals at both ends.
  bool same_side_normals(std::uint32_t a, std::uint32_t b) const {
    const auto& pm = s_.patches;
    const auto& ha = s_.topology.half_edges[a];
    const auto& hb = s_.topology.half_edges[b];
    const std::uint32_t a0 = pm.corner_normals[a], a1 = pm.corner_normals[ha.next];
    const std::uint32_t b0 = pm.corner_normals[b], b1 = pm.corner_normals[hb.next];
    return ha.origin == hb.origin ? a0 == b0 && a1 == b1 : a0 == b1 && a1 == b0;
  }

  // Output normal of patch corner `slot`: the vertex's own, or one written
  // once per further corner normal (the other sides of its sharp edges).
  std::uint32_t corner_normal(std::uint32_t slot) {
    const PatchMesh& pm = s_.patches;
    const std::uint32_t v = pm.face_vertices[slot], id = pm.corner_normals[slot];
    if (id == default_normal_[v]) return corner_id_[v];
    if (extra_normal_.empty()) extra_normal_.assign(pm.normals.size(), kNoHalfEdge);
    if (extra_normal_[id] == kNoHalfEdge) extra_normal_[id] = add_normal(glm::vec3(pm.normals[id]));
    return extra_normal_[id];
  }

  // The geometric normal of a patch at a lattice point, facing the side its
  // shading normal faces (a face wound against its neighbours has its
  // normals flipped); the shading normal where the derivatives are parallel.
  static glm::vec3 facing(const glm::dvec3& geometric, const glm::dvec3& shading) {
    const glm::dvec3 g = normalize_or(geometric, glm::dvec3(0.0));
    if (g == glm::dvec3(0.0)) return unit_normal(shading, shading);
    return glm::vec3(glm::dot(g, shading) < 0.0 ? -g : g);
  }

  // Both ids of lattice point (i, j), whose position id `id` is known.
  void set_lattice(std::uint32_t i, std::uint32_t j, std::uint32_t id, std::uint32_t normal) {
    ids_.at(i, j) = id;
    nids_.at(i, j) = normal;
  }

  void add_triangle(std::uint32_t ai, std::uint32_t aj, std::uint32_t bi, std::uint32_t bj,
                    std::uint32_t ci, std::uint32_t cj) {
    out_.triangles.push_back({ids_.at(ai, aj), ids_.at(bi, bj), ids_.at(ci, cj)});
    if (split_) out_.normal_indices.push_back({nids_.at(ai, aj), nids_.at(bi, bj), nids_.at(ci, cj)});
  }

  void emit_quad(std::uint32_t f) {
    const QuadPatch& q = s_.nets.quads[s_.nets.patch_slot[f]];
    const glm::dvec3 fallback = q.corner_normals[0];
    for (std::uint32_t j = 0; j <= L_; ++j) {
      // One row shares its t: the column points are summed once per row.
      const auto columns = quad_columns(q, basis_[j]);
      for (std::uint32_t i = 0; i <= L_; ++i) {
        const double s = double(i) / L_, t = double(j) / L_;
        std::uint32_t local = 4, k = 0;  // the patch edge the point is on, if any
        if (j == 0) local = 0, k = i;
        else if (i == L_) local = 1, k = j;
        else if (j == L_) local = 2, k = L_ - i;
        else if (i == 0) local = 3, k = L_ - j;
        std::uint32_t id, normal;
        if (local < 4) {
          id = edge_sample(f, local, k);
          normal = split_ && !geometric_ ? edge_sample_normal(f, local, k) : id;
        } else {
          id = add_vertex(quad_point(columns, basis_[i]),
                          unit_normal(evaluate_normal(q, s, t), fallback));
          normal = id;
        }
        if (geometric_)
          normal = add_normal(facing(evaluate_geometric_normal(q, s, t), evaluate_normal(q, s, t)));
        set_lattice(i, j, id, normal);
      }
    }
    for (std::uint32_t j = 0; j < L_; ++j)
      for (std::uint32_t i = 0; i < L_; ++i) {
        add_triangle(i, j, i + 1, j, i + 1, j + 1);
        add_triangle(i, j, i + 1, j + 1, i, j + 1);
      }
  }

  // Lattice (i, j): weight i/L on corner 0, j/L on corner 1, the rest on corner 2.
  void emit_triangle(std::uint32_t f) {
    const TriPatch& p = s_.nets.triangles[s_.nets.patch_slot[f]];
    for (std::uint32_t j = 0; j <= L_; ++j)
      for (std::uint32_t i = 0; i + j <= L_; ++i) {
        const double a0 = double(i) / L_, a1 = double(j) / L_, a2 = double(L_ - i - j) / L_;
        std::uint32_t local = 3, k = 0;
        if (i + j == L_) local = 0, k = j;        // corner 0 -> 1
        else if (i == 0) local = 1, k = L_ - j;   // corner 1 -> 2
        else if (j == 0) local = 2, k = i;        // corner 2 -> 0
        std::uint32_t id, normal;
        if (local < 3) {
          id = edge_sample(f, local, k);
          normal = split_ && !geometric_ ? edge_sample_normal(f, local, k) : id;
        } else {
          id = add_vertex(evaluate_position(p, a0, a1, a2),
                          unit_normal(evaluate_normal(p, a0, a1, a2), p.n200));
          normal = id;
        }
        if (geometric_)
          normal = add_normal(
              facing(evaluate_geometric_normal(p, a0, a1, a2), evaluate_normal(p, a0, a1, a2)));
        set_lattice(i, j, id, normal);
      }
    for (std::uint32_t j = 0; j < L_; ++j)
      for (std::uint32_t i = 0; i + j < L_; ++i) {
        add_triangle(i, j, i + 1, j, i, j + 1);
        if (i + j + 1 < L_) add_triangle(i + 1, j, i + 1, j + 1, i, j + 1);
      }
  }

  const SmoothSurface& s_;
  const std::uint32_t L_;
  LatticeIds ids_, nids_;  // position and normal ids of the patch being emitted
  const bool geometric_;   // every patch writes its own true normals
  const bool split_;       // normals have ids of their own (normal_indices)
  std::vector<std::array<double, 4>> basis_;  // bernstein3(k / L), k = 0..L
  TriMesh out_;
  std::vector<std::uint32_t> corner_id_;
  std::vector<std::uint32_t> default_normal_;  // per vertex: the corner normal its vertex carries
  std::vector<std::uint32_t> extra_normal_;    // per corner normal id: its output normal, if split
  std::vector<std::uint32_t> side_base_;       // per half-edge: its own edge normals, if split
  std::vector<glm::vec3> extra_normals_;       // add_normal's, in order
  std::uint32_t edge_base_ = 0;
};

}  // namespace

TriMesh tessellate(const SmoothSurface& surface, std::uint32_t level, NormalsMode normals) {
  return Tessellator(surface, level, normals).run();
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

std::vector<std::uint32_t> triangle_source_faces(const SmoothSurface& surface,
                                                 std::uint32_t level) {
  const PatchMesh& pm = surface.patches;
  std::vector<std::uint32_t> out;
  for (std::uint32_t p = 0; p < pm.patch_count(); ++p)
    out.insert(out.end(), (pm.patch_size(p) == 4 ? 2u : 1u) * std::size_t(level) * level,
               pm.source_face[p]);
  return out;
}

std::vector<std::uint32_t> triangle_source_faces_flat(const PolyMesh& mesh) {
  std::vector<std::uint32_t> out;
  for (std::uint32_t f = 0; f < mesh.face_count(); ++f) {
    const std::uint32_t n = mesh.face_size(f);
    out.insert(out.end(), n == 3 ? 1 : n == 4 ? 2 : triangulate_polygon(mesh, f).triangle_count(n),
               f);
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
