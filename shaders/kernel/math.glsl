// Arithmetic both backends must do bit for bit alike. Every helper here is
// written out by hand rather than taken from GLSL or GLM:
//  - dot/cross/normalize: glslang does not mark built-in dot/cross as
//    NoContraction, and GLM's normalize multiplies by 1/sqrt where GPUs divide;
//  - min/max: GLSL and GLM disagree on NaN operands, a ternary does not;
//  - pow: only integer exponents, built from multiplications, because
//    transcendental functions differ by tens of ulp between drivers and libm.
// `precise` stops a GPU compiler from fusing a*b+c; the C++ build gets the
// same guarantee from -ffp-contract=off.
#ifndef SMOOTHRT_KERNEL_MATH_GLSL
#define SMOOTHRT_KERNEL_MATH_GLSL

// The kernel's only division and square root: Vulkan lets OpFDiv be off by
// 2.5 ulp and sqrt be as loose as inversesqrt, so these are the places a
// device could differ from the CPU (a test checks that no other kernel line
// divides or takes a root). The includer defines
//  - K_NATIVE_SQRT(x): sqrt in GLSL, std::sqrt in C++ (the prelude imports
//    no sqrt of its own);
//  - K_EXACT_MATH: whether k_div and k_sqrt use exact_math.glsl's correctly
//    rounded routines (GLSL: `--gpu-math exact`, the default) or the
//    device's own operations; C++ uses its IEEE `/` and std::sqrt, which
//    tests/exact_math_test.cpp proves give the same bits;
//  - K_EXACT_CHECK: whether the exact routines first check the device's own
//    result and run the full routine only where that fails (a GPU, whose
//    warps skip a branch no lane takes), or run the full routine alone (a
//    CPU device: llvmpipe runs both sides of a branch under a mask, so the
//    check was pure extra work). Both give the same bits;
//  - K_IMPRECISE_ULPS: 0, or (GLSL, SMOOTHRT_VK_IMPRECISE=N) how many ulp
//    the device's own division and root are made to be off by, standing in
//    for a device at Vulkan's minimum precision.

// q moved by up to `ulps` units in the last place, by a fixed hash of the
// operands: what a device within `ulps` of the right answer may return. 0,
// Inf, NaN and the floats within `ulps` steps of them stay as they are.
float k_perturbed(float q, float a, float b, uint ulps) {
  uint bits = floatBitsToUint(q);
  uint magnitude = bits & 0x7FFFFFFFu;
  if (ulps == 0u || magnitude <= ulps || magnitude >= 0x7F800000u - ulps) {
    return q;
  }
  uint h = floatBitsToUint(a) * 0x9E3779B1u + floatBitsToUint(b) * 0x85EBCA77u;
  h = (h ^ (h >> 15u)) * 0x2C1B3C6Du;
  h = h ^ (h >> 13u);
  uint step = h % (2u * ulps + 1u);  // 0 to 2 ulps; `ulps` leaves q alone
  return uintBitsToFloat(bits + step - ulps);
}

// The device's own a / b and sqrt(a), each perturbed by up to `ulps`.
float k_div_native(float a, float b, uint ulps) {
  precise float q = a / b;
  return k_perturbed(q, a, b, ulps);
}
float k_sqrt_native(float a, uint ulps) { return k_perturbed(K_NATIVE_SQRT(a), a, a, ulps); }

#include "exact_math.glsl"

float k_div(float a, float b) {
  if (K_EXACT_MATH) {
    return K_EXACT_CHECK ? k_div_exact(a, b, K_IMPRECISE_ULPS) : k_div_full(a, b, K_IMPRECISE_ULPS);
  }
  return k_div_native(a, b, K_IMPRECISE_ULPS);
}
float k_sqrt(float a) {
  if (K_EXACT_MATH) {
    return K_EXACT_CHECK ? k_sqrt_exact(a, K_IMPRECISE_ULPS) : k_sqrt_full(a, K_IMPRECISE_ULPS);
  }
  return k_sqrt_native(a, K_IMPRECISE_ULPS);
}
vec3 k_div3(IN(vec3) v, float b) { return vec3(k_div(v.x, b), k_div(v.y, b), k_div(v.z, b)); }

