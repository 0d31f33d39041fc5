// rtire: scalar type and fixed-size Eigen aliases used by the core.
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace rtire {

/// The core's scalar. `double` is the reference (all reference tables are checked in double);
/// configure with -DRTIRE_REAL=float for a single-precision build.
#if defined(RTIRE_REAL_IS_FLOAT)
using Real = float;
#else
using Real = double;
#endif

/// Fixed-size Eigen types only: the core never holds a dynamic-size matrix.
using Vec2 = Eigen::Matrix<Real, 2, 1>;
using Vec3 = Eigen::Matrix<Real, 3, 1>;
using Mat33 = Eigen::Matrix<Real, 3, 3>;
/// A 3x3 matrix stored row by row (the C ABI's R_EC order); reads and writes as a Mat33 does.
using Mat33RowMajor = Eigen::Matrix<Real, 3, 3, Eigen::RowMajor>;

/// Fixed time step, held as integer nanoseconds so time = tick * dt is exact forever.
struct Dt {
  std::int64_t ns = 1'000'000;  ///< step length, ns (> 0)
  constexpr Real s() const noexcept { return static_cast<Real>(static_cast<double>(ns) * 1e-9); }
};

}  // namespace rtire
