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

bool RoadSampleValid(const RoadSample& s, Real mu_max, Real pos_max_m, Real vel_max_mps) noexcept {
  if (!s.point_E_m.allFinite() || !s.normal_E.allFinite() || !s.velocity_E_mps.allFinite() ||
      !std::isfinite(s.mu_scale))
    return false;
  if (std::abs(s.normal_E.norm() - Real(1)) > kRoadNormalTolerance) return false;
  if (s.mu_scale < 0 || s.mu_scale > mu_max) return false;
  return s.point_E_m.norm() <= pos_max_m && s.velocity_E_mps.norm() <= vel_max_mps;
}

}  // namespace rtire
