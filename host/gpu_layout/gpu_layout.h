// The std430 structs that cross the CPU/GPU boundary, written once in the
// common subset of C++/GLM and GLSL. The C++ side checks every size and
// offset below; GLSL includes the same text inside its buffer blocks.
//
// vec3 followed by a 4-byte scalar packs into 16 bytes in std430 exactly as
// glm::vec3 + uint32_t does in C++, which is why every vec3 here is paired.
#ifndef SMOOTHRT_GPU_LAYOUT_H
#define SMOOTHRT_GPU_LAYOUT_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
namespace smoothrt::gpu {
using uint = std::uint32_t;
using glm::uvec2;
using glm::uvec4;
using glm::vec2;
using glm::vec3;
using glm::vec4;
#define SMOOTHRT_CONST inline constexpr
#define SMOOTHRT_FN inline constexpr
#else
#define SMOOTHRT_CONST const
#define SMOOTHRT_FN
#endif

// Workgroup shape of trace.comp; the host's dispatch arithmetic uses the same numbers.
SMOOTHRT_CONST uint kWorkgroupSizeX = 8u;
SMOOTHRT_CONST uint kWorkgroupSizeY = 8u;
#ifdef __cplusplus
static_assert(kWorkgroupSizeX == 8u && kWorkgroupSizeY == 8u,
              "trace.comp's main() maps invocations to 4x2 pixel blocks of an 8x8 workgroup");
#endif

// The 4-wide BVH (kernel/traverse.glsl walks it, bvh/bvh_flatten.h writes it).
SMOOTHRT_CONST uint kBvhWidth = 4u;        // children per node, at most
SMOOTHRT_CONST uint kMaxLeafSize = 4u;     // triangles per leaf, at most
// What testing one patch piece costs against a box or triangle test: the
// kernel's loop budget (kernel/traverse.glsl) charges it per piece, and it is
// why the pieces' tree has one piece a leaf (scene_builder.cpp): a box of its
// own in the parent is far cheaper than a Newton iteration behind a shared one.
SMOOTHRT_CONST int kSubPatchCost = 8;
// WideNode::child: a leaf is kChildLeaf | (count - 1) << kLeafCountShift |
// kind | first primitive; anything else is the index of an interior node. The
// kind bit says which array the leaf's primitives are in: TriGeom, or (with
// kLeafSubPatches) SubPatch. A leaf holds one kind only.
SMOOTHRT_CONST uint kChildLeaf = 0x80000000u;
SMOOTHRT_CONST uint kLeafCountShift = 29u;
SMOOTHRT_CONST uint kLeafSubPatches = 0x10000000u;
SMOOTHRT_CONST uint kLeafFirstMask = 0x0FFFFFFFu;  // 2^28 primitives of each kind
// The one encoding and decoding of a leaf child word, for the builder, the
// walk (both languages) and the tests.
SMOOTHRT_FN uint leaf_child(uint first, uint count) {
  return kChildLeaf | ((count - 1u) << kLeafCountShift) | first;
}
SMOOTHRT_FN uint sub_patch_leaf_child(uint first, uint count) {
  return leaf_child(first, count) | kLeafSubPatches;
}
SMOOTHRT_FN bool is_leaf_child(uint child) { return (child & kChildLeaf) != 0u; }
SMOOTHRT_FN bool is_sub_patch_leaf(uint child) { return (child & kLeafSubPatches) != 0u; }
SMOOTHRT_FN uint leaf_count(uint child) { return ((child >> kLeafCountShift) & 3u) + 1u; }
SMOOTHRT_FN uint leaf_first(uint child) { return child & kLeafFirstMask; }
// Hit::prim and SurfacePoint::prim: a triangle's index, or kHitPatch | the
// index of the patch (not the sub-patch) a ray met.
SMOOTHRT_CONST uint kHitPatch = 0x40000000u;
SMOOTHRT_FN uint patch_hit(uint patch_index) { return kHitPatch | patch_index; }
SMOOTHRT_FN bool is_patch_hit(uint prim) { return (prim & kHitPatch) != 0u; }
SMOOTHRT_FN uint hit_patch(uint prim) { return prim & (kHitPatch - 1u); }
// WideNode::up: parent << kUpParentShift | slot in the parent's child[];
// the root's is kNoParent.
SMOOTHRT_CONST uint kUpParentShift = 2u;
SMOOTHRT_CONST uint kNoParent = 0xFFFFFFFFu;
// WalkState::next_node: the node to visit | (0: every child; s + 1: the
// children after slot s in near-first order) << kWalkResumeShift, or kWalkDone.
SMOOTHRT_CONST uint kWalkResumeShift = 28u;
SMOOTHRT_CONST uint kWalkNodeMask = 0x0FFFFFFFu;  // 2^28 nodes
SMOOTHRT_CONST uint kWalkDone = 0xFFFFFFFFu;

SMOOTHRT_CONST uint kNoPrim = 0xFFFFFFFFu;  // primid of a miss

// FrameParams::mode
SMOOTHRT_CONST uint kModeColor = 0u;    // Whitted shading, all bounces and shadows
SMOOTHRT_CONST uint kModePrimary = 1u;  // AOVs only: primary rays, no shading
// AOVs without the normal (--aov depth, primid, objid): the hit's distance and
// ids, no surface point, so no shading-normal read and no root a pixel
SMOOTHRT_CONST uint kModeDepthIds = 2u;
// Camera rays a pixel traces: spp in colour, one for the AOV modes.
SMOOTHRT_FN uint samples_per_pixel(uint mode, uint spp) { return mode == kModeColor ? spp : 1u; }

// Light::type
SMOOTHRT_CONST uint kLightPoint = 0u;
SMOOTHRT_CONST uint kLightDirectional = 1u;

// One node of the 4-wide BVH: its children's boxes as structure-of-arrays
// (one vec4 per plane, lane k for child slot k, so one box test covers all
// four), the children, the way back up, and which child to visit first for
// each of the eight ray octants. Slots at child_count and above are unused.
struct WideNode {
  vec4 lo_x;         // offset   0
  vec4 hi_x;         // offset  16
  vec4 lo_y;         // offset  32
  vec4 hi_y;         // offset  48
  vec4 lo_z;         // offset  64
  vec4 hi_z;         // offset  80
  uvec4 child;       // offset  96: leaf or interior node per slot (kChildLeaf)
  uint up;           // offset 112: parent << 2 | slot in the parent, kNoParent at the root
  uint child_count;  // offset 116: 1 to kBvhWidth
  // Near-first child order per ray octant (bit 0: dir.x < 0, bit 1: dir.y < 0,
  // bit 2: dir.z < 0): octant o's byte is in order[o >> 2] at bit 8 * (o & 3),
  // and its 2-bit field p is the slot to visit p-th.
  uint order_lo;     // offset 120: octants 0-3
  uint order_hi;     // offset 124: octants 4-7
};                   // total 128 bytes

// What the intersection test reads: the three vertices as the tessellator
// wrote them. Vertices, not edges: two triangles sharing an edge must see
// bit-identical endpoints for the watertight test (v0 + (v1 - v0) is not v1).
struct TriGeom {
  vec3 v0;        // offset  0
  uint prim_id;   // offset 12: index in the object's `tessellate` output order
  vec3 v1;        // offset 16
  uint material;  // offset 28: index into the material array
  vec3 v2;        // offset 32
  uint object;    // offset 44: index of the scene object (the floor: the object count)
};                // total 48 bytes

// Shading data, touched only once per hit: the three vertex normals and how
// far the hit's shadow rays skip the surface's own wrinkles.
struct TriShade {
  vec3 n0;           // offset  0
  float shadow_skip; // offset 12: how far shadow rays ignore occluders (scene_builder.cpp)
  vec3 n1;    // offset 16
  float pad1; // offset 28
  vec3 n2;    // offset 32
  float pad2; // offset 44
};            // total 48 bytes

// PatchHeader::kind
SMOOTHRT_CONST uint kPatchQuad = 0u;      // bicubic Bezier, PatchPoints p[4 * i + j] = c[i][j]
SMOOTHRT_CONST uint kPatchTriangle = 1u;  // cubic PN triangle, p[0..9] = b300 b030 b003 b210
                                          // b120 b021 b012 b102 b201 b111
// PatchHeader::normals
SMOOTHRT_CONST uint kPatchNormalsBlended = 0u;    // quads: bilinear corner normals; PN: quadratic
SMOOTHRT_CONST uint kPatchNormalsGeometric = 1u;  // the patch's own (--normals geometric)

// A smooth patch traced as it is (issue 13, `--geometry patches`): what the
// Newton iteration and the shading read. World space; one record per patch
// of every patch-mode object, in no particular order (SubPatch::patch_index).
struct PatchHeader {
  uint kind;          // offset  0: kPatchQuad / kPatchTriangle
  uint material;      // offset  4
  uint object;        // offset  8
  uint prim_id;       // offset 12: the patch's index in its object (SPEC section 8)
  float tolerance;    // offset 16: how near the ray must pass the surface: a hit (kernel/patch_intersect.glsl)
  float spawn_error;  // offset 20: how far rays leaving the surface start off it
  float shadow_skip;  // offset 24: TriShade::shadow_skip's scale, times the lean at the hit
  uint normals;       // offset 28: kPatchNormals*
};                    // total 32 bytes
// What a piece test needs of the patch besides its points rides in their w
// lanes, which the evaluation carries along and never reads, so the test
// fetches no PatchHeader: PatchHeader::tolerance again in p[0].w, and
// PatchHeader::kind as a float (0 or 1, never a denormal in the CPU's SSE
// blends) in p[1].w.
SMOOTHRT_CONST uint kPointsToleranceLane = 0u;
SMOOTHRT_CONST uint kPointsKindLane = 1u;
struct PatchPoints {
  vec4 p[16];         // xyz: the control points (kPatchQuad / kPatchTriangle order); w: see above, else 0
};                    // total 256 bytes
struct PatchNormals {
  vec4 n[6];          // xyz: quads corners 0-3 (s, t) = (0,0) (1,0) (1,1) (0,1);
                      // PN: n200 n020 n002 n110 n011 n101; w: 0
};                    // total 96 bytes
struct PatchGeom {
  PatchHeader header;     // offset   0
  PatchPoints points;     // offset  32
  PatchNormals normals;   // offset 288
};                        // total 384 bytes

// A piece of a patch, the BVH's primitive in patch mode: the patch split 4^k
// times over its domain so each piece is nearly flat. Its domain is
// (u0, v0) + size * (s, t) for s, t in [0, 1] (quads) or s, t >= 0,
// s + t <= 1 (triangles, whose parameters are the barycentric weights of
// corners 0 and 1; a negative size is an upside-down piece of the 1 -> 4
// split). Nothing else: the intersection starts from the domain's centre,
// so a piece is one texel.
struct SubPatch {
  uint patch_index;  // offset  0: index into the PatchGeom array
  float u0;          // offset  4
  float v0;          // offset  8
  float size;        // offset 12
};                   // total 16 bytes

struct Material {
  vec3 diffuse;             // offset  0: linear RGB albedo
  uint specular_exponent;   // offset 12: integer Blinn-Phong exponent (built by squaring)
  vec3 specular;            // offset 16
  float mirror;             // offset 28: perfect-mirror reflectance in [0,1]
  vec3 checker_color;       // offset 32: second colour of the checkerboard
  float checker_scale;      // offset 44: checker cell size in world units; 0 disables
};                          // total 48 bytes

struct Light {
  vec3 position;   // offset  0: point light position, or the direction light travels
  uint type;       // offset 12: kLightPoint / kLightDirectional
  vec3 radiance;   // offset 16: colour x intensity (point lights fall off as 1/d^2)
  float pad0;      // offset 28
};                 // total 32 bytes

// Everything one frame needs besides the scene buffers. The camera basis and
// tan(vfov/2) are computed on the host once so both backends read the same bits.
struct FrameParams {
  vec3 cam_eye;          // offset   0
  uint width;            // offset  12
  vec3 cam_forward;      // offset  16: f of SPEC section 4
  uint height;           // offset  28
  vec3 cam_right;        // offset  32: r
  uint spp;              // offset  44
  vec3 cam_up;           // offset  48: u
  uint max_bounces;      // offset  60
  vec3 background;       // offset  64: linear RGB radiance of a miss
  uint light_count;      // offset  76
  vec3 ambient;          // offset  80: ambient radiance times diffuse albedo
  uint mode;             // offset  92: kModeColor / kModePrimary / kModeDepthIds
  float tan_half_vfov;   // offset  96
  float aspect;          // offset 100: width / height
  uint node_count;       // offset 104: WideNodes in the BVH
  uint tri_count;        // offset 108
  uint sub_patch_count;  // offset 112
  uint bvh_width;        // offset 116: 2 or 4, children per node at most (the kernel walks both alike)
  uint pad1;             // offset 120
  uint pad2;             // offset 124
};                       // total 128 bytes

// One pixel of output: the averaged colour, the first sample's AOVs and the
// number of rays the pixel traced.
struct PixelOut {
  vec3 color;    // offset  0: linear RGB, mean over the samples
  uint primid;   // offset 12: kNoPrim on a miss
  vec3 normal;   // offset 16: shading normal at the first hit (0 on a miss)
  float depth;   // offset 28: t of the first hit along the unit primary ray (+inf on miss)
  uint objid;    // offset 32: scene object of the first hit, kNoPrim on a miss
  uint rays;     // offset 36: every ray this pixel traced
  uint pad0;     // offset 40
  uint pad1;     // offset 44
};               // total 48 bytes

// The tile a dispatch covers (push constants on Vulkan, arguments on the CPU).
struct TileParams {
  uint x0;      // offset  0
  uint y0;      // offset  4
  uint width;   // offset  8
  uint height;  // offset 12
  int budget;   // offset 16: loop iterations each pixel may run in this dispatch
  uint pad0;    // offset 20 (the round is a specialization constant, kSpecResumeRound)
  uint pad1;    // offset 24
  uint pad2;    // offset 28
};              // total 32 bytes

// A ray part-way through the BVH. The walk is stackless, so the next node,
// one bit per level above it and the nearest hit so far are all it needs to
// stop and go on later.
struct WalkState {
  vec3 origin;     // offset  0
  uint done_above; // offset 12: bit k set: the node k + 1 levels above the walk's has no child left to visit (traverse.glsl)
  vec3 dir;        // offset 16: unit length
  uint next_node;  // offset 28: node and resume point (kWalkResumeShift), kWalkDone when over
  float hit_t;     // offset 32
  uint hit_prim;   // offset 36: kNoPrim until something is hit
  float hit_u;     // offset 40
  float hit_v;     // offset 44
};                 // total 48 bytes

// The surface point a path is at, in the terms shading needs.
struct SurfacePoint {
  vec3 position;          // offset  0: on the triangle, from the barycentrics
  uint material;          // offset 12
  vec3 geometric_normal;  // offset 16: unit, facing the incoming ray
  uint prim_id;           // offset 28
  vec3 shading_normal;    // offset 32: unit, interpolated vertex normals, facing the ray
  uint object;            // offset 44
  vec3 shadow_origin;     // offset 48: where shadow rays start (kernel/surface.glsl)
  uint prim;              // offset 60: the hit primitive (Hit::prim)
};                        // total 64 bytes

// Everything a pixel's work needs to stop after any BVH walk step and go on
// in a later dispatch (kernel/render_pixel.glsl): the Vulkan backend keeps it
// in a buffer between dispatches, the CPU backend in a local variable.
struct PixelState {
  WalkState walk;          // offset   0: the ray being traced
  SurfacePoint surface;    // offset  48: the hit being shaded
  vec3 path_dir;           // offset 112: direction of the path segment that reached `surface`
  uint phase;              // offset 124: kPhase*
  vec3 throughput;         // offset 128
  uint sample_index;       // offset 140
  vec3 radiance;           // offset 144: of the current sample so far
  uint bounce;             // offset 156
  vec3 light_sum;          // offset 160: direct light at `surface`, lights so far
  uint light;              // offset 172: next light to shade
  vec3 sample_sum;         // offset 176: colour summed over the finished samples
  uint px;                 // offset 188
  vec3 light_radiance;     // offset 192: what light `light` brings if its shadow ray is clear
  uint py;                 // offset 204
  PixelOut result;         // offset 208
};                         // total 256 bytes

// PixelState::phase
SMOOTHRT_CONST uint kPhaseCamera = 0u;   // start the next sample's camera ray
SMOOTHRT_CONST uint kPhaseClosest = 1u;  // walking a camera or mirror ray
SMOOTHRT_CONST uint kPhaseLight = 2u;    // shading `surface`, light by light
SMOOTHRT_CONST uint kPhaseShadow = 3u;   // walking the shadow ray of light `light`
SMOOTHRT_CONST uint kPhaseDone = 4u;     // `result` is final
SMOOTHRT_CONST uint kPhaseCut = 5u;      // a loop ended early: the device broke the kernel

#ifdef __cplusplus
static_assert(sizeof(WideNode) == 128 && offsetof(WideNode, hi_x) == 16 &&
              offsetof(WideNode, lo_y) == 32 && offsetof(WideNode, hi_z) == 80 &&
              offsetof(WideNode, child) == 96 && offsetof(WideNode, up) == 112 &&
              offsetof(WideNode, child_count) == 116 && offsetof(WideNode, order_lo) == 120 &&
              offsetof(WideNode, order_hi) == 124);
static_assert(sizeof(TriGeom) == 48 && offsetof(TriGeom, prim_id) == 12 &&
              offsetof(TriGeom, v1) == 16 && offsetof(TriGeom, material) == 28 &&
              offsetof(TriGeom, v2) == 32 && offsetof(TriGeom, object) == 44);
static_assert(sizeof(TriShade) == 48 && offsetof(TriShade, n1) == 16 &&
              offsetof(TriShade, n2) == 32);
static_assert(sizeof(PatchHeader) == 32 && offsetof(PatchHeader, tolerance) == 16 &&
              offsetof(PatchHeader, normals) == 28);
static_assert(sizeof(PatchPoints) == 256 && sizeof(PatchNormals) == 96);
static_assert(sizeof(PatchGeom) == 384 && offsetof(PatchGeom, points) == 32 &&
              offsetof(PatchGeom, normals) == 288);
static_assert(sizeof(SubPatch) == 16 && offsetof(SubPatch, u0) == 4 &&
              offsetof(SubPatch, v0) == 8 && offsetof(SubPatch, size) == 12);
static_assert(sizeof(Material) == 48 && offsetof(Material, specular_exponent) == 12 &&
              offsetof(Material, specular) == 16 && offsetof(Material, mirror) == 28 &&
              offsetof(Material, checker_color) == 32 && offsetof(Material, checker_scale) == 44);
static_assert(sizeof(Light) == 32 && offsetof(Light, type) == 12 &&
              offsetof(Light, radiance) == 16);
static_assert(sizeof(FrameParams) == 128 && offsetof(FrameParams, width) == 12 &&
              offsetof(FrameParams, cam_forward) == 16 && offsetof(FrameParams, height) == 28 &&
              offsetof(FrameParams, cam_right) == 32 && offsetof(FrameParams, spp) == 44 &&
              offsetof(FrameParams, cam_up) == 48 && offsetof(FrameParams, max_bounces) == 60 &&
              offsetof(FrameParams, background) == 64 && offsetof(FrameParams, light_count) == 76 &&
              offsetof(FrameParams, ambient) == 80 && offsetof(FrameParams, mode) == 92 &&
              offsetof(FrameParams, tan_half_vfov) == 96 && offsetof(FrameParams, aspect) == 100 &&
              offsetof(FrameParams, node_count) == 104 && offsetof(FrameParams, tri_count) == 108 &&
              offsetof(FrameParams, bvh_width) == 116);
static_assert(sizeof(PixelOut) == 48 && offsetof(PixelOut, primid) == 12 &&
              offsetof(PixelOut, normal) == 16 && offsetof(PixelOut, depth) == 28 &&
              offsetof(PixelOut, objid) == 32 && offsetof(PixelOut, rays) == 36);
static_assert(sizeof(TileParams) == 32 && offsetof(TileParams, budget) == 16 &&
              offsetof(TileParams, pad0) == 20);
static_assert(sizeof(WalkState) == 48 && offsetof(WalkState, dir) == 16 &&
              offsetof(WalkState, next_node) == 28 && offsetof(WalkState, hit_t) == 32 &&
              offsetof(WalkState, hit_v) == 44);
static_assert(sizeof(SurfacePoint) == 64 && offsetof(SurfacePoint, geometric_normal) == 16 &&
              offsetof(SurfacePoint, shading_normal) == 32 &&
              offsetof(SurfacePoint, shadow_origin) == 48);
static_assert(sizeof(PixelState) == 256 && offsetof(PixelState, surface) == 48 &&
              offsetof(PixelState, path_dir) == 112 && offsetof(PixelState, phase) == 124 &&
              offsetof(PixelState, throughput) == 128 && offsetof(PixelState, radiance) == 144 &&
              offsetof(PixelState, light_sum) == 160 && offsetof(PixelState, sample_sum) == 176 &&
              offsetof(PixelState, px) == 188 && offsetof(PixelState, light_radiance) == 192 &&
              offsetof(PixelState, py) == 204 && offsetof(PixelState, result) == 208);
}  // namespace smoothrt::gpu
#endif

#undef SMOOTHRT_CONST
#undef SMOOTHRT_FN
#endif  // SMOOTHRT_GPU_LAYOUT_H
