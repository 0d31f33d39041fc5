#include "rtire/road.h"

#include <cmath>

#include "rmath_inline.h"  // deterministic elementary functions (rtire/rmath.h), inline

namespace rtire {

Vec3 RoadNormal(const RoadPlane& road) noexcept {
  const Real sg = rmath::inl::Sin(road.grade_rad);
  return Vec3(-sg * rmath::inl::Cos(road.heading_rad), -sg * rmath::inl::Sin(road.heading_rad),
              rmath::inl::Cos(road.grade_rad));
}

RoadSample SampleRoad(const RoadPlane& road, const Vec3& x_E_m) noexcept {
  // z(x, y) = height + tan(grade) * (x cos(heading) + y sin(heading)).
  const Real along_m = x_E_m.x() * rmath::inl::Cos(road.heading_rad) + x_E_m.y() * rmath::inl::Sin(road.heading_rad);
  RoadSample s;
  s.point_E_m = Vec3(x_E_m.x(), x_E_m.y(), road.height_m + rmath::inl::Tan(road.grade_rad) * along_m);
  s.normal_E = RoadNormal(road);
  s.velocity_E_mps = Vec3::Zero();
  s.mu_scale = road.mu_scale;
  return s;
}

PreparedRoad PrepareRoad(const RoadPlane& road) noexcept {
  PreparedRoad r;
  r.plane = road;
  r.cos_heading = rmath::inl::Cos(road.heading_rad);
  r.sin_heading = rmath::inl::Sin(road.heading_rad);
  r.tan_grade = rmath::inl::Tan(road.grade_rad);
  r.normal_E = RoadNormal(road).normalized();
  return r;
}

// On squared norms, without a square root: ||n| - 1| <= tol is (1 - tol)^2 <= |n|^2 <= (1 + tol)^2.
// Every comparison is false for NaN, and a squared norm with an infinite component is +Inf, so
// the bounds also reject every non-finite number.
bool RoadSampleValid(const RoadSample& s, Real mu_max, Real pos_max_m, Real vel_max_mps) noexcept {
  constexpr Real kLo = (Real(1) - kRoadNormalTolerance) * (Real(1) - kRoadNormalTolerance);
  constexpr Real kHi = (Real(1) + kRoadNormalTolerance) * (Real(1) + kRoadNormalTolerance);
  const Real n2 = s.normal_E.squaredNorm();
  return n2 >= kLo && n2 <= kHi && s.mu_scale >= 0 && s.mu_scale <= mu_max &&
         s.point_E_m.squaredNorm() <= pos_max_m * pos_max_m &&
         s.velocity_E_mps.squaredNorm() <= vel_max_mps * vel_max_mps;
}

}  // namespace rtire
