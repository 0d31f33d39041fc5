#include "rtire/roads/surface.h"

#include <cmath>

namespace rtire::roads {

Road MakePlaneRoad(const RoadPlane& plane) noexcept {
  Road r;
  r.kind = RoadKind::kPlane;
  r.plane = PrepareRoad(plane);
  return r;
}

Road MakeGridRoad(const GridRoad& grid) noexcept {
  Road r;
  r.kind = RoadKind::kGrid;
  r.grid = &grid;
  return r;
}

Road MakeHostRoad(HostRoadFn fn, void* context) noexcept {
  Road r;
  r.kind = RoadKind::kHost;
  r.host = HostRoad{fn, context};
  return r;
}

namespace {

Status QueryHost(const HostRoad& h, Real x_m, Real y_m, RoadPoint& out) noexcept {
  if (h.fn == nullptr) return Status::kInvalidArgument;
  double z = 0, mu = 1;
  double n[3] = {0, 0, 1};
  if (h.fn(h.context, static_cast<double>(x_m), static_cast<double>(y_m), &z, n, &mu) != 0)
    return Status::kNonFinite;
  if (!std::isfinite(z) || !std::isfinite(mu) || !std::isfinite(n[0]) || !std::isfinite(n[1]) ||
      !std::isfinite(n[2]) || mu < 0)
    return Status::kNonFinite;
  const Vec3 normal(static_cast<Real>(n[0]), static_cast<Real>(n[1]), static_cast<Real>(n[2]));
  if (std::abs(normal.norm() - Real(1)) > kRoadNormalTolerance || !(normal.z() > 0)) return Status::kNonFinite;
  out.z_m = static_cast<Real>(z);
  out.normal_E = normal.normalized();
  out.mu_scale = static_cast<Real>(mu);
  return Status::kOk;
}

}  // namespace

Status QueryRoad(const Road& road, Real x_m, Real y_m, RoadPoint& out, GridHint* hint) noexcept {
  switch (road.kind) {
    case RoadKind::kPlane: {
      const RoadSample s = SampleRoad(road.plane, Vec3(x_m, y_m, 0));
      out.z_m = s.point_E_m.z();
      out.normal_E = s.normal_E;
      out.mu_scale = s.mu_scale;
      return Status::kOk;
    }
    case RoadKind::kGrid: {
      if (road.grid == nullptr) return Status::kInvalidArgument;
      const GridPoint p = EvaluateGrid(*road.grid, x_m, y_m, hint);
      if (p.status != GridEval::kOk) return Status::kNonFinite;
      const Vec3 n(-p.dz_dx, -p.dz_dy, 1);
      out.z_m = p.z_m;
      out.normal_E = n / n.norm();
      out.mu_scale = road.grid->mu_scale;
      return Status::kOk;
    }
    case RoadKind::kHost:
      return QueryHost(road.host, x_m, y_m, out);
  }
  return Status::kInvalidArgument;
}

bool RoadHeight(const Road& road, Real x_m, Real y_m, Real& z_m, GridHint* hint) noexcept {
  if (road.kind == RoadKind::kPlane) {
    const PreparedRoad& r = road.plane;
    z_m = r.plane.height_m + r.tan_grade * (x_m * r.cos_heading + y_m * r.sin_heading);
    return true;
  }
  if (road.kind == RoadKind::kGrid && road.grid != nullptr) return GridHeight(*road.grid, x_m, y_m, z_m, hint);
  RoadPoint p;
  if (QueryRoad(road, x_m, y_m, p, hint) != Status::kOk) return false;
  z_m = p.z_m;
  return true;
}

Status PointContact(const Road& road, Real x_m, Real y_m, RoadSample& out, GridHint* hint) noexcept {
  RoadPoint p;
  if (const Status s = QueryRoad(road, x_m, y_m, p, hint); s != Status::kOk) return s;
  out.point_E_m = Vec3(x_m, y_m, p.z_m);
  out.normal_E = p.normal_E;
  out.velocity_E_mps = Vec3::Zero();
  out.mu_scale = p.mu_scale;
  return Status::kOk;
}

}  // namespace rtire::roads
