// SceneDesc -> PackedScene: load, smooth and tessellate every object, place
// it in the world, add the floor, build the BVH, and pack the buffers both
// backends trace.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bvh/aabb.h"
#include "patch/patch_pieces.h"
#include "render/overlay.h"
#include "render/packed_scene.h"
#include "scene/scene_desc.h"
#include "scene/scene_size_estimate.h"
#include "smooth/smoothing_options.h"
#include "util/stage_callback.h"

namespace smoothrt {

// Command-line values, which override the scene file's (SPEC section 1).
struct SceneOverrides {
  std::optional<std::uint32_t> width, height, spp, level;
  std::optional<SmoothingMode> smoothing;
  NormalWeighting weighting = NormalWeighting::Uniform;
  bool no_weld = false;
  bool keep_duplicates = false;  // for every object, whatever the scene says
  std::optional<double> crease_angle;  // degrees, for every object
  bool no_smoothing_groups = false;    // ignore `s` statements in every object
  std::optional<NormalsMode> normals;  // for every object
  std::optional<GeometryKind> geometry;  // for every object (--geometry)
  bool primary_only = false;  // AOV renders: primary rays only
  bool primary_normals = true;  // with primary_only: the normal AOV is wanted (else kModeDepthIds)
  // Children per BVH node: 4 (the default) or 2 (the binary tree, as a
  // reference: `--bvh binary`).
  std::uint32_t bvh_width = gpu::kBvhWidth;
  OverlayKind overlay = OverlayKind::None;  // which SceneStats::overlay_lines to collect
  StageCallback stage;  // told as each object's stages and the BVH build begin
  // Called before each object is smoothed and tessellated, with the counts of
  // the scene up to and including it (and the floor); may throw to stop the
  // build before the work (a scene too big for the device: estimate_scene_bytes).
  std::function<void(const SceneCounts&)> check_size;
};

struct SceneStats {
  std::size_t input_faces = 0;
  std::size_t patches = 0, sub_patches = 0;  // of the patch-mode objects
  GeometryKind geometry = GeometryKind::Triangles;  // Patches if any object is traced as patches
  std::size_t duplicate_faces_dropped = 0;  // over all objects
  std::size_t triangles = 0;
  std::size_t bvh_nodes = 0;
  double sah_cost = 0.0;
  double load_ms = 0.0, smooth_ms = 0.0, tessellate_ms = 0.0, bvh_build_ms = 0.0;
  std::vector<std::string> warnings;  // "mesh.obj: what", one per tolerated problem
  // World space, only when SceneOverrides::overlay asks: every object's input
  // edges or control nets (a flat object's control net is its polygons).
  std::vector<Segment> overlay_lines;
  Aabb object_bounds;  // world space, the objects without the floor: what auto-framing frames
};

// Builds the BVH over world-space triangles and stores them in its leaf
// order: the last step of build_scene, open to tests.
void pack_geometry(PackedScene& scene, std::vector<gpu::TriGeom> geom,
                   std::vector<gpu::TriShade> shade, SceneStats& stats,
                   std::uint32_t bvh_width = gpu::kBvhWidth);
// The same with patch pieces beside the triangles (issue 13).
void pack_geometry(PackedScene& scene, std::vector<gpu::TriGeom> geom,
                   std::vector<gpu::TriShade> shade, PatchPieces pieces, SceneStats& stats,
                   std::uint32_t bvh_width = gpu::kBvhWidth);

PackedScene build_scene(const SceneDesc& desc, const SceneOverrides& overrides,
                        SceneStats& stats);

// A light as the kernel reads it (what build_scene packs), and the key light
// of a scene without lights: directional, from the upper left, in front. A
// turntable swaps the packed lights between frames (api/frame_views.cpp).
gpu::Light pack_light(const LightDesc& light);
LightDesc default_key_light();

// The default scene of a bare mesh (SPEC section 1): auto-framed camera, the
// default key light and ambient, grey plastic, smoothing auto.
SceneDesc default_scene_for_mesh(const std::string& mesh_path);

// The demo scene compiled into the program (`smoothrt render` with no input):
// OpenSubdiv's 588-quad pawn with its creases, in porcelain, over a mirror
// checker floor, 800x600 at 4 spp.
SceneDesc embedded_demo_scene();

}  // namespace smoothrt
