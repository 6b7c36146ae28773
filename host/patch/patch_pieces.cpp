#include "patch/patch_pieces.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/gtc/matrix_inverse.hpp>

#include "scene/shadow_skip.h"
#include "util/errors.h"

namespace smoothrt {
namespace {

// The margin the kernel accepts hits in beyond a piece's domain
// (kernel/patch_intersect.glsl's kDomainMargin): the boxes must hold it too.
constexpr double kDomainMargin = 1.0 / 4096.0;

double max_abs(const glm::dvec3& v) {
  return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// --- the chord-error bound --------------------------------------------------

double second_difference(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  return glm::length(a - 2.0 * b + c);
}

double mixed_difference(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                        const glm::dvec3& d) {
  return glm::length(a - b - c + d);
}

double bound_at_depth(double m_uu, double m_uv, double m_vv, std::uint32_t depth) {
  return (m_uu + 2.0 * m_uv + m_vv) / 8.0 * std::ldexp(1.0, -2 * int(depth));
}

// The triangle's control points by (i, j), k = 3 - i - j (i toward corner 0,
// j toward corner 1), for the difference and blossom loops.
using TriNet = std::array<std::array<glm::dvec3, 4>, 4>;

TriNet tri_net(const TriPatch& p) {
  TriNet b{};
  b[3][0] = p.b300;
  b[0][3] = p.b030;
  b[0][0] = p.b003;
  b[2][1] = p.b210;
  b[1][2] = p.b120;
  b[0][2] = p.b021;
  b[0][1] = p.b012;
  b[1][0] = p.b102;
  b[2][0] = p.b201;
  b[1][1] = p.b111;
  return b;
}

// --- pieces of a domain -----------------------------------------------------

struct Domain {
  double u0, v0, size;  // (u0, v0) + size * (s, t)
};

// 4^depth squares (quads) or triangles (the 1 -> 4 split, upside-down ones
// with a negative size), in a fixed order.
std::vector<Domain> split_domain(bool quad, std::uint32_t depth) {
  if (quad) {
    const std::uint32_t n = 1u << depth;
    const double h = std::ldexp(1.0, -int(depth));
    std::vector<Domain> out;
    for (std::uint32_t j = 0; j < n; ++j)
      for (std::uint32_t i = 0; i < n; ++i) out.push_back({i * h, j * h, h});
    return out;
  }
  std::vector<Domain> level{{0.0, 0.0, 1.0}};
  for (std::uint32_t d = 0; d < depth; ++d) {
    std::vector<Domain> next;
    for (const Domain& t : level) {
      const double h = t.size / 2.0;
      next.push_back({t.u0, t.v0, h});
      next.push_back({t.u0 + h, t.v0, h});
      next.push_back({t.u0, t.v0 + h, h});
      next.push_back({t.u0 + h, t.v0 + h, -h});  // the middle one, upside down
    }
    level = std::move(next);
  }
  return level;
}

// --- boxes from the control points of a piece (convex hull) ---------------

// The cubic with controls p restricted to [a, b], by its blossom:
// q_k = f(a^(3-k), b^k).
std::array<glm::dvec3, 4> restrict_cubic(const std::array<glm::dvec3, 4>& p, double a, double b) {
  auto blossom = [&](double x1, double x2, double x3) {
    std::array<glm::dvec3, 4> c = p;
    const double x[3] = {x1, x2, x3};
    for (int level = 0; level < 3; ++level)
      for (int i = 0; i < 3 - level; ++i) c[i] = c[i] * (1.0 - x[level]) + c[i + 1] * x[level];
    return c[0];
  };
  return {blossom(a, a, a), blossom(a, a, b), blossom(a, b, b), blossom(b, b, b)};
}

Aabb quad_piece_box(const QuadPatch& q, const Domain& d) {
  const double m = kDomainMargin * d.size;
  const double ua = d.u0 - m, ub = d.u0 + d.size + m;
  const double va = d.v0 - m, vb = d.v0 + d.size + m;
  std::array<std::array<glm::dvec3, 4>, 4> rows{};  // rows[i]: c[i][*] restricted in t
  for (int i = 0; i < 4; ++i)
    rows[i] = restrict_cubic({q.c[i][0], q.c[i][1], q.c[i][2], q.c[i][3]}, va, vb);
  Aabb box;
  for (int j = 0; j < 4; ++j) {
    const auto col = restrict_cubic({rows[0][j], rows[1][j], rows[2][j], rows[3][j]}, ua, ub);
    for (const glm::dvec3& p : col) box.grow(glm::vec3(p));
  }
  return box;
}

// The triangular patch's blossom at three barycentric points.
glm::dvec3 tri_blossom(const TriNet& net, const glm::dvec3 x[3]) {
  TriNet b = net;
  for (int level = 0; level < 3; ++level) {
    const int degree = 2 - level;
    TriNet next{};
    for (int i = 0; i <= degree; ++i)
      for (int j = 0; i + j <= degree; ++j)
        next[i][j] = b[i + 1][j] * x[level].x + b[i][j + 1] * x[level].y + b[i][j] * x[level].z;
    b = next;
  }
  return b[0][0];
}

Aabb tri_piece_box(const TriPatch& p, const Domain& d) {
  // The domain with its margin: local corners (-m, -m), (1 + 2m, -m), (-m, 1 + 2m).
  const double m = kDomainMargin;
  auto corner = [&](double s, double t) {
    const double u = d.u0 + d.size * s, v = d.v0 + d.size * t;
    return glm::dvec3(u, v, 1.0 - u - v);
  };
  const glm::dvec3 c[3] = {corner(-m, -m), corner(1.0 + 2.0 * m, -m), corner(-m, 1.0 + 2.0 * m)};
  const TriNet net = tri_net(p);
  Aabb box;
  for (int i = 0; i <= 3; ++i)
    for (int j = 0; i + j <= 3; ++j) {
      glm::dvec3 x[3];
      int n = 0;
      for (int a = 0; a < i; ++a) x[n++] = c[0];
      for (int a = 0; a < j; ++a) x[n++] = c[1];
      while (n < 3) x[n++] = c[2];
      box.grow(glm::vec3(tri_blossom(net, x)));
    }
  return box;
}

Aabb padded(const Aabb& b, float pad) {
  return Aabb(b.lo - glm::vec3(pad), b.hi + glm::vec3(pad));
}

// --- world space ----------------------------------------------------------

struct WorldMap {
  glm::dmat4 transform;
  glm::dmat3 normal_matrix;
  glm::dvec3 point(const glm::dvec3& p) const { return glm::dvec3(transform * glm::dvec4(p, 1.0)); }
  glm::dvec3 normal(const glm::dvec3& n) const { return normal_matrix * n; }
};

QuadPatch to_world(const QuadPatch& q, const WorldMap& w) {
  QuadPatch out = q;
  for (auto& row : out.c)
    for (glm::dvec3& p : row) p = w.point(p);
  for (glm::dvec3& n : out.corner_normals) n = w.normal(n);
  return out;
}

TriPatch to_world(const TriPatch& p, const WorldMap& w) {
  TriPatch o = p;
  for (glm::dvec3* x : {&o.b300, &o.b030, &o.b003, &o.b210, &o.b120, &o.b021, &o.b012, &o.b102,
                        &o.b201, &o.b111})
    *x = w.point(*x);
  for (glm::dvec3* n : {&o.n200, &o.n020, &o.n002, &o.n110, &o.n011, &o.n101}) *n = w.normal(*n);
  return o;
}

glm::vec4 texel(const glm::dvec3& v) { return glm::vec4(glm::vec3(v), 0.0f); }

// --- per patch ----------------------------------------------------------------

// Whether every piece of the split at `depth` has its true normals (sampled
// at the corners, edge midpoints and centre of its domain) within
// kPieceConeDegrees of the normal at its centre.
template <class TrueNormal>
bool narrow_normal_cones(bool quad, std::uint32_t depth, TrueNormal&& normal_at) {
  const double min_cos = std::cos(kPieceConeDegrees * 3.14159265358979323846 / 180.0);
  static constexpr double kQuadSamples[9][2] = {{0, 0}, {0.5, 0}, {1, 0},   {0, 0.5}, {1, 0.5},
                                                {0, 1}, {0.5, 1}, {1, 1}, {0.5, 0.5}};
  static constexpr double kTriSamples[7][2] = {{0, 0},   {0.5, 0},   {1, 0}, {0, 0.5},
                                               {0.5, 0.5}, {0, 1}, {1.0 / 3.0, 1.0 / 3.0}};
  for (const Domain& d : split_domain(quad, depth)) {
    auto at = [&](double s, double t) {
      const glm::dvec3 n = normal_at(d.u0 + d.size * s, d.v0 + d.size * t);
      const double len = glm::length(n);
      return len > 0.0 ? n / len : n;
    };
    const glm::dvec3 centre = quad ? at(0.5, 0.5) : at(1.0 / 3.0, 1.0 / 3.0);
    const int count = quad ? 9 : 7;
    for (int k = 0; k < count; ++k) {
      const double* st = quad ? kQuadSamples[k] : kTriSamples[k];
      if (glm::dot(at(st[0], st[1]), centre) < min_cos) return false;
    }
  }
  return true;
}

template <class Patch, class TrueNormal>
std::uint32_t depth_for(const Patch& p, bool quad, double size, TrueNormal&& normal_at) {
  std::uint32_t depth = 0;
  while (depth < kMaxPieceDepth && (chord_error_bound(p, depth) > kPieceFlatness * size ||
                                    !narrow_normal_cones(quad, depth, normal_at)))
    ++depth;
  return depth;
}

// The control points in gpu::PatchPoints order.
std::array<glm::dvec3, 16> control_points(const QuadPatch& q) {
  std::array<glm::dvec3, 16> points;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) points[4 * i + j] = q.c[i][j];
  return points;
}

std::array<glm::dvec3, 10> control_points(const TriPatch& p) {
  return {p.b300, p.b030, p.b003, p.b210, p.b120, p.b021, p.b012, p.b102, p.b201, p.b111};
}

// Issue 14's shadow skip for a patch: kShadowSkipScale (shadow_skip.h) of its
// size, the kernel multiplying by how far the shading normal leans from the
// true one at the hit (kernel/surface.glsl, shadow_skip_at): the height of the
// wrinkles the smooth shading hides, as scene_builder.cpp bounds it for
// triangles.
gpu::PatchHeader header_for(const PatchPlacement& placement, std::uint32_t kind,
                            std::uint32_t prim_id, double reach, double size, bool geometric) {
  gpu::PatchHeader h{};
  h.kind = kind;
  h.material = placement.material;
  h.object = placement.object;
  h.prim_id = prim_id;
  h.tolerance = static_cast<float>(reach * std::ldexp(kPatchToleranceUlps, -24));
  h.spawn_error = 2.0f * h.tolerance;
  h.shadow_skip = geometric ? 0.0f : static_cast<float>(kShadowSkipScale * size);
  h.normals = geometric ? gpu::kPatchNormalsGeometric : gpu::kPatchNormalsBlended;
  return h;
}

struct Extent {
  double reach = 0.0;  // largest coordinate plus the size
  double size = 0.0;   // diagonal of the control points' box
};

template <class Points>
Extent extent_of(const Points& points) {
  Aabb box;
  double largest = 0.0;
  for (const glm::dvec3& p : points) {
    box.grow(glm::vec3(p));
    largest = std::max(largest, max_abs(p));
  }
  Extent e;
  e.size = glm::length(glm::dvec3(box.extent()));
  e.reach = largest + e.size;
  return e;
}

// The surface on the framing lattice ((i, j) / n, inside the triangle for PN).
void grow_by_lattice(Aabb& bounds, bool quad, auto&& point_at) {
  const std::uint32_t n = kFramingLattice;
  for (std::uint32_t j = 0; j <= n; ++j)
    for (std::uint32_t i = 0; i <= (quad ? n : n - j); ++i)
      bounds.grow(glm::vec3(point_at(double(i) / n, double(j) / n)));
}

void add_pieces(PatchPieces& out, std::uint32_t patch, bool quad, std::uint32_t depth,
                float pad, auto&& point_at, auto&& box_of) {
  grow_by_lattice(out.object_bounds, quad, point_at);
  for (const Domain& d : split_domain(quad, depth)) {
    gpu::SubPatch piece{};
    piece.patch_index = patch;
    piece.u0 = static_cast<float>(d.u0);
    piece.v0 = static_cast<float>(d.v0);
    piece.size = static_cast<float>(d.size);
    out.pieces.push_back(piece);
    out.bounds.push_back(padded(box_of(d), pad));
  }
}

}  // namespace

double chord_error_bound(const QuadPatch& q, std::uint32_t depth) {
  double m_uu = 0.0, m_vv = 0.0, m_uv = 0.0;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 2; ++j) {
      m_uu = std::max(m_uu, second_difference(q.c[j][i], q.c[j + 1][i], q.c[j + 2][i]));
      m_vv = std::max(m_vv, second_difference(q.c[i][j], q.c[i][j + 1], q.c[i][j + 2]));
    }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      m_uv = std::max(m_uv, mixed_difference(q.c[i + 1][j + 1], q.c[i + 1][j], q.c[i][j + 1],
                                             q.c[i][j]));
  return bound_at_depth(6.0 * m_uu, 9.0 * m_uv, 6.0 * m_vv, depth);
}

