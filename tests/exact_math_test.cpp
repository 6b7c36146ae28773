// shaders/kernel/exact_math.glsl compiled as C++ against the CPU's IEEE
// division and sqrt: the same bits on edge cases and on millions of random
// operands, also when the device's own division and root it starts from are
// off by a few ulp (SMOOTHRT_VK_IMPRECISE). This is what lets the CPU
// reference keep its native `/` and std::sqrt while the GPU runs the
// routines.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <vector>

#include "cpu_ref/kernel_prelude.h"

namespace smoothrt {
namespace {

using kernel::k_div_exact;
using kernel::k_div_full;
using kernel::k_div_native;
using kernel::k_sqrt_exact;
using kernel::k_sqrt_full;
using kernel::k_sqrt_native;

float from_bits(std::uint32_t bits) { return std::bit_cast<float>(bits); }
std::uint32_t bits_of(float x) { return std::bit_cast<std::uint32_t>(x); }

// Equal bits, or both NaN (IEEE leaves a NaN's payload open).
::testing::AssertionResult same_float(float expected, float actual) {
  if (std::isnan(expected) && std::isnan(actual)) return ::testing::AssertionSuccess();
  if (bits_of(expected) == bits_of(actual)) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << std::hexfloat << "expected " << expected << " (0x"
                                       << std::hex << bits_of(expected) << "), got " << actual
                                       << " (0x" << bits_of(actual) << ")";
}

// Both ways a device can run the exact routines (math.glsl's K_EXACT_CHECK):
// the device's own result checked first (GPUs), or the full routine alone
// (CPU devices such as lavapipe), each against the CPU's IEEE operation.
::testing::AssertionResult divides_like_ieee(float a, float b, std::uint32_t ulps) {
  ::testing::AssertionResult checked = same_float(a / b, k_div_exact(a, b, ulps));
  if (!checked) return checked << " (the device's quotient checked first)";
  ::testing::AssertionResult full = same_float(a / b, k_div_full(a, b, ulps));
  if (!full) return full << " (the full routine alone)";
  return ::testing::AssertionSuccess();
}
::testing::AssertionResult roots_like_ieee(float x, std::uint32_t ulps) {
  ::testing::AssertionResult checked = same_float(std::sqrt(x), k_sqrt_exact(x, ulps));
  if (!checked) return checked << " (the device's root checked first)";
  ::testing::AssertionResult full = same_float(std::sqrt(x), k_sqrt_full(x, ulps));
  if (!full) return full << " (the full routine alone)";
  return ::testing::AssertionSuccess();
}

// Zeros, denormals, the normal range's ends, powers of two, neighbours of
// one, infinities and NaN, each with both signs.
std::vector<float> edge_operands() {
  const std::vector<std::uint32_t> magnitudes = {
      0x00000000u, 0x00000001u, 0x00000002u, 0x00000003u, 0x00000005u, 0x000FFFFFu,
      0x00400000u, 0x00400001u, 0x007FFFFEu, 0x007FFFFFu, 0x00800000u, 0x00800001u,
      0x00FFFFFFu, 0x01000000u, 0x0C000000u, 0x33800000u, 0x34000000u, 0x3F000000u,
      0x3F7FFFFFu, 0x3F800000u, 0x3F800001u, 0x3FB504F3u, 0x3FFFFFFFu, 0x40000000u,
      0x40400000u, 0x40A00000u, 0x41200000u, 0x4B000000u, 0x4B7FFFFFu, 0x5F000000u,
      0x7E800000u, 0x7F000000u, 0x7F7FFFFEu, 0x7F7FFFFFu, 0x7F800000u, 0x7FC00000u,
      0x7F800001u, 0x7FFFFFFFu};
  std::vector<float> out;
  for (std::uint32_t m : magnitudes) {
    out.push_back(from_bits(m));
    out.push_back(from_bits(m | 0x80000000u));
  }
  return out;
}

TEST(ExactMath, DivisionMatchesIeeeOnEveryPairOfEdgeOperands) {
  const std::vector<float> ops = edge_operands();
  for (float a : ops)
    for (float b : ops)
      ASSERT_TRUE(divides_like_ieee(a, b, 0u)) << std::hexfloat << a << " / " << b;
}

TEST(ExactMath, SquareRootMatchesIeeeOnEdgeOperands) {
  for (float x : edge_operands())
    ASSERT_TRUE(roots_like_ieee(x, 0u)) << std::hexfloat << "sqrt " << x;
}

// Random bit patterns cover every exponent (overflow, denormal results and
// zeros come up); random significands near one exponent cover the common
// case densely; small powers of two make denormal halfway cases.
TEST(ExactMath, DivisionMatchesIeeeOnRandomOperandsEvenFromAGuessOffByAFewUlp) {
  std::mt19937 rng(17);
  std::uniform_int_distribution<std::uint32_t> any_bits;
  std::uniform_int_distribution<std::uint32_t> frac(0, 0x7FFFFFu);
  std::uniform_int_distribution<std::uint32_t> near_exponent(120, 134);
  std::uniform_int_distribution<std::uint32_t> tiny(0, 0x1FFFu);
  std::uniform_int_distribution<int> small_power(0, 8);
  for (std::uint32_t ulps : {0u, 1u, 2u, 3u, 32u}) {
    for (int i = 0; i < 400000; ++i) {
      const float a = from_bits(any_bits(rng)), b = from_bits(any_bits(rng));
      ASSERT_TRUE(divides_like_ieee(a, b, ulps))
          << std::hexfloat << a << " / " << b << " from a guess off by " << ulps;
      const float c = from_bits((near_exponent(rng) << 23) | frac(rng));
      const float d = from_bits((near_exponent(rng) << 23) | frac(rng) | (any_bits(rng) & 0x80000000u));
      ASSERT_TRUE(divides_like_ieee(c, d, ulps))
          << std::hexfloat << c << " / " << d << " from a guess off by " << ulps;
      const float e = from_bits(tiny(rng)), f = std::ldexp(1.0f, small_power(rng));
      ASSERT_TRUE(divides_like_ieee(e, f, ulps))
          << std::hexfloat << e << " / " << f << " from a guess off by " << ulps;
    }
  }
}

// Every 251st bit pattern: all exponents, denormals, negatives and NaNs
// (every 753rd, odd and even ones alike, for the full routine alone too, to
// keep the sanitizer run short).
TEST(ExactMath, SquareRootMatchesIeeeAcrossTheWholeRangeEvenFromAGuessOffByAFewUlp) {
  for (std::uint32_t ulps : {0u, 2u, 32u}) {
    std::uint32_t i = 0;
    for (std::uint64_t bits = ulps; bits <= 0xFFFFFFFFu; bits += 251, ++i) {
      const float x = from_bits(std::uint32_t(bits));
      ASSERT_TRUE(i % 3 == 0 ? roots_like_ieee(x, ulps) : same_float(std::sqrt(x), k_sqrt_exact(x, ulps)))
          << std::hexfloat << "sqrt " << x << " from a guess off by " << ulps;
    }
  }
}

// Results just below a power of two, from guesses that land on it: the
// power's lower neighbour is only half a unit away, so the fast path's
// half-unit test must not vouch for it (it did, once, for sqrt).
TEST(ExactMath, AGuessOnAPowerOfTwoJustAboveTheResultIsCorrected) {
  for (std::uint32_t ulps = 0; ulps <= 4; ++ulps) {
    for (std::uint32_t field = 1; field < 255; ++field)
      for (std::uint32_t below = 0; below < 8; ++below) {
        const float x = from_bits((field << 23 | 0x7FFFFFu) - below);
        ASSERT_TRUE(roots_like_ieee(x, ulps))
            << std::hexfloat << "sqrt " << x << " from a guess off by " << ulps;
      }
    for (std::uint32_t i = 0; i < 64; ++i)
      for (std::uint32_t j = 0; j < 64; ++j) {
        const float a = from_bits(0x3F7FFFC0u + i), b = from_bits(0x3F800000u + j);
        ASSERT_TRUE(divides_like_ieee(a, b, ulps))
            << std::hexfloat << a << " / " << b << " from a guess off by " << ulps;
      }
  }
}

// The stand-in for an imprecise device really is one: most results move,
// none by more than the ulps asked for, and the pattern is fixed.
TEST(ExactMath, ImpreciseNativeOperationsAreOffByAtMostTheUlpsAskedFor) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> value(0.01f, 100.0f);
  int moved = 0;
  const int n = 10000;
  for (int i = 0; i < n; ++i) {
    const float a = value(rng), b = value(rng);
    const float q = k_div_native(a, b, 2u);
    const int off = int(bits_of(q)) - int(bits_of(a / b));
    EXPECT_LE(std::abs(off), 2) << a << " / " << b;
    moved += off != 0;
    EXPECT_EQ(bits_of(q), bits_of(k_div_native(a, b, 2u)));
    const int root_off = int(bits_of(k_sqrt_native(a, 2u))) - int(bits_of(std::sqrt(a)));
    EXPECT_LE(std::abs(root_off), 2) << "sqrt " << a;
  }
  EXPECT_GT(moved, n / 2);
  EXPECT_EQ(bits_of(k_div_native(1.0f, 3.0f, 0u)), bits_of(1.0f / 3.0f));
}

// The patch test's reciprocal (kernel/math.glsl): no division, within 2 ulps
// of the correctly rounded 1/x over its whole range (kMinNormal to 2^125,
// either sign), where its first guess is a normal float.
TEST(ExactMath, ApproximateReciprocalIsWithinTwoUlpsOfIeee) {
  std::mt19937 rng(23);
  // Biased exponents 1 to 251: kMinNormal up to just below 2^125.
  std::uniform_int_distribution<std::uint32_t> exponent(1, 251);
  std::uniform_int_distribution<std::uint32_t> frac(0, 0x7FFFFFu);
  std::uniform_int_distribution<std::uint32_t> sign(0, 1);
  int exact = 0;
  constexpr int kOperands = 2000000;
  for (int i = 0; i < kOperands; ++i) {
    const float x = from_bits((sign(rng) << 31) | (exponent(rng) << 23) | frac(rng));
    const float approx = kernel::k_reciprocal_approx(x);
    const float ieee = 1.0f / x;
    const std::int64_t ulps = std::abs(std::int64_t(bits_of(approx)) - std::int64_t(bits_of(ieee)));
    ASSERT_LE(ulps, 2) << std::hexfloat << "1 / " << x << ": " << approx << " against " << ieee;
    exact += ulps == 0 ? 1 : 0;
  }
  // Mostly the correctly rounded value itself (a test that it is not a
  // coarser approximation that happens to stay within 2 ulps).
  EXPECT_GT(exact, kOperands / 2);
  for (float x : {kernel::kMinNormal, kernel::kMaxReciprocable, -kernel::kMaxReciprocable}) {
    EXPECT_TRUE(kernel::k_reciprocable(x));
    const std::int64_t ulps = std::abs(std::int64_t(bits_of(kernel::k_reciprocal_approx(x))) -
                                       std::int64_t(bits_of(1.0f / x)));
    EXPECT_LE(ulps, 2) << std::hexfloat << x;
  }
  for (float x : {0.0f, from_bits(1u), std::nextafter(kernel::kMaxReciprocable, 1e38f),
                  std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN()})
    EXPECT_FALSE(kernel::k_reciprocable(x)) << std::hexfloat << x;
}

}  // namespace
}  // namespace smoothrt
