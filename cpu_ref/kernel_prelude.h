// Compiles shaders/kernel/*.glsl as C++. GLM supplies GLSL's types and
// built-ins; the macros below give the kernel's parameter directions and
// buffer reads a meaning in C++. They are defined after every standard and GLM
// header (std::ios_base has members named in/out) and undefined at the end.
#pragma once

#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "gpu_layout/gpu_layout.h"

namespace smoothrt::kernel {

using namespace smoothrt::gpu;
using glm::findMSB;
using glm::floatBitsToUint;
using glm::uintBitsToFloat;
using std::floor;

// The buffers one kernel invocation reads; the GLSL build reads the same
// arrays as texel and storage buffers.
struct KernelContext {
  const BvhNode* nodes;
  const TriGeom* tri_geom;
  const TriShade* tri_shade;
  const Material* materials;
  const Light* lights;
  const vec2* samples;
  FrameParams frame;
};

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
#define MATERIAL(i) ctx.materials[i]
#define LIGHT(i) ctx.lights[i]
#define SAMPLE(i) ctx.samples[i]
#define PREFETCH_NODE(i) __builtin_prefetch(ctx.nodes + (i))
#define K_NATIVE_SQRT(x) std::sqrt(x)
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
#undef MATERIAL
#undef LIGHT
#undef SAMPLE
#undef PREFETCH_NODE
#undef K_NATIVE_SQRT
#undef K_EXACT_MATH
#undef K_IMPRECISE_ULPS

}  // namespace smoothrt::kernel
