// Compiles shaders/kernel/*.glsl as C++. GLM supplies GLSL's types and
// built-ins; the macros below give the kernel's parameter directions and
// buffer reads a meaning in C++. They are defined after every standard and GLM
// header (std::ios_base has members named in/out) and undefined at the end.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include <glm/glm.hpp>
#include <immintrin.h>

#include "gpu_layout/gpu_layout.h"
#include "render/packed_scene.h"

namespace smoothrt::kernel {

using namespace smoothrt::gpu;
using glm::findMSB;
using glm::floatBitsToUint;
using glm::uintBitsToFloat;
using std::floor;

// The kernel's four-lane operations (K_*4 below; trace.comp has the GLSL
// forms). Each is the lane-wise scalar operation exactly: SSE's mul/sub
// round like the scalar ones, minps(a, b) is a < b ? a : b and maxps(a, b)
// a > b ? a : b, NaNs included, and cmpleps is false on a NaN as <= is. GCC
// does not vectorise GLM's vec4 on its own (each lane stays a scalar op).
inline __m128 load4(const glm::vec4& v) { return _mm_loadu_ps(&v.x); }
inline glm::vec4 store4(__m128 m) {
  glm::vec4 v;
  _mm_storeu_ps(&v.x, m);
  return v;
}
inline glm::vec4 mul_sub4(const glm::vec4& a, const glm::vec4& s, const glm::vec4& t) {
  return store4(_mm_sub_ps(_mm_mul_ps(load4(a), load4(s)), load4(t)));
}
// K_NODE_PLANE: an axis's lo plane (upper 0) or hi plane (upper 1) as one
// load at a per-ray offset into the node, where a select costs a compare and
// a branch per axis and node. hi follows lo in WideNode.
inline glm::vec4 node_plane(const WideNode& node, std::size_t lo_offset, std::uint32_t upper) {
  static_assert(offsetof(WideNode, hi_x) == offsetof(WideNode, lo_x) + sizeof(glm::vec4));
  static_assert(offsetof(WideNode, hi_y) == offsetof(WideNode, lo_y) + sizeof(glm::vec4));
  static_assert(offsetof(WideNode, hi_z) == offsetof(WideNode, lo_z) + sizeof(glm::vec4));
  const char* plane = reinterpret_cast<const char*>(&node) + lo_offset + sizeof(glm::vec4) * upper;
  return store4(_mm_loadu_ps(reinterpret_cast<const float*>(plane)));
}
// octant_order() as one byte load: order_lo and order_hi are adjacent
// little-endian words, so octant o's order is byte o from order_lo.
inline std::uint32_t octant_order_byte(const WideNode& node, std::uint32_t octant) {
  static_assert(offsetof(WideNode, order_hi) == offsetof(WideNode, order_lo) + 4);
  static_assert(std::endian::native == std::endian::little);
  return reinterpret_cast<const unsigned char*>(&node)[offsetof(WideNode, order_lo) + octant];
}
// K_CHILD: a slot's child word loaded from the node itself, where a lane of
// the walk's copy was a 16-byte spill and a 4-byte reload on the chain from
// one node to the next.
inline std::uint32_t node_child(const WideNode& node, std::uint32_t slot) {
  std::uint32_t child;
  std::memcpy(&child, reinterpret_cast<const char*>(&node) + offsetof(WideNode, child) +
                          sizeof(std::uint32_t) * slot, sizeof child);
  return child;
}
inline glm::vec4 sub4(const glm::vec4& a, const glm::vec4& b) {
  return store4(_mm_sub_ps(load4(a), load4(b)));
}
inline glm::vec4 scale4(const glm::vec4& a, float s) {
  return store4(_mm_mul_ps(load4(a), _mm_set1_ps(s)));
}
inline glm::vec4 add_scaled4(const glm::vec4& acc, const glm::vec4& a, float s) {
  return store4(_mm_add_ps(load4(acc), _mm_mul_ps(load4(a), _mm_set1_ps(s))));
}
inline glm::vec4 min4(const glm::vec4& a, const glm::vec4& b) {
  return store4(_mm_min_ps(load4(a), load4(b)));
}
inline glm::vec4 max4(const glm::vec4& a, const glm::vec4& b) {
  return store4(_mm_max_ps(load4(a), load4(b)));
}
inline std::uint32_t le_mask4(const glm::vec4& a, const glm::vec4& b) {
  return static_cast<std::uint32_t>(_mm_movemask_ps(_mm_cmple_ps(load4(a), load4(b))));
}

// The buffers one kernel invocation reads; the GLSL build reads the same
// arrays as texel and storage buffers.
struct KernelContext {
  const WideNode* nodes;
  const TriGeom* tri_geom;
  const TriShade* tri_shade;
  const PatchGeom* patches;
  const SubPatch* sub_patches;
  const Material* materials;
  const Light* lights;
  const vec2* samples;
  FrameParams frame;
  // Whether walks may be stopped by their budget (K_BUDGETED). CpuBackend
  // renders without a loop budget with it a constant false, so the walk's
  // budget tests compile away.
  bool budgeted = true;
};

// The kernel's view of a packed scene, read in place.
inline KernelContext kernel_context(const PackedScene& s) {
  return KernelContext{s.nodes.data(),     s.tri_geom.data(), s.tri_shade.data(),
                       s.patches.data(),   s.sub_patches.data(), s.materials.data(),
                       s.lights.data(),    s.samples.data(),  s.frame};
}

#define IN(T) const T&
// A struct read from a buffer: bound in place in C++ (a 128-byte node copy
// was a tenth of the walk's instructions), a copy in GLSL.
#define BUFFER_REF(T) const T&
#define OUT(T) T&
#define INOUT(T) T&
#define precise
#define KCTX_DECL const KernelContext &ctx,
#define KCTX ctx,
#define FRAME ctx.frame
// A constant where CpuBackend renders (cpu_backend.cpp sets it in its own
// copy of the context and inlines the kernel), as kFrameMode is in GLSL.
#define FRAME_MODE ctx.frame.mode
#define NODE(i) ctx.nodes[i]
#define NODE_UP(i) ctx.nodes[i].up
#define TRI_GEOM(i) ctx.tri_geom[i]
#define TRI_SHADE(i) ctx.tri_shade[i]
#define SUB_PATCH(i) ctx.sub_patches[i]
#define PATCH_HEADER(i) ctx.patches[i].header
#define PATCH_POINTS(i) ctx.patches[i].points
#define PATCH_NORMALS(i) ctx.patches[i].normals
#define MATERIAL(i) ctx.materials[i]
#define LIGHT(i) ctx.lights[i]
#define SAMPLE(i) ctx.samples[i]
#define K_NATIVE_SQRT(x) std::sqrt(x)
#define K_OCTANT_ORDER(node, octant) octant_order_byte(node, octant)
#define K_NODE_PLANE(n, lo, hi, upper) node_plane(n, offsetof(WideNode, lo), upper)
#define K_MUL_SUB4(a, s, t) mul_sub4(a, s, t)
#define K_SUB4(a, b) sub4(a, b)
#define K_SCALE4(a, s) scale4(a, s)
#define K_ADD_SCALED4(acc, a, s) add_scaled4(acc, a, s)
#define K_MIN4(a, b) min4(a, b)
#define K_MAX4(a, b) max4(a, b)
#define K_LE_MASK4(a, b) le_mask4(a, b)
#define K_ORDERED_HITS(slot_hits, order) ordered_hits_lookup(slot_hits, order)
#define K_POSITIONS_AFTER(order, slot) positions_after_lookup(order, slot)
#define K_CHILD(children, node_index, slot) node_child(ctx.nodes[node_index], slot)
#define K_LOWEST_BIT(m) static_cast<std::uint32_t>(__builtin_ctz(m))
// Whether the walk keeps the node it left for a leaf, to go on there without
// reading it again (traverse.glsl).
#define K_KEEP_NODE true
// Whether the walk loads the first child in its node's order before the box
// test, and takes it behind a predicted branch (traverse.glsl).
#define K_GUESS_FIRST true
#define K_BUDGETED ctx.budgeted
#define K_LIKELY(c) __builtin_expect(c, 1)
// IEEE division and sqrt are already correctly rounded; exact_math.glsl's
// routines are compiled too, for tests/exact_math_test.cpp.
#define K_EXACT_MATH false
#define K_EXACT_CHECK true
#define K_IMPRECISE_ULPS 0u
// Every scene may hold both kinds of leaf (GLSL specialises per scene).
#define K_HAS_TRIANGLES true
#define K_HAS_SUB_PATCHES true
#define K_HAS_QUAD_PATCHES true
#define K_HAS_TRI_PATCHES true

// Each translation unit that includes the kernel gets its own copy (GLSL has
// no `inline`); which of them a unit does not call is no one's concern.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
namespace {
std::uint32_t ordered_hits_lookup(std::uint32_t slot_hits, std::uint32_t order);
std::uint32_t positions_after_lookup(std::uint32_t order, std::uint32_t slot);
#include "../shaders/kernel/render_pixel.glsl"
// ordered_hits() and positions_after() for every order byte and argument,
// from the kernel's own functions, so the tables cannot disagree with the
// GLSL walk.
template <std::uint32_t kArgs, typename F>
std::array<std::uint8_t, 256 * kArgs> order_table(F f) {
  std::array<std::uint8_t, 256 * kArgs> table{};
  for (std::uint32_t order = 0; order < 256; ++order)
    for (std::uint32_t arg = 0; arg < kArgs; ++arg)
      table[order * kArgs + arg] = static_cast<std::uint8_t>(f(order, arg));
  return table;
}
const auto kOrderedHitsTable =
    order_table<16>([](std::uint32_t order, std::uint32_t hits) { return ordered_hits(hits, order); });
const auto kPositionsAfterTable = order_table<4>(positions_after);
inline std::uint32_t ordered_hits_lookup(std::uint32_t slot_hits, std::uint32_t order) {
  return kOrderedHitsTable[order * 16 + slot_hits];
}
inline std::uint32_t positions_after_lookup(std::uint32_t order, std::uint32_t slot) {
  return kPositionsAfterTable[order * 4 + slot];
}
}  // namespace
#pragma GCC diagnostic pop

#undef IN
#undef BUFFER_REF
#undef OUT
#undef INOUT
#undef precise
#undef KCTX_DECL
#undef KCTX
#undef FRAME
#undef FRAME_MODE
#undef NODE
#undef NODE_UP
#undef TRI_GEOM
#undef TRI_SHADE
#undef SUB_PATCH
#undef PATCH_HEADER
#undef PATCH_POINTS
#undef PATCH_NORMALS
#undef MATERIAL
#undef LIGHT
#undef SAMPLE
#undef K_NATIVE_SQRT
#undef K_OCTANT_ORDER
#undef K_NODE_PLANE
#undef K_MUL_SUB4
#undef K_SUB4
#undef K_SCALE4
#undef K_ADD_SCALED4
#undef K_MIN4
#undef K_MAX4
#undef K_LE_MASK4
#undef K_ORDERED_HITS
#undef K_POSITIONS_AFTER
#undef K_CHILD
#undef K_LOWEST_BIT
#undef K_KEEP_NODE
#undef K_GUESS_FIRST
#undef K_BUDGETED
#undef K_LIKELY
#undef K_EXACT_MATH
#undef K_EXACT_CHECK
#undef K_HAS_TRIANGLES
#undef K_HAS_SUB_PATCHES
#undef K_HAS_QUAD_PATCHES
#undef K_HAS_TRI_PATCHES
#undef K_IMPRECISE_ULPS

}  // namespace smoothrt::kernel
