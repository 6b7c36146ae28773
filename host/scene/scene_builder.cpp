#include "scene/scene_builder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "bvh/bvh_builder.h"
#include "bvh/bvh_collapse.h"
#include "bvh/bvh_flatten.h"
#include "bvh/bvh_kinds.h"
#include "bvh/bvh_sah.h"
#include "util/huge_pages.h"
#include "util/permute.h"
#include "scene/camera_setup.h"
#include "scene/floor_placement.h"
#include "scene/scene_parser.h"
#include "scene/shadow_skip.h"
#include "tessellate/surface_pipeline.h"
#include "tessellate/tessellator.h"
#include "scene/demo_mesh.h"
#include "util/errors.h"

namespace smoothrt {
namespace {

using Clock = std::chrono::steady_clock;


double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// World-space triangles and patches of every object, before the BVH reorders them.
struct WorldTriangles {
  std::vector<gpu::TriGeom> geom;
  std::vector<gpu::TriShade> shade;
  PatchPieces pieces;
  Aabb object_bounds;  // of the objects only, not the floor
  Aabb floor_bounds;   // of the floor alone (empty without one)

  // Before adding an object's `more` triangles: a million of them make 96 MB
  // of these two arrays, which vector's growth would copy and fault in 4 KiB
  // at a time, object after object and once more for the floor (a tenth of a
  // level-16 render's time on this project's VM). Room for the floor's two
  // triangles, added last, is kept each time.
  void reserve_more(std::size_t more) {
    reserve_more_on_huge_pages(geom, more + kFloorTriangles);
    reserve_more_on_huge_pages(shade, more + kFloorTriangles);
  }
  static constexpr std::size_t kFloorTriangles = 2;

