// Compiles shaders/kernel/*.glsl as C++. GLM supplies GLSL's types and
// built-ins; the macros below give the kernel's parameter directions and
// buffer reads a meaning in C++. They are defined after every standard and GLM
// header (std::ios_base has members named in/out) and undefined at the end.
#pragma once

#include <cmath>
#include <cstdint>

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
inline glm::vec4 mul_sub4(const glm::vec4& a, float s, float t) {
  return store4(_mm_sub_ps(_mm_mul_ps(load4(a), _mm_set1_ps(s)), _mm_set1_ps(t)));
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
};

// The kernel's view of a packed scene, read in place.
inline KernelContext kernel_context(const PackedScene& s) {
  return KernelContext{s.nodes.data(),     s.tri_geom.data(), s.tri_shade.data(),
                       s.patches.data(),   s.sub_patches.data(), s.materials.data(),
                       s.lights.data(),    s.samples.data(),  s.frame};
}

// Asks for the nodes and leaf triangles of the children in `todo` (positions
// of `order`, as in traverse.glsl) to be read into the cache: a hint, with
// no effect on any value.
inline void prefetch_children(const KernelContext& ctx, const WideNode& node, std::uint32_t todo,
                              std::uint32_t order) {
  for (std::uint32_t p = 0; p < 4; ++p) {
    if ((todo >> p & 1u) == 0) continue;
    const std::uint32_t child = node.child[(order >> (2 * p)) & 3u];
    const char* at;
    std::uint32_t bytes;
    if (is_sub_patch_leaf(child)) {
      at = reinterpret_cast<const char*>(ctx.sub_patches + leaf_first(child));
      bytes = leaf_count(child) * std::uint32_t(sizeof(SubPatch));
    } else if (is_leaf_child(child)) {
      at = reinterpret_cast<const char*>(ctx.tri_geom + leaf_first(child));
      bytes = leaf_count(child) * std::uint32_t(sizeof(TriGeom));
    } else {
      at = reinterpret_cast<const char*>(ctx.nodes + child);
      bytes = sizeof(WideNode);
    }
    for (std::uint32_t b = 0; b < bytes; b += 64) __builtin_prefetch(at + b);
  }
}

#define IN(T) const T&
#define OUT(T) T&
#define INOUT(T) T&
#define precise
#define KCTX_DECL const KernelContext &ctx,
#define KCTX ctx,
#define FRAME ctx.frame
#define FRAME_MODE ctx.frame.mode
#define NODE(i) ctx.nodes[i]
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
#define PREFETCH_CHILDREN(node, todo, order) prefetch_children(ctx, node, todo, order)
#define K_MUL_SUB4(a, s, t) mul_sub4(a, s, t)
#define K_MIN4(a, b) min4(a, b)
#define K_MAX4(a, b) max4(a, b)
#define K_LE_MASK4(a, b) le_mask4(a, b)
// IEEE division and sqrt are already correctly rounded; exact_math.glsl's
// routines are compiled too, for tests/exact_math_test.cpp.
#define K_EXACT_MATH false
#define K_IMPRECISE_ULPS 0u

// Each translation unit that includes the kernel gets its own copy (GLSL has
// no `inline`); which of them a unit does not call is no one's concern.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
namespace {
#include "../shaders/kernel/render_pixel.glsl"
}  // namespace
#pragma GCC diagnostic pop

#undef IN
#undef OUT
#undef INOUT
#undef precise
#undef KCTX_DECL
#undef KCTX
#undef FRAME
#undef FRAME_MODE
#undef NODE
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
#undef PREFETCH_CHILDREN
#undef K_MUL_SUB4
#undef K_MIN4
#undef K_MAX4
#undef K_LE_MASK4
#undef K_EXACT_MATH
#undef K_IMPRECISE_ULPS

}  // namespace smoothrt::kernel
