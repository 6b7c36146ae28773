#include "mesh/polygon_triangulation.h"

#include <cmath>
#include <numbers>
#include <optional>

#include "mesh/mesh_cleanup.h"

namespace smoothrt {
namespace {

using Point = glm::dvec2;

// Twice the signed area of triangle abc: > 0 when it turns left.
double orient(const Point& a, const Point& b, const Point& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// The face's corners in its best-fit plane, relative to the vertex centroid,
// in a basis (u, v) with u x v along the Newell normal, so the outline as
// authored winds counter-clockwise.
struct PlanarPolygon {
  glm::dvec3 centroid{0.0}, u{0.0}, v{0.0};
  std::vector<Point> points;
  glm::dvec3 lift(const Point& p) const { return centroid + p.x * u + p.y * v; }
};

std::optional<PlanarPolygon> project(const PolyMesh& mesh, std::size_t face) {
  const auto corners = mesh.face(face);
  PlanarPolygon poly;
  // Summed and divided exactly as the centroid fan always was: convex faces
  // keep their output bytes.
  glm::dvec3 sum(0.0);
  for (std::uint32_t c : corners) sum += glm::dvec3(mesh.positions[c]);
  poly.centroid = sum / double(corners.size());
  const glm::dvec3 n = polygon_normal(mesh, face);
  if (glm::dot(n, n) == 0.0) return std::nullopt;
  // u from the coordinate axis least aligned with n, so it is never near zero.
  const glm::dvec3 a = glm::abs(n);
  const glm::dvec3 axis = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0)
                          : a.y <= a.z             ? glm::dvec3(0, 1, 0)
                                                   : glm::dvec3(0, 0, 1);
  poly.u = glm::normalize(glm::cross(n, axis));
  poly.v = glm::cross(n, poly.u);
  poly.points.reserve(corners.size());
  for (std::uint32_t c : corners) {
    const glm::dvec3 d = glm::dvec3(mesh.positions[c]) - poly.centroid;
    poly.points.emplace_back(glm::dot(d, poly.u), glm::dot(d, poly.v));
  }
  return poly;
}

// True when the triangles (hub, p[i], p[i+1]) all turn left and together go
// round the hub once (a star polygon's fan goes round twice): then they tile
// the polygon without overlap.
bool fan_is_valid(const std::vector<Point>& p, const Point& hub) {
  double turned = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point a = p[i] - hub, b = p[(i + 1) % p.size()] - hub;
    const double cross = a.x * b.y - a.y * b.x;
    if (!(cross > 0.0)) return false;
    turned += std::atan2(cross, glm::dot(a, b));
  }
  return turned < 3.0 * std::numbers::pi;
}

double signed_area(const std::vector<Point>& p) {
  double twice = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point& a = p[i];
    const Point& b = p[(i + 1) % p.size()];
    twice += a.x * b.y - a.y * b.x;
  }
  return 0.5 * twice;
}

// Sutherland-Hodgman against one half-plane: the part of convex `poly` on
// the left of the line a -> b.
std::vector<Point> clip_left_of(const std::vector<Point>& poly, const Point& a, const Point& b) {
  std::vector<Point> out;
  out.reserve(poly.size() + 1);
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Point& p = poly[i];
    const Point& q = poly[(i + 1) % poly.size()];
    const double sp = orient(a, b, p), sq = orient(a, b, q);
    if (sp >= 0.0) out.push_back(p);
    if ((sp > 0.0 && sq < 0.0) || (sp < 0.0 && sq > 0.0))
      out.push_back(p + (q - p) * (sp / (sp - sq)));
  }
  return out;
}

