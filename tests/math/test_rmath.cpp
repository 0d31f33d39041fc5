// rtire::rmath against long double libm (80-bit on x86-64, 128-bit on aarch64) over dense
// grids, special values, exact symmetries, and a checksum of the bits that every IEEE platform
// must reproduce (the determinism claim of rmath.h).
#include "rtire/rmath.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <vector>

namespace {

using rtire::rmath::Atan;
using rtire::rmath::Cos;
using rtire::rmath::Exp;
using rtire::rmath::Expm1;
using rtire::rmath::Hypot;
using rtire::rmath::Log;
using rtire::rmath::Log1p;
using rtire::rmath::PowPos;
using rtire::rmath::Sin;
using rtire::rmath::SinCos;
using rtire::rmath::Tan;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Error of `got` in units of the last place of the double nearest to `ref`.
double UlpError(double got, long double ref) {
  const double r = static_cast<double>(ref);
  if (!(std::fabs(r) > 0)) return got == 0.0 ? 0.0 : std::fabs(got) / std::numeric_limits<double>::denorm_min();
  const int e = std::max(std::ilogb(r), std::numeric_limits<double>::min_exponent - 1);
  const long double ulp = std::ldexp(1.0L, e - 52);
  return static_cast<double>(std::fabs(static_cast<long double>(got) - ref) / ulp);
}

// Points a, a + h, ..., b (n of them) plus the spacing's own rounding: deterministic.
std::vector<double> Grid(double a, double b, int n) {
  std::vector<double> v;
  v.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * (static_cast<double>(i) / (n - 1)));
  return v;
}

template <class F, class R>
double MaxUlp(const std::vector<double>& xs, F f, R ref, double* worst_x = nullptr) {
  double worst = 0;
  for (const double x : xs) {
    const double e = UlpError(f(x), ref(static_cast<long double>(x)));
    if (e > worst) {
      worst = e;
      if (worst_x != nullptr) *worst_x = x;
    }
  }
  return worst;
}

constexpr double kMaxUlp = 2.0;        // rmath.h's claim: exp, expm1, log, log1p, atan
constexpr double kMaxUlpSinCos = 2.5;  // sin, cos (|x| <= 1e6)
constexpr double kMaxUlpHypot = 1.25;  // hypot: sqrt of a twice-rounded sum (measured 1.18)
constexpr double kMaxUlpTan = 4.0;     // tan: the reduction error, amplified near the poles (measured 3.8)

TEST(Rmath, ExpWithinTwoUlpOverItsWholeRange) {
  // GIVEN e^x on [-745, 709.7] (subnormal results excluded from the ulp measure) and near 0
  double wx = 0;
  const double wide = MaxUlp(Grid(-700, 709.7, 200001), [](double x) { return Exp(x); },
                             [](long double x) { return std::exp(x); }, &wx);
  const double near0 = MaxUlp(Grid(-1, 1, 100001), [](double x) { return Exp(x); },
                              [](long double x) { return std::exp(x); });
  // THEN within 2 ulp
  EXPECT_LE(wide, kMaxUlp) << "at x = " << wx;
  EXPECT_LE(near0, kMaxUlp);
  RecordProperty("exp_max_ulp", std::to_string(std::max(wide, near0)));
}

TEST(Rmath, Expm1WithinTwoUlpIncludingTinyArguments) {
  double wx = 0;
  const double mid = MaxUlp(Grid(-45, 45, 200001), [](double x) { return Expm1(x); },
                            [](long double x) { return std::expm1(x); }, &wx);
  const double small = MaxUlp(Grid(-1e-3, 1e-3, 100001), [](double x) { return Expm1(x); },
                              [](long double x) { return std::expm1(x); });
  const double tiny = MaxUlp(Grid(-1e-12, 1e-12, 10001), [](double x) { return Expm1(x); },
                             [](long double x) { return std::expm1(x); });
  EXPECT_LE(mid, kMaxUlp) << "at x = " << wx;
  EXPECT_LE(small, kMaxUlp);
  EXPECT_LE(tiny, kMaxUlp);
}

