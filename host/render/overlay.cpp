#include "render/overlay.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "render/aov.h"

namespace smoothrt {
namespace {

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  return std::uint64_t(std::min(a, b)) << 32 | std::max(a, b);
}

// The undirected edges of the input polygons, in order of first appearance.
std::vector<std::array<std::uint32_t, 2>> input_edges(const PolyMesh& mesh) {
  std::vector<std::array<std::uint32_t, 2>> edges;
  std::unordered_set<std::uint64_t> seen;
  for (std::size_t f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    for (std::size_t c = 0; c < face.size(); ++c) {
      const std::uint32_t a = face[c], b = face[(c + 1) % face.size()];
      if (a != b && seen.insert(edge_key(a, b)).second) edges.push_back({a, b});
    }
  }
  return edges;
}

}  // namespace

std::optional<OverlayKind> parse_overlay(const std::string& name) {
  if (name == "none") return OverlayKind::None;
  if (name == "edges") return OverlayKind::Edges;
  if (name == "control") return OverlayKind::Control;
  return std::nullopt;
}

const char* to_string(OverlayKind kind) {
  switch (kind) {
    case OverlayKind::None: return "none";
    case OverlayKind::Edges: return "edges";
    case OverlayKind::Control: return "control";
  }
  return "none";
}

std::vector<Segment> input_edge_lines(const PolyMesh& mesh, const SmoothSurface* surface,
                                      std::uint32_t level) {
  std::vector<Segment> lines;
  const auto edges = input_edges(mesh);
  if (!surface) {
    for (const auto& e : edges) lines.push_back({mesh.positions[e[0]], mesh.positions[e[1]]});
    return lines;
  }
  // Sample each edge curve where the tessellation does: the corners are the
  // patch mesh's positions, the rest the curve at k / L, rounded to float as
  // the tessellated vertices are.
  std::unordered_set<std::uint64_t> wanted;
  for (const auto& e : edges) wanted.insert(edge_key(e[0], e[1]));
  const std::uint32_t L = std::max<std::uint32_t>(level, 1);
  const auto& topology = surface->topology;
  for (std::size_t id = 0; id < topology.edge_vertices.size(); ++id) {
    const auto& ends = topology.edge_vertices[id];
    if (!wanted.count(edge_key(ends[0], ends[1]))) continue;
    const EdgeCurve& curve = surface->curves[id];
    glm::vec3 prev(surface->patches.positions[ends[0]]);
    for (std::uint32_t k = 1; k <= L; ++k) {
      const glm::vec3 next = k == L ? glm::vec3(surface->patches.positions[ends[1]])
                                    : glm::vec3(evaluate_position(curve, double(k) / L));
      lines.push_back({prev, next});
      prev = next;
    }
  }
  return lines;
}

std::vector<Segment> control_net_lines(const ControlNets& nets) {
  std::vector<Segment> lines;
  lines.reserve(nets.quads.size() * 24 + nets.triangles.size() * 18);
  for (const QuadPatch& q : nets.quads)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 3; ++j) {
        lines.push_back({glm::vec3(q.c[j][i]), glm::vec3(q.c[j + 1][i])});
        lines.push_back({glm::vec3(q.c[i][j]), glm::vec3(q.c[i][j + 1])});
      }
  for (const TriPatch& p : nets.triangles) {
    // b[i][j] = b_{i j k}, k = 3 - i - j.
    const glm::dvec3* b[4][4] = {{&p.b003, &p.b012, &p.b021, &p.b030},
                                 {&p.b102, &p.b111, &p.b120, nullptr},
                                 {&p.b201, &p.b210, nullptr, nullptr},
                                 {&p.b300, nullptr, nullptr, nullptr}};
    // Each small "up" triangle of the lattice contributes its three sides.
    for (int i = 0; i < 3; ++i)
      for (int j = 0; i + j < 3; ++j) {
        const glm::vec3 here(*b[i][j]), up_i(*b[i + 1][j]), up_j(*b[i][j + 1]);
        lines.push_back({here, up_i});
        lines.push_back({here, up_j});
        lines.push_back({up_i, up_j});
      }
  }
  return lines;
}

OverlayStyle default_overlay_style(OverlayKind kind) {
  OverlayStyle style;
  if (kind == OverlayKind::Edges) style.color = glm::vec3(0.012f, 0.012f, 0.015f);
  return style;
}

