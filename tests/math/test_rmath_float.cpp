// rtire::rmath's float kernels (the float build's, rmath.h) against long double libm over dense
// grids, special values, exact symmetries, and a checksum of the bits that every IEEE platform
// must reproduce. Built in every preset: the kernels are plain float arithmetic whatever Real is.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "rtire/rmath.h"

namespace {

namespace rm = rtire::rmath;

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// The bounds rmath.h states, in float ulp.
constexpr double kMaxUlp = 2.0;        // exp, expm1, log, log1p, atan
constexpr double kMaxUlpSinCos = 2.5;  // sin, cos (|x| <= 256)
constexpr double kMaxUlpTan = 4.0;     // tan (|x| <= 256)
constexpr double kMaxUlpHypot = 1.25;

// Error of `got` in units of the last place of the float nearest to `ref` (subnormal spacing
// below FLT_MIN).
double UlpError(float got, long double ref) {
  const double r = static_cast<double>(ref);
  const int e = std::max(std::ilogb(std::fabs(r) > 0 ? r : 1.0), std::numeric_limits<float>::min_exponent - 1);
  const long double ulp = std::ldexp(1.0L, e - 23);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - ref) / ulp);
}

// n floats from a to b, evenly spaced (each rounded to float), deterministic.
std::vector<float> Grid(double a, double b, int n) {
  std::vector<float> v;
  v.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v.push_back(static_cast<float>(a + (b - a) * (static_cast<double>(i) / (n - 1))));
  return v;
}

template <class F, class R>
double MaxUlp(const std::vector<float>& xs, F f, R ref, float* worst_x) {
  double worst = 0;
  for (const float x : xs) {
    const double e = UlpError(f(x), ref(static_cast<long double>(x)));
    if (e > worst) {
      worst = e;
      *worst_x = x;
    }
  }
  return worst;
}

struct Case {
  const char* name;
  float (*f)(float);
  long double (*ref)(long double);
  double lo, hi, bound;
};

float FSin(float x) { return rm::Sin(x); }
float FCos(float x) { return rm::Cos(x); }
float FTan(float x) { return rm::Tan(x); }
float FAtan(float x) { return rm::Atan(x); }
float FExp(float x) { return rm::Exp(x); }
float FExpm1(float x) { return rm::Expm1(x); }
float FLog(float x) { return rm::Log(x); }
float FLog1p(float x) { return rm::Log1p(x); }
long double LSin(long double x) { return std::sin(x); }
long double LCos(long double x) { return std::cos(x); }
long double LTan(long double x) { return std::tan(x); }
long double LAtan(long double x) { return std::atan(x); }
long double LExp(long double x) { return std::exp(x); }
long double LExpm1(long double x) { return std::expm1(x); }
long double LLog(long double x) { return std::log(x); }
long double LLog1p(long double x) { return std::log1p(x); }

TEST(RmathFloat, EachKernelWithinItsUlpBound) {
  // GIVEN each float kernel on its range, and near 0 where the reduction is skipped
  const Case cases[] = {
      {"sin", FSin, LSin, -256, 256, kMaxUlpSinCos}, {"sin", FSin, LSin, -4, 4, kMaxUlpSinCos},
      {"cos", FCos, LCos, -256, 256, kMaxUlpSinCos}, {"cos", FCos, LCos, -4, 4, kMaxUlpSinCos},
      {"tan", FTan, LTan, -256, 256, kMaxUlpTan},    {"tan", FTan, LTan, -1.5, 1.5, kMaxUlpTan},
      {"atan", FAtan, LAtan, -4, 4, kMaxUlp},        {"atan", FAtan, LAtan, -1e5, 1e5, kMaxUlp},
      {"exp", FExp, LExp, -103, 88.7, kMaxUlp},      {"exp", FExp, LExp, -1, 1, kMaxUlp},
      {"expm1", FExpm1, LExpm1, -20, 20, kMaxUlp},   {"expm1", FExpm1, LExpm1, -1e-3, 1e-3, kMaxUlp},
      {"log", FLog, LLog, 1e-6, 1e3, kMaxUlp},       {"log", FLog, LLog, 0.5, 2, kMaxUlp},
      {"log1p", FLog1p, LLog1p, -0.99, 10, kMaxUlp}, {"log1p", FLog1p, LLog1p, -1e-3, 1e-3, kMaxUlp},
  };
  for (const Case& c : cases) {
    // WHEN it is compared with long double libm on 200,001 points
    float wx = 0;
    const double worst = MaxUlp(Grid(c.lo, c.hi, 200001), c.f, c.ref, &wx);
    // THEN within the bound rmath.h states
    EXPECT_LE(worst, c.bound) << c.name << " on [" << c.lo << ", " << c.hi << "] at x = " << wx;
  }
  // subnormal inputs and results
  float wx = 0;
  EXPECT_LE(MaxUlp(Grid(-103.9, -87.3, 20001), FExp, LExp, &wx), kMaxUlp) << "exp at " << wx;
  EXPECT_LE(MaxUlp(Grid(1e-44, 1e-38, 20001), FLog, LLog, &wx), kMaxUlp) << "log at " << wx;
}

TEST(RmathFloat, HypotWithinOneAndAQuarterUlpWithoutOverflowOrUnderflow) {
  double worst = 0;
  for (const float x : Grid(-50, 50, 2001)) {
    for (const float s : {1e-30f, 1.0f, 1e30f}) {
      const float a = x * s, b = (0.37f * x + 1.1f) * s;
      const long double ref = std::hypot(static_cast<long double>(a), static_cast<long double>(b));
      worst = std::max(worst, UlpError(rm::Hypot(a, b), ref));
    }
  }
  EXPECT_LE(worst, kMaxUlpHypot);
  EXPECT_EQ(rm::Hypot(3e30f, 4e30f), 5e30f);  // squares beyond FLT_MAX: scaled
  EXPECT_EQ(rm::Hypot(kInf, kNaN), kInf);
  EXPECT_TRUE(std::isnan(rm::Hypot(kNaN, 1.0f)));
}

