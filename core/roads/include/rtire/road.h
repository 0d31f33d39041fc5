// rtire: the road under a wheel, as the runtime sees it: one plane per step (runtime.md §3).
//
// Frames: E is the earth-fixed world frame (ISO 8855: right-handed, z up), SI units.
// The runtime samples the road once per step at the wheel: a point on the road plane, its unit
// normal (up, away from the road) and a friction scale. Built in: a flat plane and an inclined
// plane. A host with its own terrain (height map, mesh, rig belt) supplies a RoadSample each step
// in WheelInput instead.
#pragma once

#include "rtire/types.h"

namespace rtire {

/// One road sample: the tangent plane of the road under the wheel.
struct RoadSample {
  Vec3 point_E_m = Vec3::Zero();          ///< a point on the road plane, E frame, m
  Vec3 normal_E = Vec3::UnitZ();          ///< unit road normal, E frame, pointing up out of the road (-)
  Vec3 velocity_E_mps = Vec3::Zero();     ///< velocity of the road surface (rig belt, platform), E, m/s
  Real mu_scale = 1;                      ///< road friction scale (-), >= 0; 1 = the tyre file's friction
};

/// A built-in plane road: flat or inclined. Inclined planes rise along the heading direction.
struct RoadPlane {
  Real height_m = 0;        ///< height of the plane at the E origin, m
  Real grade_rad = 0;       ///< inclination of the plane, rad (0 flat; atan(0.2) for a 20 % slope)
  Real heading_rad = 0;     ///< direction (from +x_E towards +y_E) in which the plane rises, rad
  Real mu_scale = 1;        ///< road friction scale (-), >= 0
};

/// Flat road at height_m with friction scale mu_scale.
constexpr RoadPlane FlatRoad(Real height_m = 0, Real mu_scale = 1) noexcept {
  return RoadPlane{height_m, Real(0), Real(0), mu_scale};
}

/// Plane inclined by grade_rad, rising towards heading_rad (0: rises along +x_E), through
/// (0, 0, height_m).
constexpr RoadPlane InclinedRoad(Real grade_rad, Real heading_rad = 0, Real height_m = 0,
                                 Real mu_scale = 1) noexcept {
  return RoadPlane{height_m, grade_rad, heading_rad, mu_scale};
}

/// Unit normal of the plane in E (up): (-sin g cos h, -sin g sin h, cos g).
Vec3 RoadNormal(const RoadPlane& road) noexcept;

/// The plane's sample under the point x_E_m: the point of the plane vertically below (or above)
/// x_E_m, the plane's normal, zero surface velocity, the plane's friction scale. Pure.
RoadSample SampleRoad(const RoadPlane& road, const Vec3& x_E_m) noexcept;

/// A RoadPlane with its trigonometry done once (the Tire prepares its built-in road at
/// Configure): sampling it costs a few multiplications instead of a sin, a cos and a tan.
struct PreparedRoad {
  RoadPlane plane{};
  Real cos_heading = 1;           ///< cos(heading_rad)
  Real sin_heading = 0;           ///< sin(heading_rad)
  Real tan_grade = 0;             ///< tan(grade_rad)
  Vec3 normal_E = Vec3::UnitZ();  ///< RoadNormal(plane), normalised (unit to rounding)
};
PreparedRoad PrepareRoad(const RoadPlane& road) noexcept;

/// As SampleRoad(road.plane, x_E_m), from the prepared values; the normal is the normalised one.
/// Inline (a few multiplications, called once per step): the same expressions as
/// SampleRoad(RoadPlane), so the same bits.
inline RoadSample SampleRoad(const PreparedRoad& road, const Vec3& x_E_m) noexcept {
  const Real along_m = x_E_m.x() * road.cos_heading + x_E_m.y() * road.sin_heading;
  RoadSample s;
  s.point_E_m = Vec3(x_E_m.x(), x_E_m.y(), road.plane.height_m + road.tan_grade * along_m);
  s.normal_E = road.normal_E;
  s.velocity_E_mps = Vec3::Zero();
  s.mu_scale = road.plane.mu_scale;
  return s;
}

/// Tolerance on |normal| - 1 for a host-supplied road sample (the runtime normalises within it).
inline constexpr Real kRoadNormalTolerance = Real(1e-3);

/// True when a host sample is usable: every number finite, ||normal| - 1| <= kRoadNormalTolerance,
/// mu_scale in [0, mu_max], |point| and |velocity| below the given bounds.
bool RoadSampleValid(const RoadSample& s, Real mu_max, Real pos_max_m, Real vel_max_mps) noexcept;

}  // namespace rtire