  void add(const glm::vec3 p[3], const glm::vec3 n[3], std::uint32_t prim_id,
           std::uint32_t material, std::uint32_t object, float skip = 0.0f) {
    gpu::TriGeom g{};
    g.v0 = p[0];
    g.v1 = p[1];
    g.v2 = p[2];
    g.prim_id = prim_id;
    g.material = material;
    g.object = object;
    geom.push_back(g);
    gpu::TriShade s{};
    s.n0 = n[0];
    s.n1 = n[1];
    s.n2 = n[2];
    s.shadow_skip = skip;
    shade.push_back(s);
  }
};

// Issue 14: how far a shadow ray from this triangle ignores what is in its
// way. The interpolated shading normals hide the wrinkles of the smooth patch
// the triangle comes from, and a shadow ray the shading calls lit can be
// blocked by them a short way off. How wrinkled the surface is here shows in
// how far the vertex normals lean from the triangle's own normal (the sine of
// the largest lean); times the size of the patch (the triangle's longest edge
// times the tessellation level: the wrinkles belong to the patch, and do not
// shrink as a finer level shrinks the triangles) that is the height the
// normals claim over the patch, and kShadowSkipScale of it (shadow_skip.h)
// covers the wrinkles. A triangle whose normals are its own (flat shading,
// the floor) skips nothing.

float shadow_skip(const glm::vec3 p[3], const glm::vec3 n[3], std::uint32_t level) {
  const glm::dvec3 a(p[0]), b(p[1]), c(p[2]);
  const glm::dvec3 cross = glm::cross(b - a, c - a);
  const double area2 = glm::length(cross);
  if (!(area2 > 0.0)) return 0.0f;
  const glm::dvec3 ng = cross / area2;
  double lean = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double len = glm::length(glm::dvec3(n[i]));
    if (len > 0.0) lean = std::max(lean, glm::length(glm::cross(glm::dvec3(n[i]) / len, ng)));
  }
  const double edge = std::sqrt(
      std::max({glm::dot(b - a, b - a), glm::dot(c - b, c - b), glm::dot(a - c, a - c)}));
  const double patch_scale = kShadowSkipScale * double(std::max<std::uint32_t>(level, 1u));
  return static_cast<float>(patch_scale * edge * lean);
}

void add_object(WorldTriangles& world, const TriMesh& mesh, const glm::mat4& transform,
                std::uint32_t material, std::uint32_t object, std::uint32_t level) {
  const bool identity = transform == glm::mat4(1.0f);
  // In double: a scale of 1e-30 (bringing a huge mesh into range) has a
  // determinant of 1e-90 and would turn every normal into NaN in float.
  const glm::dmat3 normal_matrix = glm::inverseTranspose(glm::dmat3(glm::mat3(transform)));
  auto place = [&](const glm::vec3& p) {
    return identity ? p : glm::vec3(transform * glm::vec4(p, 1.0f));
  };
  auto orient = [&](const glm::vec3& n) {
    return identity ? n : glm::vec3(glm::normalize(normal_matrix * glm::dvec3(n)));
  };
  world.reserve_more(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const glm::uvec3 v = mesh.triangles[t], ni = mesh.normal_index(t);
    glm::vec3 p[3], n[3];
    for (int c = 0; c < 3; ++c) {
      p[c] = place(mesh.positions[v[c]]);
      n[c] = orient(mesh.normals[ni[c]]);
      world.object_bounds.grow(p[c]);
    }
    world.add(p, n, static_cast<std::uint32_t>(t), material, object, shadow_skip(p, n, level));
  }
}

// One object's overlay lines, placed in the world exactly like its triangles.
void add_overlay_lines(std::vector<Segment>& out, const SurfaceResult& surface, OverlayKind kind,
                       std::uint32_t level, const glm::mat4& transform) {
  const SmoothSurface* smooth = surface.surface ? &*surface.surface : nullptr;
  std::vector<Segment> lines = kind == OverlayKind::Control && smooth
                                   ? control_net_lines(smooth->nets)
                                   : input_edge_lines(surface.input, smooth, level);
  if (transform != glm::mat4(1.0f))
    for (Segment& s : lines)
      for (glm::vec3& p : s) p = glm::vec3(transform * glm::vec4(p, 1.0f));
  out.insert(out.end(), lines.begin(), lines.end());
}

void add_floor(WorldTriangles& world, const FloorDesc& floor, std::uint32_t object,
               std::vector<std::string>& warnings, const SceneDesc& desc) {
  const FloorSquare square = place_floor(floor, world.object_bounds);
  if (auto problem = floor_reach_problem(square, world.object_bounds)) {
    // The key to change: the centre where it alone is too far, else the size.
    FloorSquare centred = square;
    centred.half_size = 0.0f;
    const bool centre_too_far = floor.center && floor_reach_problem(centred, world.object_bounds);
    const std::string pointer =
        centre_too_far || (floor.center && floor.size <= 0.0f) ? "/floor/center" : "/floor/size";
    throw InputError(desc.source, scene_line(desc, pointer), pointer + ": " + *problem);
  }
  if (auto problem = floor_coverage_problem(square, world.object_bounds))
    warnings.push_back(desc.source + ": /floor: " + *problem);
  const glm::vec2 lo = square.center - square.half_size, hi = square.center + square.half_size;
  const float y = square.y;
  const glm::vec3 c[4] = {{lo.x, y, lo.y}, {lo.x, y, hi.y}, {hi.x, y, hi.y}, {hi.x, y, lo.y}};
  for (const glm::vec3& corner : c) world.floor_bounds.grow(corner);
  const glm::vec3 up[3] = {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}};
  const glm::vec3 t0[3] = {c[0], c[1], c[2]}, t1[3] = {c[0], c[2], c[3]};
  world.add(t0, up, 0, floor.material, object);
  world.add(t1, up, 1, floor.material, object);
}

// The sizes the single-precision kernel traces faithfully. Moeller-Trumbore's
// t multiplies three lengths (two edges and the ray origin's offset), so a
// scene reaching much beyond 1e10 from the origin overflows float, and one
// smaller than 1e-9 across underflows it: either would render as empty.
constexpr double kMaxSceneReach = 1e10;
constexpr double kMinSceneSize = 1e-9;

void check_traceable_size(const Aabb& bounds, const std::string& source) {
  if (bounds.empty()) return;
  const glm::dvec3 lo(bounds.lo), hi(bounds.hi);
  const double size = glm::length(hi - lo);
  const double reach = std::max({std::abs(lo.x), std::abs(lo.y), std::abs(lo.z),
                                 std::abs(hi.x), std::abs(hi.y), std::abs(hi.z), size});
  if (reach <= kMaxSceneReach && size >= kMinSceneSize) return;
  char what[256];
  std::snprintf(what, sizeof what,
                "the objects are %.3g units across and reach %.3g from the origin; "
                "single precision traces scenes between %g and %g units: "
                "scale them with the object's \"transform\"",
                size, reach, kMinSceneSize, kMaxSceneReach);
  throw InputError(source, 0, what);
}

gpu::Material pack_material(const MaterialDesc& m) {
  gpu::Material g{};
  g.diffuse = m.diffuse;
  g.specular = m.specular;
  g.specular_exponent = m.exponent;
  g.mirror = m.mirror;
  g.checker_color = m.checker_color;
  g.checker_scale = m.checker_scale;
  return g;
}

}  // namespace

