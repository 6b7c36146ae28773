// Division and square root correctly rounded (IEEE 754 binary32, round to
// nearest, ties to even) on every Vulkan device. Vulkan lets OpFDiv be off by
// 2.5 ulp and sqrt be as loose as inversesqrt, and may flush denormals; its
// integer operations are exact everywhere. So the result is decided in
// integers: the operands' significands, a quotient (or root) of 24 bits and
// its exact remainder. The device's own division and root (k_div_native,
// k_sqrt_native, which the includer defines, each perturbed by `ulps` for
// tests) only give a first guess, which one Newton step on the exact
// remainder and a ±1 fix make exact; a guess off by up to 32 ulp is
// still corrected. No loops: llvmpipe counts every loop iteration of an
// invocation against one limit (render_pixel.glsl).
//
// Special values follow IEEE 754: NaN in, NaN out (always the quiet NaN
// 0x7FC00000: IEEE leaves the payload open); x/±0 and ±Inf/y signed infinities;
// 0/0, Inf/Inf and the root of a negative number NaN; denormal operands and
// results exact. tests/exact_math_test.cpp compares these with the CPU's own
// division and sqrt on edge cases and millions of random operands.
#ifndef SMOOTHRT_KERNEL_EXACT_MATH_GLSL
#define SMOOTHRT_KERNEL_EXACT_MATH_GLSL

const uint kSignBit = 0x80000000u;
const uint kInfBits = 0x7F800000u;
const uint kFracBits = 0x007FFFFFu;
const uint kHiddenBit = 0x00800000u;
const uint kQuietNanBits = 0x7FC00000u;

// A finite, nonzero magnitude (bits without the sign) as m * 2^(e - 150) with
// m in [2^23, 2^24): a denormal's significand is shifted up and its
// exponent made smaller to match.
struct FloatParts {
  uint m;
  int e;
};

FloatParts float_parts(uint magnitude) {
  FloatParts p;
  uint field = magnitude >> 23u;
  uint frac = magnitude & kFracBits;
  if (field != 0u) {
    p.m = frac | kHiddenBit;
    p.e = int(field);
  } else {
    int shift = 23 - findMSB(frac);
    p.m = frac << uint(shift);
    p.e = 1 - shift;
  }
  return p;
}

// The magnitude bits of (q + f) * 2^(field - 150) rounded to nearest even,
// for q in [2^23, 2^24) and a fraction f in [0, 1) given as its comparison
// with 1/2 (rest_vs_half: -1, 0, 1) and whether it is 0. field is the
// exponent field a normal result has; at 255 or more the result is
// infinite, at 0 or less denormal (shifted right, rounding the bits shifted
// out together with f).
uint round_and_pack(uint q, int field, int rest_vs_half, bool rest_is_zero) {
  if (field >= 255) {
    return kInfBits;
  }
  if (field >= 1) {
    bool up = rest_vs_half > 0 || (rest_vs_half == 0 && (q & 1u) != 0u);
    // q's hidden bit adds one to the field; a carry out of q moves the
    // result to the next binade, up to infinity.
    return (uint(field - 1) << 23u) + q + (up ? 1u : 0u);
  }
  // Below 2^-126: q >> s units of 2^-149. From s = 25 on, everything rounds to 0.
  uint s = uint(1 - field < 25 ? 1 - field : 25);
  uint kept = q >> s;
  uint dropped = q & ((1u << s) - 1u);
  uint half_unit = 1u << (s - 1u);
  bool up = dropped > half_unit ||
            (dropped == half_unit && (!rest_is_zero || (kept & 1u) != 0u));
  return kept + (up ? 1u : 0u);
}

// Whether bits are those of a normal float (not 0, denormal, Inf or NaN).
bool is_normal_bits(uint bits) { return (bits & kInfBits) - kHiddenBit < kInfBits - kHiddenBit; }

