// Control nets of the smooth surface: one cubic curve per edge, shared by
// every face on it, then a bicubic Bezier net per quad (the paper, section
// 3.1) and a Curved PN net per triangle (Vlachos et al. 2001).
#pragma once

#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "mesh/half_edge.h"
#include "smooth/patch_mesh.h"
#include "smooth/smart_edges.h"

namespace smoothrt {

// Quadratic normal control points along an edge, in its canonical direction.
struct EdgeNormals {
  glm::dvec3 start, mid, end;
};

// The boundary curve of an edge, in its canonical direction (lower vertex
// index first). An edge that touches a quad uses the quad rule for its
// handles, an edge between triangles only the PN rule (METHOD.md, "Mixed
// meshes"), so a quad and a triangle on one edge meet exactly. A sharp edge
// is one curve too, shared by its faces, but built from the crease line
// (crease_handle) and with normals that differ by side.
struct EdgeCurve {
  std::array<glm::dvec3, 4> points;  // P_lo, handle at lo, handle at hi, P_hi
  EdgeNormals normals;  // seen from first_half_edge's face: from every face of a smooth edge
  bool quad_rule;
  bool sharp;
  std::uint32_t first_half_edge;  // the lowest half-edge on the edge
};

// The normal controls of `curve` on the side of half-edge h (one of the
// curve's): the blended normals of h's face at both ends, and the mid-edge
// control of the curve's rule (quad: N_lo + N_hi; PN: Vlachos' n110).
EdgeNormals edge_normals_from(const PatchMesh& patches, const HalfEdgeMesh& topology,
                              const EdgeCurve& curve, std::uint32_t h);

// Edge handle of the quad rule: Pa + T * |Pb - Pa| * k.
glm::dvec3 quad_edge_handle(const glm::dvec3& pa, const SmartEdge& edge, double tangent_scale);
// Edge handle of the PN rule: Pa + (e - (e.Na) Na) / 3, i.e. b210 of Vlachos.
glm::dvec3 pn_edge_handle(const glm::dvec3& pa, const glm::dvec3& pb, const glm::dvec3& na);

// `sharp` holds one flag per edge of `topology` (may be empty: none sharp).
std::vector<EdgeCurve> build_edge_curves(const PatchMesh& patches, const HalfEdgeMesh& topology,
                                         const SmartEdges& smart_edges,
                                         const std::vector<std::uint8_t>& sharp,
                                         double tangent_scale);

// The edge curve's control points (or normal controls) seen from `from`.
std::array<glm::dvec3, 4> curve_points_from(const EdgeCurve& curve, bool from_lo);

struct QuadPatch {
  glm::dvec3 c[4][4];          // c[i][j]: i along s (corner 0 -> 1), j along t (0 -> 3)
  std::array<glm::dvec3, 4> corner_normals;  // bilinear shading normals (the paper, 3.1)
};

struct TriPatch {
  // b[i][j] holds b_{i j k}, k = 3 - i - j; i counts toward corner 0, j toward corner 1.
  glm::dvec3 b300, b030, b003, b210, b120, b021, b012, b102, b201, b111;
  glm::dvec3 n200, n020, n002, n110, n011, n101;
};

// Index into either array, by patch: quads and triangles keep their own lists.
struct ControlNets {
  std::vector<QuadPatch> quads;
  std::vector<TriPatch> triangles;
  std::vector<std::uint32_t> patch_slot;  // per patch: index into quads or triangles
};

ControlNets build_control_nets(const PatchMesh& patches, const HalfEdgeMesh& topology,
                               const SmartEdges& smart_edges,
                               const std::vector<EdgeCurve>& curves, double tangent_scale);

// Cubic Bernstein basis B_0..B_3 at u.
std::array<double, 4> bernstein3(double u);

// A quad patch evaluated in two steps, so a row of samples at one t shares
// the first: the four column points sum_j B_j(t) c[i][j], then sum_i B_i(s) col[i].
std::array<glm::dvec3, 4> quad_columns(const QuadPatch& q, const std::array<double, 4>& bt);
glm::dvec3 quad_point(const std::array<glm::dvec3, 4>& columns, const std::array<double, 4>& bs);

// Point and unnormalised shading normal on a patch.
glm::dvec3 evaluate_position(const QuadPatch& q, double s, double t);
glm::dvec3 evaluate_normal(const QuadPatch& q, double s, double t);
// Barycentric weights a0, a1, a2 of corners 0, 1, 2.
glm::dvec3 evaluate_position(const TriPatch& p, double a0, double a1, double a2);
glm::dvec3 evaluate_normal(const TriPatch& p, double a0, double a1, double a2);
glm::dvec3 evaluate_position(const EdgeCurve& c, double u);
glm::dvec3 evaluate_normal(const EdgeNormals& n, double u);
// The true (geometric) normal of a patch, the cross product of its partial
// derivatives, unnormalised; zero where they are parallel.
glm::dvec3 evaluate_geometric_normal(const QuadPatch& q, double s, double t);
glm::dvec3 evaluate_geometric_normal(const TriPatch& p, double a0, double a1, double a2);

}  // namespace smoothrt