std::vector<glm::vec3> draw_overlay(const TraceResult& image, const gpu::FrameParams& frame,
                                    std::span<const Segment> lines, const OverlayStyle& style) {
  std::vector<glm::vec3> out = color_buffer(image);
  if (image.width == 0 || image.height == 0) return out;
  const double W = image.width, H = image.height;
  const double tan_v = double(frame.tan_half_vfov), tan_h = tan_v * double(frame.aspect);
  const double tolerance =
      style.depth_tolerance ? double(*style.depth_tolerance) : 1e-3 + 3.0 * 2.0 * tan_v / H;
  const glm::dvec3 eye(frame.cam_eye), f(frame.cam_forward), r(frame.cam_right),
      u(frame.cam_up);

  // Camera space: x along r, y along u, z along f (the distance in front).
  auto to_camera = [&](const glm::vec3& p) {
    const glm::dvec3 d = glm::dvec3(p) - eye;
    return glm::dvec3(glm::dot(d, r), glm::dot(d, u), glm::dot(d, f));
  };
  // Invert SPEC section 4: a = (2 px / W - 1) tan_h, b = (1 - 2 py / H) tan_v,
  // with (px, py) continuous pixel coordinates (pixel x covers [x, x + 1)).
  auto to_screen = [&](const glm::dvec3& c) {
    return glm::dvec2((c.x / c.z / tan_h + 1.0) * 0.5 * W, (1.0 - c.y / c.z / tan_v) * 0.5 * H);
  };

  for (const Segment& segment : lines) {
    glm::dvec3 a = to_camera(segment[0]), b = to_camera(segment[1]);
    // Clip to a plane just in front of the eye.
    const double near = 1e-5 * std::max(a.z, b.z);
    if (!(near > 0.0) || (a.z < near && b.z < near)) continue;
    if (a.z < near) a += (b - a) * ((near - a.z) / (b.z - a.z));
    if (b.z < near) b += (a - b) * ((near - b.z) / (a.z - b.z));
    const glm::dvec2 p0 = to_screen(a), p1 = to_screen(b), d = p1 - p0;

    // Clip to the image (Liang-Barsky): keep s in [lo, hi] of p0 + s d.
    double lo = 0.0, hi = 1.0;
    auto keep = [&](double p, double q) {  // the half-plane p s <= q
      if (p == 0.0) return q >= 0.0;
      const double s = q / p;
      if (p < 0.0) {
        if (s > hi) return false;
        lo = std::max(lo, s);
      } else {
        if (s < lo) return false;
        hi = std::min(hi, s);
      }
      return true;
    };
    if (!(keep(-d.x, p0.x) && keep(d.x, W - p0.x) && keep(-d.y, p0.y) && keep(d.y, H - p0.y)))
      continue;

    // One sample: its pixel, its camera distance (1/z is linear on screen),
    // the depth test, and the colour.
    auto plot = [&](double s) {
      const glm::dvec2 p = p0 + s * d;
      const double px = std::floor(p.x), py = std::floor(p.y);
      if (!(px >= 0.0 && px < W && py >= 0.0 && py < H)) return;
      const double t = (s / b.z) / ((1.0 - s) / a.z + s / b.z);
      const double distance = glm::length(a + t * (b - a));
      const std::size_t index = std::size_t(py) * image.width + std::size_t(px);
      const gpu::PixelOut& pixel = image.pixels[index];
      if (pixel.primid == gpu::kNoPrim || distance <= double(pixel.depth) * (1.0 + tolerance))
        out[index] = style.color;
    };

    // DDA: one sample per pixel centre crossed along the major axis.
    const int major = std::abs(d.x) >= std::abs(d.y) ? 0 : 1;
    const double m0 = p0[major] + lo * d[major], m1 = p0[major] + hi * d[major];
    const double first = std::ceil(std::min(m0, m1) - 0.5),
                 last = std::floor(std::max(m0, m1) - 0.5);
    if (std::abs(d[major]) < 1e-12 || first > last) {
      plot(0.5 * (lo + hi));  // shorter than a pixel: one sample at its middle
      continue;
    }
    for (double i = first; i <= last; i += 1.0) plot((i + 0.5 - p0[major]) / d[major]);
  }
  return out;
}

}  // namespace smoothrt
