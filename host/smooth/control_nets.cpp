#include "smooth/control_nets.h"

#include <algorithm>
#include <cmath>

#include "smooth/crease_curves.h"
#include "smooth/vertex_normals.h"
#include "util/huge_pages.h"

namespace smoothrt {
namespace {

bool patch_has_quad(const PatchMesh& pm, const HalfEdgeMesh& topo, std::uint32_t h) {
  return pm.patch_size(topo.half_edges[h].face) == 4;
}

}  // namespace

std::array<double, 4> bernstein3(double u) {
  const double v = 1.0 - u;
  return {v * v * v, 3.0 * u * v * v, 3.0 * u * u * v, u * u * u};
}

glm::dvec3 quad_edge_handle(const glm::dvec3& pa, const SmartEdge& edge, double tangent_scale) {
  return pa + edge.tangent * (edge.length * tangent_scale);
}

glm::dvec3 pn_edge_handle(const glm::dvec3& pa, const glm::dvec3& pb, const glm::dvec3& na) {
  const glm::dvec3 e = pb - pa;
  return pa + (e - glm::dot(e, na) * na) / 3.0;
}

EdgeNormals edge_normals_from(const PatchMesh& pm, const HalfEdgeMesh& topo,
                              const EdgeCurve& c, std::uint32_t h) {
  // Corner h sits at h's origin, corner next(h) at its end.
  const HalfEdge& he = topo.half_edges[h];
  const bool from_lo = he.origin == topo.edge_vertices[he.edge][0];
  const glm::dvec3& na = pm.corner_normal(from_lo ? h : he.next);
  const glm::dvec3& nb = pm.corner_normal(from_lo ? he.next : h);
  EdgeNormals n{na, glm::dvec3(0.0), nb};
  if (c.quad_rule) {
    // Makes the PN normal along this edge the normalised linear blend the
    // quad's bilinear normals give (METHOD.md).
    n.mid = na + nb;
  } else {
    const glm::dvec3 d = c.points[3] - c.points[0];
    const double dd = glm::dot(d, d);
    const double v = dd > 0.0 ? 2.0 * glm::dot(d, na + nb) / dd : 0.0;
    n.mid = normalize_or(na + nb - v * d, na + nb);
  }
  return n;
}

std::vector<EdgeCurve> build_edge_curves(const PatchMesh& pm, const HalfEdgeMesh& topo,
                                         const SmartEdges& se,
                                         const std::vector<std::uint8_t>& sharp,
                                         double tangent_scale) {
  const std::size_t edge_count = topo.edge_vertices.size();
  std::vector<bool> touches_quad(edge_count, false);
  std::vector<std::uint32_t> lo_half_edge(edge_count, kNoHalfEdge);  // a half-edge leaving lo
  std::vector<std::uint32_t> hi_half_edge(edge_count, kNoHalfEdge);  // a half-edge leaving hi
  std::vector<std::uint32_t> first_half_edge(edge_count, kNoHalfEdge);
  for (std::uint32_t h = 0; h < topo.half_edges.size(); ++h) {
    const HalfEdge& he = topo.half_edges[h];
    if (patch_has_quad(pm, topo, h)) touches_quad[he.edge] = true;
    auto& slot = he.origin == topo.edge_vertices[he.edge][0] ? lo_half_edge : hi_half_edge;
    if (slot[he.edge] == kNoHalfEdge) slot[he.edge] = h;
    if (first_half_edge[he.edge] == kNoHalfEdge) first_half_edge[he.edge] = h;
  }
  const bool any_sharp = std::find(sharp.begin(), sharp.end(), 1) != sharp.end();
  const CreaseFrames creases(pm, topo, any_sharp ? sharp : std::vector<std::uint8_t>{});

  std::vector<EdgeCurve> curves;  // 176 bytes an edge: 350 MB for a million quads
  resize_on_huge_pages(curves, edge_count);
  for (std::size_t e = 0; e < edge_count; ++e) {
    const std::uint32_t lo = topo.edge_vertices[e][0], hi = topo.edge_vertices[e][1];
    const glm::dvec3 pa = pm.positions[lo], pb = pm.positions[hi];
    EdgeCurve& c = curves[e];
    c.quad_rule = touches_quad[e];
    c.sharp = any_sharp && sharp[e];
    c.first_half_edge = first_half_edge[e];
    c.points[0] = pa;
    c.points[3] = pb;
    // Every face of a smooth edge sees the same normal at each end (the
    // first half-edge's), so either side's smart edge gives the same handle.
    const std::uint32_t h_lo = lo_half_edge[e], h_hi = hi_half_edge[e];
    if (c.sharp) {
      c.points[1] = creases.crease_handle(lo, hi);
      c.points[2] = creases.crease_handle(hi, lo);
    } else if (c.quad_rule) {
      // A boundary edge may be seen from one side only; its smart edge from
      // the other end is the same formula with the ends swapped.
      const glm::dvec3& na = pm.corner_normal(h_lo != kNoHalfEdge ? h_lo : topo.half_edges[h_hi].next);
      const glm::dvec3& nb = pm.corner_normal(h_hi != kNoHalfEdge ? h_hi : topo.half_edges[h_lo].next);
      const SmartEdge from_lo = h_lo != kNoHalfEdge ? se.along[h_lo] : make_smart_edge(pa, pb, na);
      const SmartEdge from_hi = h_hi != kNoHalfEdge ? se.along[h_hi] : make_smart_edge(pb, pa, nb);
      c.points[1] = quad_edge_handle(pa, from_lo, tangent_scale);
      c.points[2] = quad_edge_handle(pb, from_hi, tangent_scale);
    } else {
      const EdgeNormals n = edge_normals_from(pm, topo, c, c.first_half_edge);
      c.points[1] = pn_edge_handle(pa, pb, n.start);
      c.points[2] = pn_edge_handle(pb, pa, n.end);
    }
    c.normals = edge_normals_from(pm, topo, c, c.first_half_edge);
  }
  return curves;
}

std::array<glm::dvec3, 4> curve_points_from(const EdgeCurve& c, bool from_lo) {
  if (from_lo) return c.points;
  return {c.points[3], c.points[2], c.points[1], c.points[0]};
}

ControlNets build_control_nets(const PatchMesh& pm, const HalfEdgeMesh& topo,
                               const SmartEdges& se, const std::vector<EdgeCurve>& curves,
                               double tangent_scale) {
  // Sized up front (a QuadPatch is 480 bytes): growing by push_back copied
  // and faulted in a million quads' nets twice over.
  ControlNets nets;
  nets.patch_slot.resize(pm.patch_count());
  std::size_t quads = 0;
  for (std::uint32_t f = 0; f < pm.patch_count(); ++f) quads += pm.patch_size(f) == 4 ? 1 : 0;
  nets.quads.reserve(quads);
  advise_huge_pages(nets.quads.data(), quads * sizeof(QuadPatch));
  nets.triangles.reserve(pm.patch_count() - quads);
  advise_huge_pages(nets.triangles.data(), (pm.patch_count() - quads) * sizeof(TriPatch));
  const double diagonal_scale = tangent_scale * std::sqrt(2.0);
  for (std::uint32_t f = 0; f < pm.patch_count(); ++f) {
    const std::uint32_t h0 = topo.face_offsets[f];
    const std::uint32_t* v = pm.patch(f);
    // Edge k of the patch runs corner k -> corner k+1.
    auto edge = [&](std::uint32_t k) {
      const HalfEdge& he = topo.half_edges[h0 + k];
      return curve_points_from(curves[he.edge], he.origin == topo.edge_vertices[he.edge][0]);
    };
    auto mid_normal = [&](std::uint32_t k) {
      const EdgeCurve& c = curves[topo.half_edges[h0 + k].edge];
      return c.sharp ? edge_normals_from(pm, topo, c, h0 + k).mid : c.normals.mid;
    };
    if (pm.patch_size(f) == 4) {
      QuadPatch q;
      const auto e0 = edge(0), e1 = edge(1), e2 = edge(2), e3 = edge(3);
      for (int i = 0; i < 4; ++i) {
        q.c[i][0] = e0[i];          // corner 0 -> 1 along s at t = 0
        q.c[3][i] = e1[i];          // corner 1 -> 2 along t at s = 1
        q.c[3 - i][3] = e2[i];      // corner 2 -> 3 against s at t = 1
        q.c[0][3 - i] = e3[i];      // corner 3 -> 0 against t at s = 0
      }
      // Interior points along the diagonal pseudo-edges, scale x sqrt(2).
      auto inner = [&](std::uint32_t corner) {
        return quad_edge_handle(pm.positions[v[corner]], se.diagonal[h0 + corner], diagonal_scale);
      };
      q.c[1][1] = inner(0);
      q.c[2][1] = inner(1);
      q.c[2][2] = inner(2);
      q.c[1][2] = inner(3);
      for (int k = 0; k < 4; ++k) q.corner_normals[k] = pm.corner_normal(h0 + k);
      nets.patch_slot[f] = static_cast<std::uint32_t>(nets.quads.size());
      nets.quads.push_back(q);
    } else {
      TriPatch p;
      const auto e0 = edge(0), e1 = edge(1), e2 = edge(2);
      p.b300 = e0[0];
      p.b210 = e0[1];
      p.b120 = e0[2];
      p.b030 = e1[0];
      p.b021 = e1[1];
      p.b012 = e1[2];
      p.b003 = e2[0];
      p.b102 = e2[1];
      p.b201 = e2[2];
      const glm::dvec3 E = (p.b210 + p.b120 + p.b021 + p.b012 + p.b102 + p.b201) / 6.0;
      const glm::dvec3 V = (p.b300 + p.b030 + p.b003) / 3.0;
      p.b111 = E + (E - V) / 2.0;
      p.n200 = pm.corner_normal(h0);
      p.n020 = pm.corner_normal(h0 + 1);
      p.n002 = pm.corner_normal(h0 + 2);
      p.n110 = mid_normal(0);
      p.n011 = mid_normal(1);
      p.n101 = mid_normal(2);
      nets.patch_slot[f] = static_cast<std::uint32_t>(nets.triangles.size());
      nets.triangles.push_back(p);
    }
  }
  return nets;
}

std::array<glm::dvec3, 4> quad_columns(const QuadPatch& q, const std::array<double, 4>& bt) {
  std::array<glm::dvec3, 4> columns;
  for (int i = 0; i < 4; ++i) {
    glm::dvec3 column(0.0);
    for (int j = 0; j < 4; ++j) column += bt[j] * q.c[i][j];
    columns[i] = column;
  }
  return columns;
}

glm::dvec3 quad_point(const std::array<glm::dvec3, 4>& columns, const std::array<double, 4>& bs) {
  glm::dvec3 p(0.0);
  for (int i = 0; i < 4; ++i) p += bs[i] * columns[i];
  return p;
}

glm::dvec3 evaluate_position(const QuadPatch& q, double s, double t) {
  return quad_point(quad_columns(q, bernstein3(t)), bernstein3(s));
}

glm::dvec3 evaluate_normal(const QuadPatch& q, double s, double t) {
  const auto& n = q.corner_normals;
  return (1.0 - s) * (1.0 - t) * n[0] + s * (1.0 - t) * n[1] + s * t * n[2] + (1.0 - s) * t * n[3];
}

glm::dvec3 evaluate_position(const TriPatch& p, double a0, double a1, double a2) {
  return p.b300 * (a0 * a0 * a0) + p.b030 * (a1 * a1 * a1) + p.b003 * (a2 * a2 * a2) +
         p.b210 * (3.0 * a0 * a0 * a1) + p.b120 * (3.0 * a0 * a1 * a1) +
         p.b021 * (3.0 * a1 * a1 * a2) + p.b012 * (3.0 * a1 * a2 * a2) +
         p.b102 * (3.0 * a0 * a2 * a2) + p.b201 * (3.0 * a0 * a0 * a2) +
         p.b111 * (6.0 * a0 * a1 * a2);
}

glm::dvec3 evaluate_normal(const TriPatch& p, double a0, double a1, double a2) {
  // Vlachos et al.: n(u,v) = sum over i+j+k = 2 of n_ijk w^i u^j v^k.
  return p.n200 * (a0 * a0) + p.n020 * (a1 * a1) + p.n002 * (a2 * a2) + p.n110 * (a0 * a1) +
         p.n011 * (a1 * a2) + p.n101 * (a0 * a2);
}

glm::dvec3 evaluate_position(const EdgeCurve& c, double u) {
  const auto b = bernstein3(u);
  return b[0] * c.points[0] + b[1] * c.points[1] + b[2] * c.points[2] + b[3] * c.points[3];
}

glm::dvec3 evaluate_normal(const EdgeNormals& n, double u) {
  const double v = 1.0 - u;
  return n.start * (v * v) + n.end * (u * u) + n.mid * (u * v);
}

glm::dvec3 evaluate_geometric_normal(const QuadPatch& q, double s, double t) {
  // Derivatives of the Bernstein form: 3 sum B2_i(s) B3_j(t) (c[i+1][j] - c[i][j]), and in t.
  const double s1 = 1.0 - s, t1 = 1.0 - t;
  const double b2s[3] = {s1 * s1, 2.0 * s * s1, s * s};
  const double b2t[3] = {t1 * t1, 2.0 * t * t1, t * t};
  const auto b3s = bernstein3(s), b3t = bernstein3(t);
  glm::dvec3 ds(0.0), dt(0.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 4; ++j) {
      ds += (b2s[i] * b3t[j]) * (q.c[i + 1][j] - q.c[i][j]);
      dt += (b3s[j] * b2t[i]) * (q.c[j][i + 1] - q.c[j][i]);
    }
  return glm::cross(ds, dt);
}

glm::dvec3 evaluate_geometric_normal(const TriPatch& p, double a0, double a1, double a2) {
  // dP/da_k = 3 sum over i+j+k=2 of B2_ijk b_(ijk + e_k); the patch's own
  // parameters are (a0, a1) with a2 = 1 - a0 - a1.
  const double w200 = a0 * a0, w020 = a1 * a1, w002 = a2 * a2;
  const double w110 = 2.0 * a0 * a1, w011 = 2.0 * a1 * a2, w101 = 2.0 * a0 * a2;
  const glm::dvec3 d0 = p.b300 * w200 + p.b120 * w020 + p.b102 * w002 + p.b210 * w110 +
                        p.b111 * w011 + p.b201 * w101;
  const glm::dvec3 d1 = p.b210 * w200 + p.b030 * w020 + p.b012 * w002 + p.b120 * w110 +
                        p.b021 * w011 + p.b111 * w101;
  const glm::dvec3 d2 = p.b201 * w200 + p.b021 * w020 + p.b003 * w002 + p.b111 * w110 +
                        p.b012 * w011 + p.b102 * w101;
  return glm::cross(d0 - d2, d1 - d2);
}

}  // namespace smoothrt