gpu::Light pack_light(const LightDesc& l) {
  gpu::Light g{};
  const bool point = l.type == LightDesc::Type::Point;
  g.type = point ? gpu::kLightPoint : gpu::kLightDirectional;
  g.position = point ? l.position : glm::normalize(l.direction);
  g.radiance = l.color * l.intensity;
  return g;
}

LightDesc default_key_light() {
  LightDesc key;
  key.type = LightDesc::Type::Directional;
  key.direction = glm::normalize(glm::vec3(0.5f, -1.0f, -0.7f));
  key.intensity = 1.0f;
  return key;
}

void pack_geometry(PackedScene& scene, std::vector<gpu::TriGeom> geom,
                   std::vector<gpu::TriShade> shade, SceneStats& stats,
                   std::uint32_t bvh_width) {
  pack_geometry(scene, std::move(geom), std::move(shade), PatchPieces{}, stats, bvh_width);
}

void pack_geometry(PackedScene& scene, std::vector<gpu::TriGeom> geom,
                   std::vector<gpu::TriShade> shade, PatchPieces pieces, SceneStats& stats,
                   std::uint32_t bvh_width) {
  auto start = Clock::now();
  std::vector<Aabb> bounds;
  resize_on_huge_pages(bounds, geom.size());
  for (std::size_t t = 0; t < geom.size(); ++t) {
    const gpu::TriGeom& g = geom[t];
    bounds[t].grow(g.v0);
    bounds[t].grow(g.v1);
    bounds[t].grow(g.v2);
  }
  // Triangles and patch pieces get a tree each, joined at the root, so no
  // leaf holds both kinds.
  const auto triangle_count = static_cast<std::uint32_t>(geom.size());
  // Each stage's input is freed as soon as the next has what it needs, so
  // that the next stage's arrays reuse its pages: fresh ones are what the
  // stage waited on most on this project's VM.
  BvhTree binary = build_bvh(bounds);
  std::vector<Aabb>().swap(bounds);
  if (!pieces.pieces.empty()) {
    // One piece a leaf: a piece test costs kSubPatchCost box tests, so its
    // own box in the parent always pays for itself.
    BvhBuildOptions piece_options;
    piece_options.max_leaf_size = 1;
    binary = join_bvh(binary, build_bvh(pieces.bounds, piece_options), triangle_count);
  }
  WideTree tree = collapse_bvh(binary, bvh_width);
  binary = BvhTree();
  FlatBvh flat = flatten_wide(tree);
  const KindOrders orders = split_leaf_kinds(flat, triangle_count);
  scene.frame.bvh_width = bvh_width;
  stats.bvh_build_ms = ms_since(start);
  stats.sah_cost = sah_cost(tree);  // Ct = Ci = 1 for both kinds, as Embree's comparison takes it
  tree = WideTree();
  scene.nodes = std::move(flat.nodes);
  // Into walk order where they are: a copy would be 96 bytes a triangle of
  // fresh memory again.
  gather_in_place(geom, orders.triangles);
  gather_in_place(shade, orders.triangles);
  scene.tri_geom = std::move(geom);
  scene.tri_shade = std::move(shade);
  scene.sub_patches.resize(pieces.pieces.size());
  for (std::size_t k = 0; k < orders.pieces.size(); ++k)
    scene.sub_patches[k] = pieces.pieces[orders.pieces[k]];
  scene.patches = std::move(pieces.patches);
  stats.patches = scene.patches.size();
  stats.sub_patches = scene.sub_patches.size();
  scene.frame.sub_patch_count = static_cast<std::uint32_t>(scene.sub_patches.size());
  stats.triangles = scene.tri_geom.size();
  stats.bvh_nodes = scene.nodes.size();
  scene.frame.node_count = static_cast<std::uint32_t>(scene.nodes.size());
  scene.frame.tri_count = static_cast<std::uint32_t>(scene.tri_geom.size());
}

// What smoothing and tessellating `object` takes: its own settings, with the
// command line's overrides for every object.
SurfaceOptions surface_options(const ObjectDesc& object, const SceneOverrides& overrides) {
  SurfaceOptions options;
  options.level = overrides.level.value_or(object.level.value_or(kDefaultLevel));
  options.smooth.mode =
      overrides.smoothing.value_or(object.smoothing.value_or(SmoothingMode::Auto));
  options.smooth.weighting = overrides.weighting;
  options.weld = object.weld && !overrides.no_weld;
  options.keep_duplicates = object.keep_duplicates || overrides.keep_duplicates;
  options.smooth.sharp.crease_angle_degrees =
      overrides.crease_angle ? overrides.crease_angle : object.crease_angle;
  options.smooth.sharp.smoothing_groups =
      object.smoothing_groups && !overrides.no_smoothing_groups;
  options.normals =
      overrides.normals.value_or(object.normals.value_or(NormalsMode::Interpolated));
  options.keep_surface = overrides.overlay != OverlayKind::None;
  options.geometry =
      overrides.geometry.value_or(object.geometry.value_or(GeometryKind::Triangles));
  options.stage = overrides.stage;
  return options;
}

