// `render --overlay`: the input polygon edges or the control nets of the
// smooth surface, drawn over a finished trace as thin depth-tested lines.
// A host-side pass over the TraceResult's colour and depth, so both backends
// get the same overlay from the same pixels.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gpu_layout/gpu_layout.h"
#include "mesh/poly_mesh.h"
#include "render/trace_backend.h"
#include "smooth/smooth_surface.h"

namespace smoothrt {

// A line segment between two points (object space or world space).
using Segment = std::array<glm::vec3, 2>;

enum class OverlayKind {
  None,
  Edges,    // the input polygon edges, as the traced surface follows them
  Control,  // quads: the 4x4 Bezier grid; PN triangles: the b-point lattice
};

std::optional<OverlayKind> parse_overlay(const std::string& name);
const char* to_string(OverlayKind kind);

// --- What to draw (object space) ---------------------------------------------

// Every undirected edge of the input polygons once. With `surface` (a smooth
// mode), each edge is its cubic boundary curve sampled at the `level`
// samples the tessellation uses, so the polyline lies exactly on the traced
// triangles; without it (flat mode), the straight edge. Diagonals and n-gon
// fan spokes the patches add are not input edges and are left out.
std::vector<Segment> input_edge_lines(const PolyMesh& mesh, const SmoothSurface* surface,
                                      std::uint32_t level);

// The control nets: per quad patch the lines c[i][j]-c[i+1][j] and
// c[i][j]-c[i][j+1] (24), per triangle patch the edges of the b_ijk lattice
// (18). An edge shared by two patches appears twice.
std::vector<Segment> control_net_lines(const ControlNets& nets);

// --- Drawing -----------------------------------------------------------------

struct OverlayStyle {
  glm::vec3 color{1.0f, 0.42f, 0.03f};  // linear RGB
  // A line sample at camera distance d shows where the pixel is a miss or
  // d <= depth * (1 + tolerance). Unset: 1e-3 plus three pixel footprints
  // (3 * 2 tan(vfov/2) / height), which keeps lines lying on a surface seen
  // at up to ~80 degrees from its normal.
  std::optional<float> depth_tolerance;
};

// Orange for control nets, near-black for edges.
OverlayStyle default_overlay_style(OverlayKind kind);

// The linear colours of `image` with `lines` (world space) drawn over them,
// one pixel wide (a DDA stepping one pixel centre at a time along the major
// axis), projected with exactly the SPEC section 4 camera of `frame`, each
// sample depth-tested against the pixel's primary-ray depth. Segments are
// clipped to the image and to just in front of the eye. Every sample
// overwrites its pixel with the one colour, so the order of `lines` and
// lines drawn twice do not matter.
std::vector<glm::vec3> draw_overlay(const TraceResult& image, const gpu::FrameParams& frame,
                                    std::span<const Segment> lines, const OverlayStyle& style);

}  // namespace smoothrt