double chord_error_bound(const TriPatch& p, std::uint32_t depth) {
  // Second derivatives of a cubic triangle are 6 times the second
  // differences of its controls over the sub-triangles of the quadratic
  // lattice (i + j + k = 1), a2 moving against a0 and a1.
  const TriNet b = tri_net(p);
  double m_uu = 0.0, m_vv = 0.0, m_uv = 0.0;
  for (int i = 0; i <= 1; ++i)
    for (int j = 0; i + j <= 1; ++j) {
      m_uu = std::max(m_uu, second_difference(b[i + 2][j], b[i + 1][j], b[i][j]));
      m_vv = std::max(m_vv, second_difference(b[i][j + 2], b[i][j + 1], b[i][j]));
      m_uv = std::max(m_uv, mixed_difference(b[i + 1][j + 1], b[i + 1][j], b[i][j + 1], b[i][j]));
    }
  return bound_at_depth(6.0 * m_uu, 6.0 * m_uv, 6.0 * m_vv, depth);
}

std::uint32_t piece_depth(const QuadPatch& q) {
  return depth_for(q, true, extent_of(control_points(q)).size,
                   [&](double s, double t) { return evaluate_geometric_normal(q, s, t); });
}

std::uint32_t piece_depth(const TriPatch& p) {
  return depth_for(p, false, extent_of(control_points(p)).size, [&](double a0, double a1) {
    return evaluate_geometric_normal(p, a0, a1, 1.0 - a0 - a1);
  });
}