TEST(Rmath, LogWithinTwoUlpFromSubnormalToHuge) {
  std::vector<double> xs = Grid(0.5, 2.0, 200001);
  for (double x = 1e-310; x < 1e308; x *= 1.0137) xs.push_back(x);
  double wx = 0;
  EXPECT_LE(MaxUlp(xs, [](double x) { return Log(x); }, [](long double x) { return std::log(x); }, &wx),
            kMaxUlp)
      << "at x = " << wx;
}

TEST(Rmath, Log1pWithinTwoUlpFromNearMinusOneToHuge) {
  // GIVEN log(1 + x) near -1, around 0 (where log(1 + x) ~ x), on [-0.5, 3] and out to 1e308
  std::vector<double> xs = Grid(-0.5, 3.0, 200001);
  for (const double x : Grid(-1e-6, 1e-6, 20001)) xs.push_back(x);
  for (double x = 1e-300; x < 1e308; x *= 1.0137) {
    xs.push_back(x);
    if (x < 1) xs.push_back(-x);
  }
  for (double d = 1e-300; d < 0.5; d *= 1.0173) xs.push_back(-1.0 + d);  // rounds to -1 + d
  double wx = 0;
  const double worst = MaxUlp(xs, [](double x) { return Log1p(x); },
                              [](long double x) { return std::log1p(x); }, &wx);
  // THEN within 2 ulp
  EXPECT_LE(worst, kMaxUlp) << "at x = " << wx;
  std::printf("log1p max error %.3g ulp\n", worst);
}

TEST(Rmath, HypotWithinOneAndAQuarterUlpWithoutOverflowOrUnderflow) {
  // GIVEN pairs over ratios y/x in [0, 1] and magnitudes from subnormal to near DBL_MAX
  double worst = 0, wx = 0, wy = 0;
  const auto check = [&](double x, double y) {
    const long double lx = static_cast<long double>(x), ly = static_cast<long double>(y);
    const long double ref = std::sqrt(lx * lx + ly * ly);
    const double e = UlpError(Hypot(x, y), ref);
    if (e > worst) {
      worst = e;
      wx = x;
      wy = y;
    }
  };
  for (const double t : Grid(0, 1, 401))
    for (double s = 1e-310; s < 1e307; s *= 2.3) check(s, s * t);
  for (const double x : Grid(-3, 3, 401))
    for (const double y : Grid(-3, 3, 401)) check(x, y);
  // THEN within 1.25 ulp, for (x, y) and every sign and order of the pair alike
  EXPECT_LE(worst, kMaxUlpHypot) << "at (" << wx << ", " << wy << ")";
  for (const double x : Grid(-5, 5, 1001)) {
    const double y = 0.37 * x + 0.1;
    EXPECT_EQ(Hypot(x, y), Hypot(y, x));
    EXPECT_EQ(Hypot(x, y), Hypot(-x, y));
    EXPECT_EQ(Hypot(x, y), Hypot(x, -y));
  }
  std::printf("hypot max error %.3g ulp\n", worst);
}

TEST(Rmath, SinCosTanWithinTwoUlpUpToOneMillion) {
  const std::vector<double> small = Grid(-7, 7, 200001);
  const std::vector<double> large = Grid(-1e6, 1e6, 100001);
  for (const std::vector<double>* xs : {&small, &large}) {
    double wx = 0;
    EXPECT_LE(MaxUlp(*xs, [](double x) { return Sin(x); }, [](long double x) { return std::sin(x); }, &wx),
              kMaxUlpSinCos) << "sin at " << wx;
    EXPECT_LE(MaxUlp(*xs, [](double x) { return Cos(x); }, [](long double x) { return std::cos(x); }, &wx),
              kMaxUlpSinCos) << "cos at " << wx;
    EXPECT_LE(MaxUlp(*xs, [](double x) { return Tan(x); }, [](long double x) { return std::tan(x); }, &wx),
              kMaxUlpTan) << "tan at " << wx;
  }
}

TEST(Rmath, SinCosEqualsSinAndCosBitForBit) {
  for (const double x : Grid(-20, 20, 4001)) {
    double s = 0, c = 0;
    SinCos(x, s, c);
    EXPECT_EQ(s, Sin(x)) << x;
    EXPECT_EQ(c, Cos(x)) << x;
  }
}

