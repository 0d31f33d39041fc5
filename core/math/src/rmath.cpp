// rtire::rmath (rmath.h): the public, out-of-line entry points of the kernels in rmath_inline.h.
// Polynomial coefficients are Chebyshev fits made by tools/rmath_coefficients.py (mpmath, 120
// bits), written as hex floats so that every compiler reads the same doubles.
#include "rtire/rmath.h"

#include "rmath_inline.h"

namespace rtire::rmath {

double Exp(double x) noexcept { return inl::Exp(x); }
double Expm1(double x) noexcept { return inl::Expm1(x); }
double Log(double x) noexcept { return inl::Log(x); }
double Log1p(double x) noexcept { return inl::Log1p(x); }
double Hypot(double x, double y) noexcept { return inl::Hypot(x, y); }
float Hypot(float x, float y) noexcept { return inl::Hypot(x, y); }
double Sin(double x) noexcept { return inl::Sin(x); }
double Cos(double x) noexcept { return inl::Cos(x); }
double Tan(double x) noexcept { return inl::Tan(x); }
double Atan(double x) noexcept { return inl::Atan(x); }
void SinCos(double x, double& sin_x, double& cos_x) noexcept { inl::SinCos(x, sin_x, cos_x); }
double PowPos(double x, double y) noexcept { return inl::PowPos(x, y); }

float Exp(float x) noexcept { return inl::Exp(x); }
float Expm1(float x) noexcept { return inl::Expm1(x); }
float Log(float x) noexcept { return inl::Log(x); }
float Log1p(float x) noexcept { return inl::Log1p(x); }
float Sin(float x) noexcept { return inl::Sin(x); }
float Cos(float x) noexcept { return inl::Cos(x); }
float Tan(float x) noexcept { return inl::Tan(x); }
float Atan(float x) noexcept { return inl::Atan(x); }
void SinCos(float x, float& sin_x, float& cos_x) noexcept { inl::SinCos(x, sin_x, cos_x); }
float PowPos(float x, float y) noexcept { return inl::PowPos(x, y); }

}  // namespace rtire::rmath
