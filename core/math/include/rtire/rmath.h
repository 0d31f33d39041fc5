// rtire::rmath: the elementary functions of the real-time path, written for rtire.
//
// Why not <cmath>: (1) determinism: glibc, musl, newlib, MSVC and Apple's libm give different
// last bits for sin/cos/tan/atan/exp/log (and glibc differs between x86-64 and aarch64), so a
// replay recorded on one platform would not repeat bit for bit on another. These are plain IEEE
// double arithmetic (+ - * /, compiled with -ffp-contract=off in core/src/rmath.cpp), so every
// IEEE-754 platform with round-to-nearest gives the same bits (tests/math: a checksum shared by
// the x86-64 and aarch64 builds). (2) cost: bounded, branch-limited, no loops, no slow paths
// (bench/README.md has their counts).
//
// Method: Cody-Waite range reduction (pi/2 in three parts, ln 2 in two), near-minimax polynomials
// (Chebyshev fits, tools/rmath_coefficients.py), tan as a Pade approximant, atan reduced by a
// table of 120 points chosen from the bits of |x| (core/src/rmath_atan_table.h).
// Accuracy (tests/math/test_rmath.cpp, against long double libm over dense grids): exp, expm1,
// log, log1p, atan within 2 ulp (atan measured 0.78), hypot within 1.25 ulp; sin, cos within 2.5 ulp
// and tan within 4 ulp for |x| <= 1e6 (beyond,
// the argument is first reduced by fmod 2 pi: finite, deterministic, absolute error ~1e-16 |x|).
// Special values: NaN in -> NaN out; Exp(+inf) = inf, Exp(-inf) = 0, Expm1(-inf) = -1,
// Atan(+-inf) = +-pi/2, Log(0) = -inf, Log(x < 0) = NaN, Log1p(-1) = -inf, Log1p(x < -1) = NaN,
// Hypot(+-inf, any, NaN included) = inf; sin/cos/tan(+-inf) = NaN.
// The laws sanitise their inputs first, so none of these reach them.
//
// The float overloads (the float build's kernels, RTIRE_REAL=float) are the same method in single
// precision, evaluated in float, so that a single-precision FPU (Cortex-M4F) runs them in
// hardware: pi/2 in three parts of 16, 16 and 24 bits, ln 2 in two, float Chebyshev fits, tan as
// a [2/2] Pade approximant, atan reduced by the octant identities (pi/4, pi/2) instead of the table.
// Accuracy in float ulp (tests/math/test_rmath_float.cpp): exp, expm1, log, log1p, atan within 2,
// hypot within 1.25, sin and cos within 2.5, tan within 4, for |x| <= 256; beyond 256, sin, cos
// and tan are the double kernels' results rounded to float. Special values as for double.
#pragma once

namespace rtire::rmath {

double Exp(double x) noexcept;    ///< e^x
double Expm1(double x) noexcept;  ///< e^x - 1, accurate for small |x|
double Log(double x) noexcept;    ///< natural logarithm, x > 0
double Log1p(double x) noexcept;  ///< log(1 + x), accurate for small |x|, x > -1
/// sqrt(x^2 + y^2) without intermediate overflow or underflow; inf if either is inf.
double Hypot(double x, double y) noexcept;
double Sin(double x) noexcept;    ///< sin x, x in rad
double Cos(double x) noexcept;    ///< cos x, x in rad
double Tan(double x) noexcept;    ///< tan x, x in rad (large, never inf, near odd multiples of pi/2)
double Atan(double x) noexcept;   ///< atan x in [-pi/2, pi/2], rad
/// sin x and cos x with one range reduction, x in rad.
void SinCos(double x, double& sin_x, double& cos_x) noexcept;
/// x^y for x > 0 as Exp(y Log x) (relative error ~|y ln x| ulp); 0 for x == 0 and y > 0;
/// 1 for y == 0; NaN otherwise (x < 0, or 0^y with y < 0).
double PowPos(double x, double y) noexcept;

// The same functions in float, evaluated in float (above).
float Exp(float x) noexcept;
float Expm1(float x) noexcept;
float Log(float x) noexcept;
float Log1p(float x) noexcept;
float Hypot(float x, float y) noexcept;
float Sin(float x) noexcept;
float Cos(float x) noexcept;
float Tan(float x) noexcept;
float Atan(float x) noexcept;
void SinCos(float x, float& sin_x, float& cos_x) noexcept;
float PowPos(float x, float y) noexcept;

}  // namespace rtire::rmath
