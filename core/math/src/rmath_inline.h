// rtire::rmath kernels, inline, for core's own translation units (laws, runtime): the same code
// as the public rtire::rmath functions (rmath.cpp wraps these), without a call. Internal: only
// core's rooms include it, so it is always compiled with core's flags (-ffp-contract=off, no
// fast-math), which is what makes the results identical on every IEEE platform. See rmath.h.
#pragma once

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "rmath_atan_table.h"

static_assert(std::numeric_limits<double>::is_iec559, "rmath needs IEEE-754 double");
static_assert(FLT_EVAL_METHOD == 0, "rmath needs double arithmetic without excess precision");

// The kernels are small; inlining them into a law removes the call and lets the compiler keep the
// law's values in registers.
#if defined(__GNUC__)
#define RTIRE_RMATH_INLINE inline __attribute__((always_inline))
#else
#define RTIRE_RMATH_INLINE inline
#endif

namespace rtire::rmath::inl {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// (v + kRound) - kRound rounds v (|v| < 2^51) to the nearest integer, ties to even.
constexpr double kRound = 0x1.8p52;

// ln 2 = kLn2Hi + kLn2Lo; kLn2Hi has 32 significant bits, so k kLn2Hi is exact for |k| < 2^21.
constexpr double kInvLn2 = 0x1.71547652b82fep+0;
constexpr double kLn2Hi = 0x1.62e42fee00000p-1;
constexpr double kLn2Lo = 0x1.a39ef35793c76p-33;
constexpr double kHalfLn2 = 0x1.62e42fefa39efp-2;
constexpr double kExpOverflow = 0x1.62e42fefa39efp+9;  // ln(DBL_MAX) = 709.78: above, e^x = inf
constexpr double kExpUnderflow = -0x1.74910d52d3051p+9;  // -745.13: below, e^x rounds to 0
constexpr double kExpm1MinusOne = -40;  // below, e^x - 1 rounds to -1 (e^-40 = 4e-18)

// pi/2 = kPio2_1 + kPio2_2 + kPio2_3; the first two have 33 significant bits, so n kPio2_1 and
// n kPio2_2 are exact for |n| < 2^20 (|x| <= kTrigDirectMax).
constexpr double kTwoOverPi = 0x1.45f306dc9c883p-1;
constexpr double kPio2_1 = 0x1.921fb54400000p+0;
constexpr double kPio2_2 = 0x1.0b4611a600000p-34;
constexpr double kPio2_3 = 0x1.3198a2e037073p-69;
constexpr double kTrigDirectMax = 1e6;
constexpr double kTrigNoReduce = 0.78;  // < pi/4 with margin: x 2/pi rounds to n = 0 below it
constexpr double kTwoPi = 0x1.921fb54442d18p+2;
constexpr double kPio2 = 0x1.921fb54442d18p+0;
constexpr double kPio2Lo = 0x1.1a62633145c07p-54;  // pi/2 - kPio2
constexpr double kSqrt2 = 0x1.6a09e667f3bcdp+0;

inline double Pow2(int k) noexcept {  // 2^k for -1022 <= k <= 1023, exact
  const std::uint64_t bits = static_cast<std::uint64_t>(k + 1023) << 52;
  double d = 0;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

// e^r - 1 = r + r^2 P(r) for |r| <= ln2/2 (fit error 1.4e-18).
RTIRE_RMATH_INLINE double Expm1Reduced(double r) noexcept {
  double p = 0x1.1f72fc730b4ffp-29;
  p = p * r + 0x1.af4ddd84882fep-26;
  p = p * r + 0x1.27e4db67b4303p-22;
  p = p * r + 0x1.71de02375656cp-19;
  p = p * r + 0x1.a01a01a6d7808p-16;
  p = p * r + 0x1.a01a01abe62ddp-13;
  p = p * r + 0x1.6c16c16c162d6p-10;
  p = p * r + 0x1.11111111100dfp-7;
  p = p * r + 0x1.5555555555556p-5;
  p = p * r + 0x1.5555555555557p-3;
  p = p * r + 0x1.0000000000000p-1;
  return r + (r * r) * p;
}

struct Ln2Reduced {
  double r;  // x - k ln2, |r| <= ln2/2
  int k;
};

inline Ln2Reduced ReduceLn2(double x) noexcept {  // |x| <= 746
  const double k = (x * kInvLn2 + kRound) - kRound;
  return {(x - k * kLn2Hi) - k * kLn2Lo, static_cast<int>(k)};
}

// sin r = r + r^3 S(r^2), cos r = 1 - r^2/2 + r^4 C(r^2), for |r| <= pi/4.
inline double SinReduced(double r) noexcept {
  if (std::fabs(r) < 0x1p-27) return r;  // sin r rounds to r (and -0 stays -0)
  const double z = r * r;
  double p = 0x1.5e0b19f8b1451p-33;
  p = p * z - 0x1.ae600b02b6262p-26;
  p = p * z + 0x1.71de37968a100p-19;
  p = p * z - 0x1.a01a019e83aaep-13;
  p = p * z + 0x1.1111111110bb2p-7;
  p = p * z - 0x1.5555555555555p-3;
  return r + (r * z) * p;
}

inline double CosReduced(double r) noexcept {
  const double z = r * r;
  double p = -0x1.907da367a37cbp-37;
  p = p * z + 0x1.1eeb68e93b64cp-29;
  p = p * z - 0x1.27e4fa17da09ep-22;
  p = p * z + 0x1.a01a019f4eb01p-16;
  p = p * z - 0x1.6c16c16c16967p-10;
  p = p * z + 0x1.5555555555555p-5;
  return (1.0 - 0.5 * z) + (z * z) * p;
}

struct Quadrant {
  double r;       // x - n pi/2, |r| <= pi/4 (to rounding)
  unsigned n;     // n mod 4
};

inline Quadrant ReducePio2(double x) noexcept {
  // |x| < kTrigNoReduce: n is 0 and r is x, bit for bit, without the reduction's work
  // (slip angles, camber and most shape-function arguments are that small).
  if (std::fabs(x) < kTrigNoReduce) return {x, 0};
  if (!(std::fabs(x) <= kTrigDirectMax)) {
    if (!std::isfinite(x)) return {kNaN, 0};
    x = std::fmod(x, kTwoPi);  // exact operation: the same result everywhere
  }
  const double n = (x * kTwoOverPi + kRound) - kRound;
  const double r = ((x - n * kPio2_1) - n * kPio2_2) - n * kPio2_3;
  return {r, static_cast<unsigned>(static_cast<std::int64_t>(n) & 3)};
}

inline double Exp(double x) noexcept {
  if (std::isnan(x)) return x;
  if (x > kExpOverflow) return kInf;
  if (x < kExpUnderflow) return 0.0;
  const Ln2Reduced t = ReduceLn2(x);
  const double y = 1.0 + Expm1Reduced(t.r);
  if (t.k > 1023) return (y * 2.0) * Pow2(t.k - 1);
  if (t.k < -1021) return (y * Pow2(t.k + 1000)) * 0x1p-1000;  // subnormal result
  return y * Pow2(t.k);
}

RTIRE_RMATH_INLINE double Expm1(double x) noexcept {
  if (std::isnan(x)) return x;
  if (std::fabs(x) < 0x1p-54) return x;  // e^x - 1 rounds to x (and -0 stays -0)
  if (std::fabs(x) <= kHalfLn2) return Expm1Reduced(x);
  if (x < kExpm1MinusOne) return -1.0;
  if (x > 40.0) return Exp(x);  // e^x - 1 rounds to e^x
  const Ln2Reduced t = ReduceLn2(x);  // -58 <= k <= 58
  const double two_k = Pow2(t.k);
  // 2^k (1 + q) - 1 = 2^k q + (2^k - 1); 2^k - 1 is exact for |k| <= 53.
  return two_k * Expm1Reduced(t.r) + (two_k - 1.0);
}

inline double Log(double x) noexcept {
  if (std::isnan(x)) return x;
  if (x < 0) return kNaN;
  if (!(x > 0)) return -kInf;
  if (x > DBL_MAX) return x;
  int e_adjust = 0;
  if (x < DBL_MIN) {  // subnormal: scale into the normal range first
    x *= 0x1p54;
    e_adjust = -54;
  }
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  int e = static_cast<int>((bits >> 52) & 0x7ff) - 1023 + e_adjust;
  bits = (bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL;
  double m = 0;  // x = m 2^e, m in [1, 2)
  std::memcpy(&m, &bits, sizeof m);
  if (m > kSqrt2) {
    m *= 0.5;
    e += 1;
  }
  // log(1 + f) = f - (f^2/2 - s (f^2/2 + R)), s = f/(2 + f), R = 2 s^2 L(s^2) (fdlibm's form:
  // the exact f carries the leading bits).
  const double f = m - 1.0;  // exact, in [sqrt(1/2) - 1, sqrt(2) - 1]
  const double s = f / (2.0 + f);
  const double z = s * s;
  double p = 0x1.2b5900de53b32p-4;
  p = p * z + 0x1.39fe51a7c18f9p-4;
  p = p * z + 0x1.7462b51cb66b1p-4;
  p = p * z + 0x1.c71c62e3f11e6p-4;
  p = p * z + 0x1.2492492df281ap-3;
  p = p * z + 0x1.99999999952d7p-3;
  p = p * z + 0x1.5555555555558p-2;
  const double R = 2.0 * z * p;
  const double hfsq = 0.5 * f * f;
  const double log_m = f - (hfsq - s * (hfsq + R));
  const double ed = static_cast<double>(e);
  return ed * kLn2Hi + (log_m + ed * kLn2Lo);
}

// log(1 + x): u = 1 + x rounded, plus the rounding's residual c = (1 + x) - u (exact, as in
// fdlibm's log1p), so log1p x = log u + c/u to first order in c/u (|c/u| <= 2^-53).
inline double Log1p(double x) noexcept {
  if (std::isnan(x)) return x;
  if (x < -1.0) return kNaN;
  if (!(x > -1.0)) return -kInf;
  if (x > DBL_MAX) return x;
  if (std::fabs(x) < 0x1p-54) return x;  // log(1 + x) rounds to x (and -0 stays -0)
  const double u = 1.0 + x;
  // u - 1 is exact for u in [1/2, 2] (Sterbenz), u - x for x >= 1; below u = 1/2, u is exact.
  const double c = x >= 1.0 ? 1.0 - (u - x) : x - (u - 1.0);
  return Log(u) + c / u;
}

// sqrt(x^2 + y^2) without overflow or underflow of the squares: the larger magnitude is scaled
// to [2^-1, 2^1) by an exact power of two when it is outside [2^-450, 2^450]. sqrt is correctly
// rounded (IEEE-754), so the result is the same on every platform.
inline double Hypot(double x, double y) noexcept {
  double ax = std::fabs(x), ay = std::fabs(y);
  if (ax > DBL_MAX || ay > DBL_MAX) return kInf;  // inf wins over NaN, as C's hypot
  if (std::isnan(ax) || std::isnan(ay)) return kNaN;
  if (ay > ax) {
    const double t = ax;
    ax = ay;
    ay = t;
  }
  if (ax > 0x1p450) {  // scaled down into the plain case below (no recursion: a bounded stack)
    const double sx = ax * 0x1p-600, sy = ay * 0x1p-600;
    return std::sqrt(sx * sx + sy * sy) * 0x1p600;
  }
  if (ax < 0x1p-450) {
    if (!(ax > 0)) return 0.0;
    return std::sqrt((ax * 0x1p600) * (ax * 0x1p600) + (ay * 0x1p600) * (ay * 0x1p600)) * 0x1p-600;
  }
  return std::sqrt(ax * ax + ay * ay);
}

inline double Sin(double x) noexcept {
  const Quadrant q = ReducePio2(x);
  switch (q.n) {
    case 0: return SinReduced(q.r);
    case 1: return CosReduced(q.r);
    case 2: return -SinReduced(q.r);
    default: return -CosReduced(q.r);
  }
}

inline double Cos(double x) noexcept {
  const Quadrant q = ReducePio2(x);
  switch (q.n) {
    case 0: return CosReduced(q.r);
    case 1: return -SinReduced(q.r);
    case 2: return -CosReduced(q.r);
    default: return SinReduced(q.r);
  }
}

inline void SinCos(double x, double& sin_x, double& cos_x) noexcept {
  const Quadrant q = ReducePio2(x);
  const double s = SinReduced(q.r);
  const double c = CosReduced(q.r);
  switch (q.n) {
    case 0: sin_x = s; cos_x = c; break;
    case 1: sin_x = c; cos_x = -s; break;
    case 2: sin_x = -s; cos_x = -c; break;
    default: sin_x = -c; cos_x = s; break;
  }
}

// tan r = r P(z)/Q(z), z = r^2, |r| <= pi/4: the [4/4] Pade approximant of tan(r)/r in z
// (tools/rmath_coefficients.py; with these rounded coefficients its error is 1.4e-17, 0.13 ulp).
// Half the work of sin r / cos r.
inline double Tan(double x) noexcept {
  const Quadrant q = ReducePio2(x);
  const double r = q.r;
  const double z = r * r;
  double p = 0x1.f28db670be53bp-26;
  p = p * z - 0x1.e20001e20001ep-16;
  p = p * z + 0x1.0101010101010p-8;
  p = p * z - 0x1.1919191919192p-3;
  p = p * z + 1.0;
  double d = 0x1.5e8ba44745d2dp-20;
  d = d * z - 0x1.a5c001a5c001ap-12;
  d = d * z + 0x1.c1c1c1c1c1c1cp-6;
  d = d * z - 0x1.e1e1e1e1e1e1ep-2;
  d = d * z + 1.0;
  const double rp = r * p;  // r P(z): tan r = rp/d; odd quadrants tan(r + pi/2) = -d/rp
  return (q.n & 1u) != 0 ? -d / rp : rp / d;
}

// atan u = u + u^3 A(u^2) for |u| <= 1/33 (fit error 4.6e-19 relative).
RTIRE_RMATH_INLINE double AtanReduced(double u) noexcept {
  const double z = u * u;
  double p = 0x1.c66d8b7817cfep-4;
  p = p * z - 0x1.24923c4c1f87dp-3;
  p = p * z + 0x1.99999998feff1p-3;
  p = p * z - 0x1.555555555554cp-2;
  return u + (u * z) * p;
}

// The bucket key of |x|: its biased exponent and first three mantissa bits (IEEE binary64 layout).
constexpr std::uint64_t kAtanKeyOf2m5 = (1023u - 5u) << 3;    // key of 2^-5, the first bucket
constexpr std::uint64_t kAtanKeyOf2m27 = (1023u - 27u) << 3;  // below 2^-27: atan x rounds to x
constexpr std::uint64_t kAtanBuckets = 120;                   // up to 2^10 (rmath_atan_table.h)

// atan x = atan c + atan u, u = (x - c)/(1 + x c), with c the centre of x's bucket (signed, so no
// sign juggling: both terms are odd in x, exactly). x - c is exact (c/2 <= x <= 2c, Sterbenz).
// The bucket comes from x's bits, not from a division or a rounding; within 0.78 ulp
// (tests/math).
inline double Atan(double x) noexcept {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  const std::uint64_t key = (bits >> 49) & 0x3fffu;
  const std::uint64_t bucket = key - kAtanKeyOf2m5;  // wraps to a huge value below 2^-5
  if (bucket < kAtanBuckets) {
    const AtanPoint& pt = kAtanPoints[2u * bucket + (bits >> 63)];
    return pt.atan_c + (AtanReduced((x - pt.c) / (1.0 + x * pt.c)) + pt.atan_c_lo);
  }
  if (key < kAtanKeyOf2m5) return key < kAtanKeyOf2m27 ? x : AtanReduced(x);  // keeps -0
  if (std::isnan(x)) return x;
  // |x| >= 2^10: atan |x| = pi/2 - atan(1/|x|), 1/|x| <= 2^-10.
  return std::copysign((kPio2 - AtanReduced(1.0 / std::fabs(x))) + kPio2Lo, x);
}

inline double PowPos(double x, double y) noexcept {
  if (x > 0) return Exp(y * Log(x));
  if (std::isnan(x) || std::isnan(y) || x < 0) return kNaN;
  // x == 0 (either sign)
  if (y > 0) return 0.0;
  if (y < 0) return kInf;
  return 1.0;
}

// The float build's kernels (RTIRE_REAL=float), evaluated in float: a single-precision FPU
// (Cortex-M4F) runs them in hardware, where the double kernels above would be software double.
// The same method at float precision: Cody-Waite reduction (pi/2 in three parts of 16, 16 and 24
// bits, ln 2 in two), Chebyshev fits and a [2/2] Pade approximant of tan (tools/rmath_coefficients.py
// --float), atan reduced by the octant identities instead of a table. Plain IEEE single arithmetic,
// so the same bits on every IEEE-754 platform. Accuracy: rmath.h.
namespace f32 {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kRound = 0x1.8p23f;            // (v + kRound) - kRound rounds |v| < 2^22 to an integer
constexpr float kInvLn2 = 0x1.715476p+0f;
constexpr float kLn2Hi = 0x1.62e4p-1f;         // 16 significant bits: k kLn2Hi exact for |k| < 2^8
constexpr float kLn2Lo = 0x1.7f7d1cp-20f;
constexpr float kHalfLn2 = 0x1.62e430p-2f;
constexpr float kExpOverflow = 0x1.62e42ep+6f;    // the largest float below ln(FLT_MAX) = 88.72
constexpr float kExpUnderflow = -0x1.9fe368p+6f;  // -103.97 = ln(2^-150): below, e^x rounds to 0
constexpr float kExpm1MinusOne = -17.5f;          // below, e^x < 2^-25 and e^x - 1 rounds to -1
constexpr float kExpm1ViaExp = 16.5f;             // above, Exp(x) - 1 (e^x > 2^23: one rounding at most)
constexpr float kTwoOverPi = 0x1.45f306p-1f;
constexpr float kPio2_1 = 0x1.921ep+0f;        // 16 significant bits: n kPio2_1 exact for |n| < 2^8
constexpr float kPio2_2 = 0x1.b544p-16f;       // 16 significant bits
constexpr float kPio2_3 = 0x1.0b4612p-34f;     // pi/2 - kPio2_1 - kPio2_2, rounded (residual 1e-18)
constexpr float kTrigDirectMax = 256;          // above, the double kernel (below, |n| <= 163 < 2^8)
constexpr float kTrigNoReduce = 0.78f;         // < pi/4: no reduction
constexpr float kPio2 = 0x1.921fb6p+0f;        // pi/2 = kPio2 + kPio2Lo
constexpr float kPio2Lo = -0x1.777a5cp-25f;
constexpr float kPio4 = 0x1.921fb6p-1f;        // pi/4 = kPio4 + kPio4Lo
constexpr float kPio4Lo = -0x1.777a5cp-26f;
constexpr float kTan3Pio8 = 0x1.3504f4p+1f;    // tan(3 pi/8) = 1 + sqrt 2
constexpr float kAtanMid = 0.5f;               // |x| in (kAtanMid, kTan3Pio8]: atan |x| = pi/4 + atan u
constexpr float kSqrt2 = 0x1.6a09e6p+0f;

inline float Pow2(int k) noexcept {  // 2^k for -126 <= k <= 127, exact
  const std::uint32_t bits = static_cast<std::uint32_t>(k + 127) << 23;
  float f = 0;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// e^r - 1 = r + r^2 P(r) for |r| <= ln2/2 (effect of the fit on the result 1.4e-9 relative).
RTIRE_RMATH_INLINE float Expm1Reduced(float r) noexcept {
  float p = 0x1.a124e4p-13f;
  p = p * r + 0x1.6d4316p-10f;
  p = p * r + 0x1.1110e0p-7f;
  p = p * r + 0x1.5554eap-5f;
  p = p * r + 0x1.555556p-3f;
  p = p * r + 0x1.0p-1f;
  return r + (r * r) * p;
}

struct Ln2Reduced {
  float r;  // x - k ln2, |r| <= ln2/2
  int k;
};

inline Ln2Reduced ReduceLn2(float x) noexcept {  // |x| <= 104
  const float k = (x * kInvLn2 + kRound) - kRound;
  return {(x - k * kLn2Hi) - k * kLn2Lo, static_cast<int>(k)};
}

// sin r = r + r^3 S(r^2), cos r = 1 - r^2/2 + r^4 C(r^2), for |r| <= pi/4 (fit effects 3.1e-9 and
// 1.4e-9).
inline float SinReduced(float r) noexcept {
  if (std::fabs(r) < 0x1p-12f) return r;  // sin r rounds to r (and -0 stays -0)
  const float z = r * r;
  float p = 0x1.6dbe08p-19f;
  p = p * z - 0x1.a013a8p-13f;
  p = p * z + 0x1.11110ep-7f;
  p = p * z - 0x1.555556p-3f;
  return r + (r * z) * p;
}

inline float CosReduced(float r) noexcept {
  const float z = r * r;
  float p = 0x1.9bd89cp-16f;
  p = p * z - 0x1.6c12d2p-10f;
  p = p * z + 0x1.555554p-5f;
  return (1.0f - 0.5f * z) + (z * z) * p;
}

struct Quadrant {
  float r;     // x - n pi/2, |r| <= pi/4 (to rounding)
  unsigned n;  // n mod 4
};

inline Quadrant ReducePio2(float x) noexcept {  // |x| <= kTrigDirectMax
  if (std::fabs(x) < kTrigNoReduce) return {x, 0};
  const float n = (x * kTwoOverPi + kRound) - kRound;
  const float r = ((x - n * kPio2_1) - n * kPio2_2) - n * kPio2_3;
  return {r, static_cast<unsigned>(static_cast<std::int32_t>(n) & 3)};
}

// tan r = r P(z)/Q(z), z = r^2, |r| <= pi/4: the [2/2] Pade approximant of tan(r)/r in z (error of
// the rounded coefficients 1.2e-8).
inline float TanReduced(const Quadrant& q) noexcept {
  const float z = q.r * q.r;
  float p = 0x1.1566acp-10f;
  p = p * z - 0x1.c71c72p-4f;
  p = p * z + 1.0f;
  float d = 0x1.041042p-6f;
  d = d * z - 0x1.c71c72p-2f;
  d = d * z + 1.0f;
  const float rp = q.r * p;
  return (q.n & 1u) != 0 ? -d / rp : rp / d;
}

// atan u = u + u^3 A(u^2) for |u| <= 1/2 (fit effect 4.6e-9 relative).
RTIRE_RMATH_INLINE float AtanReduced(float u) noexcept {
  const float z = u * u;
  float p = 0x1.5a2626p-5f;
  p = p * z - 0x1.515226p-4f;
  p = p * z + 0x1.c2d73cp-4f;
  p = p * z - 0x1.247346p-3f;
  p = p * z + 0x1.9998f2p-3f;
  p = p * z - 0x1.555556p-2f;
  return u + (u * z) * p;
}

}  // namespace f32

inline float Exp(float x) noexcept {
  if (std::isnan(x)) return x;
  if (x > f32::kExpOverflow) return f32::kInf;
  if (x < f32::kExpUnderflow) return 0.0f;
  const f32::Ln2Reduced t = f32::ReduceLn2(x);  // -150 <= k <= 128
  const float y = 1.0f + f32::Expm1Reduced(t.r);
  if (t.k > 127) return (y * 2.0f) * f32::Pow2(t.k - 1);
  if (t.k < -125) return (y * f32::Pow2(t.k + 100)) * 0x1p-100f;  // subnormal result
  return y * f32::Pow2(t.k);
}

RTIRE_RMATH_INLINE float Expm1(float x) noexcept {
  if (std::isnan(x)) return x;
  if (std::fabs(x) < 0x1p-25f) return x;  // e^x - 1 rounds to x (and -0 stays -0)
  if (std::fabs(x) <= f32::kHalfLn2) return f32::Expm1Reduced(x);
  if (x < f32::kExpm1MinusOne) return -1.0f;
  if (x > f32::kExpm1ViaExp) return Exp(x) - 1.0f;
  const f32::Ln2Reduced t = f32::ReduceLn2(x);  // -25 <= k <= 24
  const float two_k = f32::Pow2(t.k);
  // 2^k (1 + q) - 1 = 2^k q + (2^k - 1); 2^k - 1 is exact for -24 <= k <= 24.
  return two_k * f32::Expm1Reduced(t.r) + (two_k - 1.0f);
}

inline float Log(float x) noexcept {
  if (std::isnan(x)) return x;
  if (x < 0) return f32::kNaN;
  if (!(x > 0)) return -f32::kInf;
  if (x > FLT_MAX) return x;
  int e_adjust = 0;
  if (x < FLT_MIN) {  // subnormal: scale into the normal range first
    x *= 0x1p25f;
    e_adjust = -25;
  }
  std::uint32_t bits = 0;
  std::memcpy(&bits, &x, sizeof bits);
  int e = static_cast<int>((bits >> 23) & 0xffu) - 127 + e_adjust;
  bits = (bits & 0x007fffffu) | 0x3f800000u;
  float m = 0;  // x = m 2^e, m in [1, 2)
  std::memcpy(&m, &bits, sizeof m);
  if (m > f32::kSqrt2) {
    m *= 0.5f;
    e += 1;
  }
  // log(1 + f) = f - (f^2/2 - s (f^2/2 + R)), s = f/(2 + f), R = 2 s^2 L(s^2), as the double Log.
  const float f = m - 1.0f;
  const float s = f / (2.0f + f);
  const float z = s * s;
  float p = 0x1.2ee656p-3f;
  p = p * z + 0x1.997c2ep-3f;
  p = p * z + 0x1.55555cp-2f;
  const float R = 2.0f * z * p;
  const float hfsq = 0.5f * f * f;
  const float log_m = f - (hfsq - s * (hfsq + R));
  const float ef = static_cast<float>(e);
  return ef * f32::kLn2Hi + (log_m + ef * f32::kLn2Lo);
}

// log(1 + x) = log u + c/u, u = 1 + x rounded, c its rounding residual (as the double Log1p).
inline float Log1p(float x) noexcept {
  if (std::isnan(x)) return x;
  if (x < -1.0f) return f32::kNaN;
  if (!(x > -1.0f)) return -f32::kInf;
  if (x > FLT_MAX) return x;
  if (std::fabs(x) < 0x1p-25f) return x;  // log(1 + x) rounds to x (and -0 stays -0)
  const float u = 1.0f + x;
  const float c = x >= 1.0f ? 1.0f - (u - x) : x - (u - 1.0f);
  return Log(u) + c / u;
}

// sqrt(x^2 + y^2) without overflow or underflow of the squares (float squares overflow above
// 2^64): the larger magnitude is scaled by an exact power of two outside [2^-50, 2^50].
inline float Hypot(float x, float y) noexcept {
  float ax = std::fabs(x), ay = std::fabs(y);
  if (ax > FLT_MAX || ay > FLT_MAX) return f32::kInf;  // inf wins over NaN, as C's hypot
  if (std::isnan(ax) || std::isnan(ay)) return f32::kNaN;
  if (ay > ax) {
    const float t = ax;
    ax = ay;
    ay = t;
  }
  if (ax > 0x1p50f) {
    const float sx = ax * 0x1p-70f, sy = ay * 0x1p-70f;
    return std::sqrt(sx * sx + sy * sy) * 0x1p70f;
  }
  if (ax < 0x1p-50f) {
    if (!(ax > 0)) return 0.0f;
    const float sx = ax * 0x1p70f, sy = ay * 0x1p70f;
    return std::sqrt(sx * sx + sy * sy) * 0x1p-70f;
  }
  return std::sqrt(ax * ax + ay * ay);
}

inline float Sin(float x) noexcept {
  if (!(std::fabs(x) <= f32::kTrigDirectMax)) return static_cast<float>(Sin(static_cast<double>(x)));
  const f32::Quadrant q = f32::ReducePio2(x);
  switch (q.n) {
    case 0: return f32::SinReduced(q.r);
    case 1: return f32::CosReduced(q.r);
    case 2: return -f32::SinReduced(q.r);
    default: return -f32::CosReduced(q.r);
  }
}

inline float Cos(float x) noexcept {
  if (!(std::fabs(x) <= f32::kTrigDirectMax)) return static_cast<float>(Cos(static_cast<double>(x)));
  const f32::Quadrant q = f32::ReducePio2(x);
  switch (q.n) {
    case 0: return f32::CosReduced(q.r);
    case 1: return -f32::SinReduced(q.r);
    case 2: return -f32::CosReduced(q.r);
    default: return f32::SinReduced(q.r);
  }
}

inline void SinCos(float x, float& sin_x, float& cos_x) noexcept {
  if (!(std::fabs(x) <= f32::kTrigDirectMax)) {
    double s = 0, c = 0;
    SinCos(static_cast<double>(x), s, c);
    sin_x = static_cast<float>(s);
    cos_x = static_cast<float>(c);
    return;
  }
  const f32::Quadrant q = f32::ReducePio2(x);
  const float s = f32::SinReduced(q.r);
  const float c = f32::CosReduced(q.r);
  switch (q.n) {
    case 0: sin_x = s; cos_x = c; break;
    case 1: sin_x = c; cos_x = -s; break;
    case 2: sin_x = -s; cos_x = -c; break;
    default: sin_x = -c; cos_x = s; break;
  }
}

inline float Tan(float x) noexcept {
  if (!(std::fabs(x) <= f32::kTrigDirectMax)) return static_cast<float>(Tan(static_cast<double>(x)));
  return f32::TanReduced(f32::ReducePio2(x));
}

// atan |x| = atan |x| (|x| <= 1/2), pi/4 + atan((|x| - 1)/(|x| + 1)) (up to tan 3pi/8; |x| - 1 is
// exact there), pi/2 - atan(1/|x|) (beyond), each reduced argument within 1/2; the sign last.
inline float Atan(float x) noexcept {
  const float ax = std::fabs(x);
  float base = 0, base_lo = 0, u = ax;
  if (ax > f32::kTan3Pio8) {
    base = f32::kPio2;
    base_lo = f32::kPio2Lo;
    u = -1.0f / ax;
  } else if (ax > f32::kAtanMid) {
    base = f32::kPio4;
    base_lo = f32::kPio4Lo;
    u = (ax - 1.0f) / (ax + 1.0f);
  }
  return std::copysign(base + (f32::AtanReduced(u) + base_lo), x);  // NaN stays NaN
}

inline float PowPos(float x, float y) noexcept {
  if (x > 0) return Exp(y * Log(x));
  if (std::isnan(x) || std::isnan(y) || x < 0) return f32::kNaN;
  if (y > 0) return 0.0f;  // x == 0 (either sign)
  if (y < 0) return f32::kInf;
  return 1.0f;
}

}  // namespace rtire::rmath::inl