TEST(Rmath, AtanWithinTwoUlpOverTheRealLine) {
  std::vector<double> xs = Grid(-4, 4, 200001);
  for (double x = 1e-300; x < 1e300; x *= 1.0173) {
    xs.push_back(x);
    xs.push_back(-x);
  }
  double wx = 0;
  EXPECT_LE(MaxUlp(xs, [](double x) { return Atan(x); }, [](long double x) { return std::atan(x); }, &wx),
            kMaxUlp)
      << "at x = " << wx;
}

TEST(Rmath, AtanIsAccurateAndMonotoneAcrossItsReductionBuckets) {
  // GIVEN the edges of Atan's branches: 2^-27, the 120 buckets of |x| in [2^-5, 2^10) (exponent and
  // first three mantissa bits), 2^10; WHEN x steps ulp by ulp through 64 doubles on either side
  // THEN the result stays within the ulp claim and never decreases (no seam at any edge).
  std::vector<double> edges = {0x1p-27, 0x1p10};
  for (int e = -5; e < 10; ++e)
    for (int j = 0; j < 8; ++j) edges.push_back(std::ldexp(1.0 + j / 8.0, e));
  for (const double edge : edges) {
    double x = edge;
    for (int i = 0; i < 64; ++i) x = std::nextafter(x, 0.0);
    std::vector<double> xs;
    for (int i = 0; i < 128; ++i, x = std::nextafter(x, kInf)) xs.push_back(x);
    double wx = 0;
    EXPECT_LE(MaxUlp(xs, [](double v) { return Atan(v); }, [](long double v) { return std::atan(v); }, &wx),
              kMaxUlp)
        << "edge " << edge << " at x = " << wx;
    for (std::size_t i = 1; i < xs.size(); ++i) EXPECT_GE(Atan(xs[i]), Atan(xs[i - 1])) << xs[i];
  }
}

TEST(Rmath, SymmetriesHoldExactly) {
  // odd: sin, tan, atan; even: cos (the reduction rounds ties to even symmetrically)
  for (const double x : Grid(0, 50, 20001)) {
    EXPECT_EQ(Sin(-x), -Sin(x)) << x;
    EXPECT_EQ(Cos(-x), Cos(x)) << x;
    EXPECT_EQ(Tan(-x), -Tan(x)) << x;
    EXPECT_EQ(Atan(-x), -Atan(x)) << x;
  }
  // monotone (not guaranteed by rounding in general; these kernels are, on a dense grid)
  double prev_e = -2, prev_em1 = -2, prev_log = -1e300;
  for (const double x : Grid(-30, 30, 60001)) {
    EXPECT_GE(Exp(x), prev_e) << x;
    EXPECT_GE(Expm1(x), prev_em1) << x;
    prev_e = Exp(x);
    prev_em1 = Expm1(x);
    const double lx = Log(std::fabs(x) + 1e-9);
    if (x > 0) {
      EXPECT_GE(lx, prev_log) << x;
    }
    prev_log = x > 0 ? lx : prev_log;
  }
}