// Runs `work`, its InputError prefixed with the scene's line and `pointer`
// (the key the error is about). A bare mesh has no scene file to point into
// (a scene naming itself as its mesh does, and is told where).
template <typename Work>
void pointing_into(const SceneDesc& desc, const std::string& pointer, Work&& work) {
  try {
    work();
  } catch (const InputError& e) {
    if (!desc.source_text) throw;
    throw InputError(desc.source, scene_line(desc, pointer), pointer + ": " + e.what());
  }
}

std::string mesh_pointer(std::size_t i) { return "/objects/" + std::to_string(i) + "/mesh"; }

PackedScene build_scene(const SceneDesc& desc, const SceneOverrides& overrides,
                        SceneStats& stats) {
  PackedScene scene;
  gpu::FrameParams& frame = scene.frame;
  frame.width = overrides.width.value_or(desc.image.width);
  frame.height = overrides.height.value_or(desc.image.height);
  frame.spp = overrides.spp.value_or(desc.image.spp);
  frame.mode = !overrides.primary_only   ? gpu::kModeColor
               : overrides.primary_normals ? gpu::kModePrimary
                                           : gpu::kModeDepthIds;
  frame.max_bounces = desc.max_bounces;
  frame.background = desc.background;
  frame.ambient = desc.ambient;

  // Every object's mesh read and counted first, so that meshes which cannot
  // fit together are refused before any is smoothed; then each is smoothed
  // and tessellated in turn. A mesh's own errors name its file, prefixed
  // with where the scene asked for it.
  std::vector<SurfaceOptions> object_options;
  std::vector<SurfaceInput> inputs;
  std::uint64_t predicted = desc.floor ? WorldTriangles::kFloorTriangles : 0;
  for (std::size_t i = 0; i < desc.objects.size(); ++i) {
    const ObjectDesc& object = desc.objects[i];
    object_options.push_back(surface_options(object, overrides));
    pointing_into(desc, mesh_pointer(i), [&] {
      inputs.push_back(object.mesh_text.empty()
                           ? read_surface_input(object.mesh_path, object_options.back())
                           : read_surface_input_text(object.mesh_text, object.mesh_path,
                                                     object_options.back()));
    });
    predicted += inputs.back().predicted_triangles;
  }
  if (desc.objects.size() > 1)
    pointing_into(desc, "/objects", [&] {
      check_memory_budget(predicted,
                          "its " + std::to_string(desc.objects.size()) + " objects together");
    });
  if (overrides.check_size) {
    SceneCounts counts;
    counts.triangles = predicted;
    counts.materials = std::max<std::size_t>(desc.materials.size(), 1);
    counts.lights = std::max<std::size_t>(desc.lights.size(), 1);
    counts.samples = frame.spp;
    counts.bvh_width = overrides.bvh_width;
    overrides.check_size(counts);
  }

  WorldTriangles world;
  for (std::size_t i = 0; i < desc.objects.size(); ++i) {
    const ObjectDesc& object = desc.objects[i];
    const SurfaceOptions& options = object_options[i];
    SurfaceResult surface;
    pointing_into(desc, mesh_pointer(i), [&] {
      surface = build_surface_from_input(std::move(inputs[i]), options);
    });
    for (const std::string& w : surface.diagnostics.warnings())
      stats.warnings.push_back(object.mesh_path + ": " + w);
    stats.input_faces += surface.input_faces;
    stats.duplicate_faces_dropped += surface.diagnostics.duplicate_faces_dropped;
    stats.load_ms += surface.timings.load_ms;
    stats.smooth_ms += surface.timings.smooth_ms;
    stats.tessellate_ms += surface.timings.tessellate_ms;
    if (options.patches()) {
      PatchPlacement placement;
      placement.transform = object.transform;
      placement.material = object.material;
      placement.object = static_cast<std::uint32_t>(i);
      placement.normals = options.normals;
      add_patch_pieces(world.pieces, *surface.surface, placement);
      world.object_bounds.grow(world.pieces.object_bounds);
      stats.geometry = GeometryKind::Patches;
    } else {
      add_object(world, surface.mesh, object.transform, object.material,
                 static_cast<std::uint32_t>(i), options.level);
    }
    if (options.keep_surface)
      add_overlay_lines(stats.overlay_lines, surface, overrides.overlay, options.level,
                        object.transform);
  }
  check_traceable_size(world.object_bounds, desc.source);
  stats.object_bounds = world.object_bounds;
  if (desc.floor)
    add_floor(world, *desc.floor, static_cast<std::uint32_t>(desc.objects.size()),
              stats.warnings, desc);

  report_stage(overrides.stage,
               "building the BVH over " + std::to_string(world.geom.size()) + " triangles" +
                   (world.pieces.pieces.empty()
                        ? std::string()
                        : " and " + std::to_string(world.pieces.pieces.size()) + " patch pieces"));
  pack_geometry(scene, std::move(world.geom), std::move(world.shade), std::move(world.pieces),
                stats, overrides.bvh_width);

  // Materials, lights, camera and samples.
  for (const MaterialDesc& m : desc.materials) scene.materials.push_back(pack_material(m));
  if (scene.materials.empty()) scene.materials.push_back(pack_material(MaterialDesc{}));
  if (desc.lights.empty()) {
    scene.lights.push_back(pack_light(default_key_light()));
  } else {
    for (const LightDesc& l : desc.lights) scene.lights.push_back(pack_light(l));
  }
  frame.light_count = static_cast<std::uint32_t>(scene.lights.size());
  const float aspect = float(frame.width) / float(frame.height);
  // Framed on the objects; on the floor where it is all there is (the
  // default camera looks along it, edge on, and saw none of it).
  const Aabb& framed = world.object_bounds.empty() ? world.floor_bounds : world.object_bounds;
  set_camera(frame, desc.camera.value_or(auto_frame_camera(framed, aspect)));
  scene.samples = sample_offsets(frame.spp);
  return scene;
}

