// rtire roads: one road, whatever its kind (plane, grid, host), queried at a point.
//
// A Road is a small value naming its surface: a prepared plane (held by value), a grid (a
// pointer to the caller's GridRoad, shared by several tyres) or a host road (a C function
// pointer and its context, for a simulator with its own terrain). QueryRoad gives the height,
// the unit normal and the friction scale at (x, y) in E; it never returns a NaN: a point where
// the surface has no height (a NaN cell, a kNone border, a failing host) is reported.
#pragma once

#include <cstdint>

#include "rtire/road.h"
#include "rtire/roads/grid.h"
#include "rtire/status.h"
#include "rtire/types.h"

namespace rtire::roads {

/// A host road's answer at (x_m, y_m) in E: the height z_m (m), the unit normal (E, up) and the
/// friction scale (-). Returns 0 when it filled them, any other value when it has no road there.
/// C-compatible (the C ABI and the FMU pass it through); it must be pure for a replay to repeat.
using HostRoadFn = int (*)(void* context, double x_m, double y_m, double* z_m, double normal_E[3],
                           double* mu_scale);

struct HostRoad {
  HostRoadFn fn = nullptr;
  void* context = nullptr;
};

enum class RoadKind : std::uint8_t { kPlane = 0, kGrid = 1, kHost = 2 };

/// A road as a tyre's input.
struct Road {
  RoadKind kind = RoadKind::kPlane;
  PreparedRoad plane = PrepareRoad(RoadPlane{});  ///< kPlane
  const GridRoad* grid = nullptr;                   ///< kGrid: the caller's grid (validated)
  HostRoad host{};                                  ///< kHost
};

Road MakePlaneRoad(const RoadPlane& plane) noexcept;
/// A grid road; the grid must outlive the Road and pass ValidateGrid.
Road MakeGridRoad(const GridRoad& grid) noexcept;
Road MakeHostRoad(HostRoadFn fn, void* context) noexcept;

/// The road at one point: height, unit normal, friction.
struct RoadPoint {
  Real z_m = 0;                   ///< height, m
  Vec3 normal_E = Vec3::UnitZ();  ///< unit normal, E, up out of the road
  Real mu_scale = 1;              ///< friction scale, -
};

/// The road at (x_m, y_m) in E. kOk, or: kInvalidArgument (no grid / host function),
/// kNonFinite (a NaN cell, a kNone border, a host answer that is not finite or not a unit
/// normal within kRoadNormalTolerance, or a failing host). hint: a tyre's grid search hint.
Status QueryRoad(const Road& road, Real x_m, Real y_m, RoadPoint& out, GridHint* hint = nullptr) noexcept;

/// The height alone (the envelope's inner loop): false where QueryRoad would not give kOk.
bool RoadHeight(const Road& road, Real x_m, Real y_m, Real& z_m, GridHint* hint = nullptr) noexcept;

/// The point contact: the road's tangent plane under the wheel centre's (x, y), as a
/// RoadSample (the runtime's road input).
Status PointContact(const Road& road, Real x_m, Real y_m, RoadSample& out, GridHint* hint = nullptr) noexcept;

}  // namespace rtire::roads