float k_min(float a, float b) { return a < b ? a : b; }
float k_max(float a, float b) { return a > b ? a : b; }

float k_abs(float a) { return a < 0.0f ? -a : a; }

float k_dot(IN(vec3) a, IN(vec3) b) {
  precise float r = a.x * b.x + a.y * b.y + a.z * b.z;
  return r;
}

vec3 k_cross(IN(vec3) a, IN(vec3) b) {
  precise float x = a.y * b.z - a.z * b.y;
  precise float y = a.z * b.x - a.x * b.z;
  precise float z = a.x * b.y - a.y * b.x;
  return vec3(x, y, z);
}

float k_length(IN(vec3) v) { return k_sqrt(k_dot(v, v)); }

// v / |v|, or v itself when it has no length (never NaN from 0/0).
vec3 k_normalize(IN(vec3) v) {
  float len = k_length(v);
  if (len > 0.0f) {
    return k_div3(v, len);
  }
  return v;
}

// a + b * s, unfused.
vec3 k_madd(IN(vec3) a, IN(vec3) b, float s) {
  precise vec3 r = a + b * s;
  return r;
}

// The smallest normal float. A device may flush anything smaller to zero
// (Vulkan allows it), so a value below it decides nothing both backends must
// agree on.
const float kMinNormal = 1.17549435e-38f;

// The neighbouring float of a finite x above it (up) or below it: a step
// of the bit pattern, exact on every device. Zero steps to the smallest
// normal float, which no device flushes.
float k_next_float(float x, bool up) {
  if (x == 0.0f) {
    return up ? kMinNormal : -kMinNormal;
  }
  uint bits = floatBitsToUint(x);
  bool away_from_zero = (x > 0.0f) == up;
  return uintBitsToFloat(away_from_zero ? bits + 1u : bits - 1u);
}

// The largest |x| k_reciprocal_approx takes, 2^125: a round bound below
// 8.07e37, above which its first guess would be a denormal, which a device
// may flush.
const float kMaxReciprocable = 4.2535296e37f;

// Whether k_reciprocal_approx takes x: kMinNormal <= |x| <= kMaxReciprocable
// (false for 0, denormals, Inf and NaN).
bool k_reciprocable(float x) {
  float a = k_abs(x);
  return a >= kMinNormal && a <= kMaxReciprocable;
}

// 1/x within 2 ulps for a k_reciprocable x, from + - * and integer
// operations only: the bit pattern 0x7EF311C3 - bits(|x|) is within 5.1 % of
// 1/|x| (the exponent negated, the significand roughly so), and three Newton
// steps y (2 - |x| y) square that error to under 2e-7. For the patch test
// (patch_intersect.glsl: the start's plane, each Newton step, the domain
// margin), which needs the same bits on both backends but not the correctly
// rounded quotient: k_div's exact routine there was 7 % of lavapipe's
// instructions on the quad bunny.
float k_reciprocal_approx(float x) {
  uint bits = floatBitsToUint(x);
  uint sign = bits & 0x80000000u;
  uint magnitude = bits ^ sign;
  float ax = uintBitsToFloat(magnitude);
  float y0 = uintBitsToFloat(0x7EF311C3u - magnitude);
  // Written out, not a loop: llvmpipe counts loop iterations against a limit.
  precise float y1 = y0 * (2.0f - ax * y0);
  precise float y2 = y1 * (2.0f - ax * y1);
  precise float y3 = y2 * (2.0f - ax * y2);
  return uintBitsToFloat(floatBitsToUint(y3) | sign);
}

vec3 k_abs3(IN(vec3) v) { return vec3(k_abs(v.x), k_abs(v.y), k_abs(v.z)); }

// x^e for an integer exponent, by squaring.
float k_pow_int(float x, uint e) {
  float result = 1.0f;
  float base = x;
  uint rest = e;
  while (rest > 0u) {
    if ((rest & 1u) != 0u) {
      result = result * base;
    }
    base = base * base;
    rest = rest >> 1u;
  }
  return result;
}

#endif