SceneDesc embedded_demo_scene() {
  SceneDesc desc;
  desc.source = "the embedded demo scene";
  desc.image = {800, 600, 4};
  desc.background = {0.02f, 0.025f, 0.035f};
  MaterialDesc bunny;
  bunny.name = "porcelain";
  bunny.diffuse = {0.75f, 0.62f, 0.5f};
  bunny.specular = {0.4f, 0.4f, 0.4f};
  bunny.exponent = 64;
  bunny.mirror = 0.08f;
  MaterialDesc checker;
  checker.name = "checker";
  checker.diffuse = {0.8f, 0.8f, 0.8f};
  checker.checker_color = {0.15f, 0.17f, 0.2f};
  checker.checker_scale = 1.5f;
  checker.specular = glm::vec3(0.0f);
  checker.mirror = 0.25f;
  desc.materials.push_back(bunny);
  desc.materials.push_back(checker);
  // OpenSubdiv's pawn (588 quads and a 24-gon base, its crease tags in the
  // file), stood up (it is modelled z-up), 18x its size, over the origin.
  ObjectDesc object;
  object.mesh_path = "catmark_pawn_creased.obj (embedded)";
  object.mesh_text = kDemoMeshObj;
  object.material = 1;
  const glm::mat4 upright = glm::rotate(glm::mat4(1.0f), glm::radians(-90.0f), {1, 0, 0});
  object.transform = glm::translate(glm::mat4(1.0f), {-31.442f, 0.0f, -22.948f}) * upright *
                     glm::scale(glm::mat4(1.0f), glm::vec3(18.0f));
  desc.objects.push_back(object);
  desc.floor = FloorDesc{std::nullopt, 60.0f, 2, std::nullopt};
  CameraDesc camera;
  camera.eye = {8.0f, 8.5f, 19.0f};
  camera.target = {0.0f, 4.4f, 0.0f};
  camera.vfov_degrees = 35.0f;
  desc.camera = camera;
  LightDesc key;
  key.type = LightDesc::Type::Point;
  key.position = {-12.0f, 22.0f, 16.0f};
  key.intensity = 700.0f;
  LightDesc rim;
  rim.type = LightDesc::Type::Directional;
  rim.direction = glm::normalize(glm::vec3(0.3f, -0.5f, 1.0f));
  rim.color = {0.55f, 0.65f, 0.9f};
  rim.intensity = 0.4f;
  desc.lights = {key, rim};
  return desc;
}

SceneDesc default_scene_for_mesh(const std::string& mesh_path) {
  SceneDesc desc;
  desc.source = mesh_path;
  ObjectDesc object;
  object.mesh_path = mesh_path;
  desc.objects.push_back(object);
  return desc;
}

}  // namespace smoothrt