// The area centroid of the kernel, the intersection of the inner half-planes
// of every edge (the points that see every corner), or nothing where the
// kernel is empty or too thin to hold a fan's hub.
std::optional<Point> kernel_centroid(const std::vector<Point>& p) {
  Point lo = p[0], hi = p[0];
  for (const Point& q : p) {
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
  const Point margin = hi - lo;
  std::vector<Point> kernel = {lo - margin, {hi.x + margin.x, lo.y - margin.y}, hi + margin,
                               {lo.x - margin.x, hi.y + margin.y}};
  for (std::size_t i = 0; i < p.size() && kernel.size() >= 3; ++i)
    kernel = clip_left_of(kernel, p[i], p[(i + 1) % p.size()]);
  if (kernel.size() < 3) return std::nullopt;
  const double area = signed_area(kernel);
  if (!(area > 1e-9 * std::abs(signed_area(p)))) return std::nullopt;
  Point centroid(0.0);
  for (std::size_t i = 0; i < kernel.size(); ++i) {
    const Point& a = kernel[i];
    const Point& b = kernel[(i + 1) % kernel.size()];
    centroid += (a + b) * (a.x * b.y - a.y * b.x);
  }
  return centroid / (6.0 * area);
}

// Whether segments ab and cd share a point (touching counts).
bool segments_meet(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c),
               d4 = orient(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  auto on = [](const Point& s, const Point& e, const Point& q, double o) {
    return o == 0.0 && glm::min(s.x, e.x) <= q.x && q.x <= glm::max(s.x, e.x) &&
           glm::min(s.y, e.y) <= q.y && q.y <= glm::max(s.y, e.y);
  };
  return on(c, d, a, d1) || on(c, d, b, d2) || on(a, b, c, d3) || on(a, b, d, d4);
}

// No two edges meet except neighbours at their shared corner, and no corner
// folds its edges back onto each other. Quadratic: bounded by
// kMaxEarClippedCorners.
bool is_simple(const std::vector<Point>& p) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point &a = p[i], &b = p[(i + 1) % n], &c = p[(i + 2) % n];
    if (orient(a, b, c) == 0.0 && glm::dot(b - a, c - b) <= 0.0) return false;
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours across corner 0
      if (segments_meet(a, b, p[j], p[(j + 1) % n])) return false;
    }
  }
  return true;
}

// Ear clipping of a simple, counter-clockwise polygon (Meisters' two ears
// theorem: one always exists). A corner is an ear when it turns left and no
// corner that does not turn left lies in or on its triangle (only those can,
// in a simple polygon). Nothing when rounding leaves no ear.
std::optional<std::vector<std::array<std::uint32_t, 3>>> clip_ears(const std::vector<Point>& p) {
  const auto n = static_cast<std::uint32_t>(p.size());
  std::vector<std::uint32_t> prev(n), next(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  auto turns_left = [&](std::uint32_t i) { return orient(p[prev[i]], p[i], p[next[i]]) > 0.0; };
  auto is_ear = [&](std::uint32_t i) {
    if (!turns_left(i)) return false;
    const Point &a = p[prev[i]], &b = p[i], &c = p[next[i]];
    for (std::uint32_t j = next[next[i]]; j != prev[i]; j = next[j]) {
      if (turns_left(j)) continue;
      if (orient(a, b, p[j]) >= 0.0 && orient(b, c, p[j]) >= 0.0 && orient(c, a, p[j]) >= 0.0)
        return false;
    }
    return true;
  };
  std::vector<std::array<std::uint32_t, 3>> ears;
  ears.reserve(n - 2);
  std::uint32_t i = 0, remaining = n, misses = 0;
  while (remaining > 3) {
    if (!is_ear(i)) {
      i = next[i];
      if (++misses > remaining) return std::nullopt;
      continue;
    }
    ears.push_back({prev[i], i, next[i]});
    next[prev[i]] = next[i];
    prev[next[i]] = prev[i];
    i = next[i];
    --remaining;
    misses = 0;
  }
  ears.push_back({prev[i], i, next[i]});
  return ears;
}

}  // namespace

PolygonTriangulation triangulate_polygon(const PolyMesh& mesh, std::size_t face) {
  PolygonTriangulation out;
  const std::optional<PlanarPolygon> poly = project(mesh, face);
  if (!poly) {
    out.method = PolygonTriangulation::Method::FallbackFan;
    return out;
  }
  out.hub = poly->centroid;
  const std::vector<Point>& p = poly->points;
  if (fan_is_valid(p, Point(0.0))) return out;  // the centroid fan, as it always was
  out.method = PolygonTriangulation::Method::FallbackFan;
  if (p.size() > kMaxEarClippedCorners) return out;
  if (const auto hub = kernel_centroid(p); hub && fan_is_valid(p, *hub)) {
    out.method = PolygonTriangulation::Method::KernelFan;
    out.hub = poly->lift(*hub);
    return out;
  }
  if (!is_simple(p)) return out;
  if (auto ears = clip_ears(p)) {
    out.method = PolygonTriangulation::Method::Ears;
    out.ears = std::move(*ears);
  }
  return out;
}

}  // namespace smoothrt