// Whether a result's bits can be checked by the fast paths below: normal,
// and not a power of two, whose lower neighbour is only half a unit away
// (so the half-unit test around it would be wrong on that side).
bool is_checkable_bits(uint bits) { return is_normal_bits(bits) && (bits & kFracBits) != 0u; }

// The significand of normal float bits, hidden bit included, and the exponent field.
uint significand_of(uint bits) { return (bits & kFracBits) | kHiddenBit; }
int field_of(uint bits) { return int((bits >> 23u) & 0xFFu); }

// a / b correctly rounded, from scratch, for any operands: the slow path of
// k_div_exact, and all of k_div where K_EXACT_CHECK is off (math.glsl).
float k_div_full(float a, float b, uint ulps) {
  uint bits_a = floatBitsToUint(a);
  uint bits_b = floatBitsToUint(b);
  uint sign = (bits_a ^ bits_b) & kSignBit;
  uint mag_a = bits_a & ~kSignBit;
  uint mag_b = bits_b & ~kSignBit;
  if (mag_a > kInfBits || mag_b > kInfBits) {
    return uintBitsToFloat(kQuietNanBits);
  }
  if (mag_a == kInfBits) {
    return uintBitsToFloat(mag_b == kInfBits ? kQuietNanBits : (sign | kInfBits));
  }
  if (mag_b == kInfBits) {
    return uintBitsToFloat(sign);
  }
  if (mag_b == 0u) {
    return uintBitsToFloat(mag_a == 0u ? kQuietNanBits : (sign | kInfBits));
  }
  if (mag_a == 0u) {
    return uintBitsToFloat(sign);
  }
  FloatParts pa = float_parts(mag_a);
  FloatParts pb = float_parts(mag_b);
  // q = floor(n / pb.m), n = pa.m * 2^shift, has 24 bits: shift 24 when
  // pa.m / pb.m is below 1, else 23.
  bool below_one = pa.m < pb.m;
  uint shift = below_one ? 24u : 23u;
  float guess = k_div_native(float(pa.m), float(pb.m), ulps) * (below_one ? 16777216.0f : 8388608.0f);
  uint q = uint(guess);
  // n - q * pb.m modulo 2^32 (n itself needs 48 bits): the remainder is
  // small, so the wrapped difference is exact as an int.
  uint n = pa.m << shift;
  int r = int(n - q * pb.m);
  // Newton: q + r / pb.m is n / pb.m exactly; its floor is one off at most.
  q = uint(int(q) + int(floor(k_div_native(float(r), float(pb.m), ulps))));
  r = int(n - q * pb.m);
  if (r < 0) {
    q = q - 1u;
    r = r + int(pb.m);
  } else if (r >= int(pb.m)) {
    q = q + 1u;
    r = r - int(pb.m);
  }
  int twice_r = 2 * r;
  int rest_vs_half = twice_r > int(pb.m) ? 1 : (twice_r == int(pb.m) ? 0 : -1);
  int field = pa.e - pb.e + (below_one ? 126 : 127);
  return uintBitsToFloat(sign | round_and_pack(q, field, rest_vs_half, r == 0));
}

// sqrt(x) correctly rounded, from scratch, for any operand: the slow path of
// k_sqrt_exact, and all of k_sqrt where K_EXACT_CHECK is off.
float k_sqrt_full(float x, uint ulps) {
  uint bits = floatBitsToUint(x);
  if ((bits & ~kSignBit) == 0u || bits == kInfBits) {
    return x;  // ±0 and +Inf are their own roots
  }
  if (bits > kInfBits) {
    return uintBitsToFloat(kQuietNanBits);  // NaN, or below zero
  }
  FloatParts p = float_parts(bits);
  // x = n * 2^(p.e - 150 - j) with n = p.m * 2^j in [2^46, 2^48) and the
  // power even: j = 23 for an odd p.e, 24 for an even one. q = floor(sqrt(n))
  // then has 24 bits.
  bool odd = (p.e & 1) != 0;
  uint j = odd ? 23u : 24u;
  float guess = k_sqrt_native(float(p.m) * (odd ? 8388608.0f : 16777216.0f), ulps);
  uint q = uint(guess);
  uint n = p.m << j;  // modulo 2^32, as in k_div_exact
  int r = int(n - q * q);
  // Newton: sqrt(n) = q + r / (2q) less a term far below one unit.
  q = uint(int(q) + int(floor(k_div_native(float(r), 2.0f * float(q), ulps))));
  r = int(n - q * q);
  if (r < 0) {
    q = q - 1u;
    r = r + int(2u * q + 1u);
  } else if (r > int(2u * q)) {
    r = r - int(2u * q + 1u);
    q = q + 1u;
  }
  // sqrt(n) >= q + 1/2 exactly when n >= q^2 + q + 1/4, i.e. r > q; a root
  // is never exactly halfway, and never denormal or infinite.
  int field = 150 + ((p.e - 150 - int(j)) >> 1);
  return uintBitsToFloat(round_and_pack(q, field, r > int(q) ? 1 : -1, r == 0));
}