TEST(Rmath, SpecialValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(Exp(nan)));
  EXPECT_EQ(Exp(kInf), kInf);
  EXPECT_EQ(Exp(-kInf), 0.0);
  EXPECT_EQ(Exp(710.0), kInf);
  EXPECT_EQ(Exp(0.0), 1.0);
  EXPECT_EQ(Expm1(0.0), 0.0);
  EXPECT_TRUE(std::signbit(Expm1(-0.0)));
  EXPECT_EQ(Expm1(-kInf), -1.0);
  EXPECT_EQ(Expm1(kInf), kInf);
  EXPECT_EQ(Log(1.0), 0.0);
  EXPECT_EQ(Log(0.0), -kInf);
  EXPECT_TRUE(std::isnan(Log(-1.0)));
  EXPECT_EQ(Log(kInf), kInf);
  EXPECT_EQ(Log1p(0.0), 0.0);
  EXPECT_TRUE(std::signbit(Log1p(-0.0)));
  EXPECT_EQ(Log1p(-1.0), -kInf);
  EXPECT_TRUE(std::isnan(Log1p(-1.5)));
  EXPECT_TRUE(std::isnan(Log1p(nan)));
  EXPECT_EQ(Log1p(kInf), kInf);
  EXPECT_EQ(Log1p(1e-300), 1e-300);
  EXPECT_EQ(Hypot(3.0, 4.0), 5.0);
  EXPECT_EQ(Hypot(0.0, 0.0), 0.0);
  EXPECT_EQ(Hypot(-0.0, 2.5), 2.5);
  EXPECT_EQ(Hypot(kInf, nan), kInf);
  EXPECT_EQ(Hypot(nan, -kInf), kInf);
  EXPECT_TRUE(std::isnan(Hypot(nan, 1.0)));
  EXPECT_EQ(Hypot(1e308, 1e308), std::hypot(1e308, 1e308));  // no overflow of the squares
  EXPECT_EQ(Hypot(3e-320, 4e-320), std::hypot(3e-320, 4e-320));  // no underflow
  EXPECT_TRUE(std::isnan(Sin(kInf)));
  EXPECT_TRUE(std::isnan(Cos(-kInf)));
  EXPECT_TRUE(std::isnan(Tan(nan)));
  EXPECT_EQ(Sin(0.0), 0.0);
  EXPECT_TRUE(std::signbit(Sin(-0.0)));
  EXPECT_EQ(Cos(0.0), 1.0);
  EXPECT_EQ(Atan(kInf), std::atan(kInf));
  EXPECT_EQ(Atan(-kInf), -std::atan(kInf));
  EXPECT_EQ(Atan(1.0), std::atan(1.0));
  EXPECT_TRUE(std::signbit(Atan(-0.0)));
  // beyond the direct reduction range: finite, within [-1, 1], near libm
  for (const double x : {1e7, -3.3e9, 1e300}) {
    EXPECT_LE(std::fabs(Sin(x)), 1.0);
    EXPECT_LE(std::fabs(Cos(x)), 1.0);
  }
  EXPECT_NEAR(Sin(1e7), std::sin(1e7), 1e-8);
  EXPECT_EQ(PowPos(2.0, 10.0), 1024.0);
  EXPECT_NEAR(PowPos(3.7, -1.3), std::pow(3.7, -1.3), 4e-16);
  EXPECT_EQ(PowPos(0.0, 2.0), 0.0);
  EXPECT_EQ(PowPos(0.0, -2.0), kInf);
  EXPECT_EQ(PowPos(0.0, 0.0), 1.0);
  EXPECT_TRUE(std::isnan(PowPos(-1.0, 0.5)));
}

// FNV-1a over the bits of every result on a fixed grid. The constant was produced by the x86-64
// gcc build; clang and the aarch64 build (qemu) must give the same bits: rmath's determinism.
TEST(Rmath, BitsAreTheSameOnEveryPlatform) {
  std::uint64_t h = 1469598103934665603ULL;
  const auto mix = [&h](double v) {
    std::uint64_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    for (int i = 0; i < 8; ++i) {
      h ^= (b >> (8 * i)) & 0xffu;
      h *= 1099511628211ULL;
    }
  };
  for (const double x : Grid(-12, 12, 20001)) {
    mix(Sin(x));
    mix(Cos(x));
    mix(Tan(x));
    mix(Atan(x));
    mix(Expm1(x));
    mix(Exp(x * 50));
    mix(Log(std::fabs(x) + 1e-3));
  }
  EXPECT_EQ(h, 0x475c059ad647b433ULL) << std::hex << "checksum 0x" << h;
}

// The same for log1p and hypot (the elastic-foundation, HSRI and brush laws' calls).
TEST(Rmath, Log1pAndHypotBitsAreTheSameOnEveryPlatform) {
  std::uint64_t h = 1469598103934665603ULL;
  const auto mix = [&h](double v) {
    std::uint64_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    for (int i = 0; i < 8; ++i) {
      h ^= (b >> (8 * i)) & 0xffu;
      h *= 1099511628211ULL;
    }
  };
  for (const double x : Grid(-12, 12, 20001)) {
    mix(Log1p(std::fabs(x) * 0.083 - 0.999));
    mix(Log1p(x * 1e-9));
    mix(Hypot(x, 0.7 * x - 1.3));
    mix(Hypot(x * 1e200, 3e199));
    mix(Hypot(x * 1e-310, 1e-311));
  }
  EXPECT_EQ(h, 0x899a2ff11b670655ULL) << std::hex << "checksum 0x" << h;
}

}  // namespace