void add_patch_pieces(PatchPieces& out, const SmoothSurface& surface,
                      const PatchPlacement& placement) {
  const WorldMap world{glm::dmat4(placement.transform),
                       glm::inverseTranspose(glm::dmat3(glm::mat3(placement.transform)))};
  const bool geometric = placement.normals == NormalsMode::Geometric;
  const PatchMesh& mesh = surface.patches;
  for (std::size_t f = 0; f < mesh.patch_count(); ++f) {
    const std::uint32_t index = static_cast<std::uint32_t>(out.patches.size());
    const std::uint32_t slot = surface.nets.patch_slot[f];
    gpu::PatchGeom g{};
    if (mesh.patch_size(f) == 4) {
      const QuadPatch q = to_world(surface.nets.quads[slot], world);
      const auto points = control_points(q);
      const Extent e = extent_of(points);
      g.header =
          header_for(placement, gpu::kPatchQuad, std::uint32_t(f), e.reach, e.size, geometric);
      for (int k = 0; k < 16; ++k) g.points.p[k] = texel(points[k]);
      for (int k = 0; k < 4; ++k) g.normals.n[k] = texel(q.corner_normals[k]);
      add_pieces(out, index, true, piece_depth(q), 4.0f * g.header.tolerance,
                 [&](double s, double t) { return evaluate_position(q, s, t); },
                 [&](const Domain& d) { return quad_piece_box(q, d); });
    } else {
      const TriPatch p = to_world(surface.nets.triangles[slot], world);
      const auto points = control_points(p);
      const Extent e = extent_of(points);
      g.header =
          header_for(placement, gpu::kPatchTriangle, std::uint32_t(f), e.reach, e.size, geometric);
      for (int k = 0; k < 10; ++k) g.points.p[k] = texel(points[k]);
      const glm::dvec3 normals[6] = {p.n200, p.n020, p.n002, p.n110, p.n011, p.n101};
      for (int k = 0; k < 6; ++k) g.normals.n[k] = texel(normals[k]);
      add_pieces(out, index, false, piece_depth(p), 4.0f * g.header.tolerance,
                 [&](double a0, double a1) { return evaluate_position(p, a0, a1, 1.0 - a0 - a1); },
                 [&](const Domain& d) { return tri_piece_box(p, d); });
    }
    g.points.p[gpu::kPointsToleranceLane].w = g.header.tolerance;
    g.points.p[gpu::kPointsKindLane].w = static_cast<float>(g.header.kind);
    for (const glm::vec4& point : g.points.p)
      if (!std::isfinite(point.x) || !std::isfinite(point.y) || !std::isfinite(point.z))
        throw InputError(
            "the smoothed surface does not fit in single precision (the coordinates are too "
            "close to 3.4e38); scale the mesh down");
    out.patches.push_back(g);
  }
}

}  // namespace smoothrt