// a / b, correctly rounded. The fast path checks the device's own quotient
// q: with a, b and q normal, q = mq * 2^(field_q - 150) is the rounded a / b
// exactly when the remainder R = ma * 2^k - mq * mb (k = field_a - field_b -
// field_q + 150, 22 to 24 for any q near a / b) has |2R| < mb (a quotient of
// normal floats is never halfway) and q is not a power of two. R needs 50 bits but is small, so it is
// computed modulo 2^32; a q wrong by 256 ulp or more could pass, which no
// Vulkan device is allowed. Anything else (zeros, denormals, Inf, NaN, a q
// that fails) takes k_div_full. ~30 integer operations for the usual case.
float k_div_exact(float a, float b, uint ulps) {
  float q = k_div_native(a, b, ulps);
  uint bits_a = floatBitsToUint(a);
  uint bits_b = floatBitsToUint(b);
  uint bits_q = floatBitsToUint(q);
  uint sign = (bits_a ^ bits_b) & kSignBit;
  if (is_normal_bits(bits_b)) {
    if ((bits_a & ~kSignBit) == 0u) {
      return uintBitsToFloat(sign);  // 0 / b: a signed zero
    }
    if (is_normal_bits(bits_a) && is_checkable_bits(bits_q)) {
      int k = field_of(bits_a) - field_of(bits_b) - field_of(bits_q) + 150;
      uint mb = significand_of(bits_b);
      // (The shift is masked only to stay defined when k is out of range.)
      int r = int((significand_of(bits_a) << (uint(k) & 31u)) - significand_of(bits_q) * mb);
      int half_mb = int((mb + 1u) >> 1u);  // |2R| < mb exactly when |R| < half_mb
      if (k >= 22 && k <= 24 && r > -half_mb && r < half_mb) {
        return uintBitsToFloat(sign | (bits_q & ~kSignBit));
      }
    }
  }
  return k_div_full(a, b, ulps);
}

// sqrt(x), correctly rounded. The fast path checks the device's own root q
// as k_div_exact does: for x and q normal, q is the rounded sqrt(x) exactly
// when R = mx * 2^j - mq^2 (j = field_x - 2 field_q + 150, 22 to 24) has
// -mq < R <= mq and q is not a power of two. The rest takes k_sqrt_full.
float k_sqrt_exact(float x, uint ulps) {
  float q = k_sqrt_native(x, ulps);
  uint bits_x = floatBitsToUint(x);
  uint bits_q = floatBitsToUint(q);
  if (bits_x < kSignBit && is_normal_bits(bits_x) && is_checkable_bits(bits_q)) {
    int j = field_of(bits_x) - 2 * field_of(bits_q) + 150;
    uint mq = significand_of(bits_q);
    int r = int((significand_of(bits_x) << (uint(j) & 31u)) - mq * mq);
    if (j >= 22 && j <= 24 && r > -int(mq) && r <= int(mq)) {
      return uintBitsToFloat(bits_q & ~kSignBit);
    }
  }
  return k_sqrt_full(x, ulps);
}

#endif