TEST(RmathFloat, SpecialValuesAsTheDoubleKernels) {
  EXPECT_TRUE(std::isnan(rm::Exp(kNaN)));
  EXPECT_EQ(rm::Exp(kInf), kInf);
  EXPECT_EQ(rm::Exp(-kInf), 0.0f);
  EXPECT_EQ(rm::Exp(89.0f), kInf);
  EXPECT_EQ(rm::Exp(-104.0f), 0.0f);
  EXPECT_EQ(rm::Exp(0.0f), 1.0f);
  EXPECT_TRUE(std::signbit(rm::Expm1(-0.0f)));
  EXPECT_EQ(rm::Expm1(-kInf), -1.0f);
  EXPECT_EQ(rm::Expm1(kInf), kInf);
  EXPECT_EQ(rm::Log(1.0f), 0.0f);
  EXPECT_EQ(rm::Log(0.0f), -kInf);
  EXPECT_TRUE(std::isnan(rm::Log(-1.0f)));
  EXPECT_EQ(rm::Log(kInf), kInf);
  EXPECT_TRUE(std::signbit(rm::Log1p(-0.0f)));
  EXPECT_EQ(rm::Log1p(-1.0f), -kInf);
  EXPECT_TRUE(std::isnan(rm::Log1p(-1.5f)));
  EXPECT_TRUE(std::isnan(rm::Sin(kInf)));
  EXPECT_TRUE(std::isnan(rm::Cos(-kInf)));
  EXPECT_TRUE(std::isnan(rm::Tan(kNaN)));
  EXPECT_TRUE(std::signbit(rm::Sin(-0.0f)));
  EXPECT_TRUE(std::signbit(rm::Tan(-0.0f)));
  EXPECT_EQ(rm::Cos(0.0f), 1.0f);
  EXPECT_EQ(rm::Atan(kInf), static_cast<float>(std::atan(1.0L) * 2));
  EXPECT_EQ(rm::Atan(-kInf), -static_cast<float>(std::atan(1.0L) * 2));
  EXPECT_TRUE(std::signbit(rm::Atan(-0.0f)));
  EXPECT_TRUE(std::isnan(rm::Atan(kNaN)));
  EXPECT_EQ(rm::PowPos(2.0f, 10.0f), 1024.0f);
  EXPECT_EQ(rm::PowPos(0.0f, -2.0f), kInf);
  EXPECT_TRUE(std::isnan(rm::PowPos(-1.0f, 0.5f)));
  // beyond 256 rad: the double kernels' results, rounded once
  for (const float x : {300.0f, -1e7f, 3e30f}) {
    EXPECT_EQ(rm::Sin(x), static_cast<float>(rm::Sin(static_cast<double>(x)))) << x;
    EXPECT_EQ(rm::Cos(x), static_cast<float>(rm::Cos(static_cast<double>(x)))) << x;
    EXPECT_EQ(rm::Tan(x), static_cast<float>(rm::Tan(static_cast<double>(x)))) << x;
  }
}

TEST(RmathFloat, SymmetriesHoldExactlyAndSinCosIsSinAndCos) {
  for (const float x : Grid(0, 300, 60001)) {
    EXPECT_EQ(rm::Sin(-x), -rm::Sin(x)) << x;
    EXPECT_EQ(rm::Cos(-x), rm::Cos(x)) << x;
    EXPECT_EQ(rm::Tan(-x), -rm::Tan(x)) << x;
    EXPECT_EQ(rm::Atan(-x), -rm::Atan(x)) << x;
    float s = 0, c = 0;
    rm::SinCos(x, s, c);
    EXPECT_EQ(s, rm::Sin(x)) << x;
    EXPECT_EQ(c, rm::Cos(x)) << x;
  }
  // monotone on a dense grid, across the atan and expm1 branch seams
  float prev_a = -2, prev_e = -2;
  for (const float x : Grid(-20, 20, 400001)) {
    EXPECT_GE(rm::Atan(x), prev_a) << x;
    EXPECT_GE(rm::Expm1(x), prev_e) << x;
    prev_a = rm::Atan(x);
    prev_e = rm::Expm1(x);
  }
}

// FNV-1a over the bits of every result on a fixed grid. The constant was produced by the x86-64
// gcc build; clang, the aarch64 build (qemu) and the sanitizer build must give the same bits.
TEST(RmathFloat, BitsAreTheSameOnEveryPlatform) {
  std::uint64_t h = 1469598103934665603ULL;
  const auto mix = [&h](float v) {
    std::uint32_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    for (int i = 0; i < 4; ++i) {
      h ^= (b >> (8 * i)) & 0xffu;
      h *= 1099511628211ULL;
    }
  };
  for (const float x : Grid(-12, 12, 20001)) {
    mix(rm::Sin(x));
    mix(rm::Cos(x));
    mix(rm::Tan(x));
    mix(rm::Atan(x * 30));
    mix(rm::Expm1(x));
    mix(rm::Exp(x * 8));
    mix(rm::Log(std::fabs(x) + 1e-3f));
    mix(rm::Log1p(std::fabs(x) * 0.083f - 0.999f));
    mix(rm::Hypot(x, 0.7f * x - 1.3f));
    mix(rm::PowPos(std::fabs(x) + 0.5f, 0.7f));
  }
  EXPECT_EQ(h, 0xc34367bd7a4b7be6ULL) << std::hex << "checksum 0x" << h;
}

}  // namespace
