// Patch mode (issue 13, `--geometry patches`): the smooth surface's patches
// as the kernel intersects them (gpu::PatchGeom), each split into nearly flat
// pieces (gpu::SubPatch) that the BVH is built over. The control points are
// the ones the tessellator evaluates (smooth/control_nets.h): one definition
// of the surface, not two.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "bvh/aabb.h"
#include "gpu_layout/gpu_layout.h"
#include "smooth/smooth_surface.h"
#include "smooth/smoothing_options.h"

namespace smoothrt {

struct PatchPieces {
  std::vector<gpu::PatchGeom> patches;
  std::vector<gpu::SubPatch> pieces;  // piece.patch indexes `patches`
  std::vector<Aabb> bounds;           // per piece: its surface, margins included
  // Of the surface itself, sampled on a kFramingLattice lattice per patch:
  // what auto-framing frames, so a patch render frames the object as a
  // tessellated one does (the pieces' hulls reach beyond the surface).
  Aabb object_bounds;
};

// Where an object's patches go and how they shade.
struct PatchPlacement {
  glm::mat4 transform{1.0f};
  std::uint32_t material = 0, object = 0;
  NormalsMode normals = NormalsMode::Interpolated;
};

// The chord-error bound of Filip, Magedson & Markot (1986) for a patch split
// `depth` times (4^depth pieces): (M_uu + 2 M_uv + M_vv) / 8 * 4^-depth, the
// second derivatives bounded by the control points' second differences.
// add_patch_pieces splits each patch until the bound is below kPieceFlatness
// of the patch's size and every piece's true normals stay within
// kPieceConeDegrees of the one at its centre (a narrow normal cone: a ray
// then crosses a piece at most once, and Newton's start is close), at most
// kMaxPieceDepth times. 25 degrees rather than 20 since every piece got a
// box of its own (gpu::kSubPatchCost): 36,660 pieces on the quad bunny
// instead of 48,744, which keeps its device bytes under 1/20 of level 16's;
// the price is a few more silhouette rays that miss (README "Patches").
double chord_error_bound(const QuadPatch& q, std::uint32_t depth);
double chord_error_bound(const TriPatch& p, std::uint32_t depth);
inline constexpr double kPieceFlatness = 1.0 / 4.0;
inline constexpr double kPieceConeDegrees = 25.0;
inline constexpr std::uint32_t kMaxPieceDepth = 4;

// The depth add_patch_pieces gives a patch (exposed for tests).
std::uint32_t piece_depth(const QuadPatch& q);
std::uint32_t piece_depth(const TriPatch& p);

// How far the kernel lets a ray pass from the surface and still call it a
// hit, relative to the patch's reach (largest control point coordinate plus
// its size): 64 float ulps, several times what the float evaluation rounds.
inline constexpr double kPatchToleranceUlps = 64.0;
inline constexpr std::uint32_t kFramingLattice = 32;

// Appends the patches of `surface` (world space through placement.transform:
// Bezier patches are affine invariant, so moving the control points moves
// the surface) and their pieces. Patch p of the surface gets prim_id p.
void add_patch_pieces(PatchPieces& out, const SmoothSurface& surface,
                      const PatchPlacement& placement);

}  // namespace smoothrt
