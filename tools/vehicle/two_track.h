// rtire vehicle host: the two-track model (docs/vehicle.md §two-track).
//
// A planar body (x, y, yaw) on four rtire Corners (wheel spin with inertia, drive and brake
// torque, wheel-level contact on the flat road). Body frame x forward, y left, z up (ISO 8855).
// Wheel centres at (a, +-t_f/2) and (-b, +-t_r/2). The loads are quasi-static: the static axle
// loads (m g cos(theta) b/L, ... on a slope theta), the aero downforce per axle, the longitudinal
// transfer h F_x/L and the lateral transfer h F_y/t split by the roll-stiffness share, with F_x,
// F_y the tyres' body-frame force sums of the previous step (part of the state). Each wheel
// centre is placed at the height where the tyre's vertical law gives its load (Newton, four
// fixed iterations on Model VerticalForce), at rest vertically.
//   m (dv_x/dt - v_y r) = sum F_x,i - F_drag sign(v_x) - m g sin(theta)
//   m (dv_y/dt + v_x r) = sum F_y,i
//   I_zz dr/dt          = sum (x_i F_y,i - y_i F_x,i + M_z,i)
// The slope rises along the body's initial +x (the model's plane is the slope's plane).
// Steering: Ackermann (cot d_o - cot d_i = t_f/L about the reference angle) or parallel.
// Integration: explicit Euler for the body velocities (tyre forces at the step's start), the
// positions with the new velocities; the corners integrate their spin (rtire::Corner).
// Step() does not allocate.
#pragma once

#include <cstdint>
#include <type_traits>

#include "rtire/corner.h"
#include "rtire/model.h"
#include "vehicle/corner_tyres.h"
#include "vehicle/vehicle.h"
#include "vehicle/vehicle_output.h"

namespace rtire::vehicle {

struct TwoTrackConfig {
  bool ackermann = true;        ///< false: parallel steer
  bool transient = true;        ///< the tyres' relaxation
  bool aero = true;             ///< drag and downforce from [AERO]
  double speed_mps = 0;         ///< initial v_x, m/s (< 0 reverse); wheels start free-rolling
  double grade_rad = 0;         ///< road slope, rad, rising along +x (atan(0.2) for 20 %)
  double gravity_mps2 = 9.80665;
  /// The tyres' contact with a road (AttachRoad): point or envelope, the cams by the tyre's rule
  /// (ContactCams with MFeval's placeholder factors) unless given.
  TireContact contact{};
  /// The tyres' dynamics (TireConfig::ring): as each file asks (the default), off or the rigid ring.
  RingMode ring = RingMode::kAsModel;
};

/// The road under the four wheels (TwoTrack::AttachRoad): each wheel's RoadContact (its tyre's
/// contact, grid hint and the envelope's working memory), about 21 kB each: the caller's storage,
/// outliving the steps.
struct TwoTrackRoad {
  RoadContact wheel[kWheels]{};
};

struct TwoTrackInput {
  double steer_rad = 0;          ///< reference road-wheel steer, rad (> 0 to the left)
  double drive_torque_Nm = 0;    ///< total drive torque, split equally over the driven wheels, N m
  double brake_front_Nm = 0;     ///< brake torque capacity per front wheel, N m (>= 0)
  double brake_rear_Nm = 0;      ///< brake torque capacity per rear wheel, N m (>= 0)
};

/// The whole model state: one trivially copyable value.
struct TwoTrackState {
  std::int64_t tick = 0;
  double x_m = 0, y_m = 0, yaw_rad = 0;
  double vx_mps = 0, vy_mps = 0, yaw_rate_radps = 0;
  double Fx_tyres_N = 0, Fy_tyres_N = 0;  ///< previous step's body-frame tyre force sums (load transfer)
  CornerState corner[kWheels]{};
};
static_assert(std::is_trivially_copyable_v<TwoTrackState>, "replay copies the state");

class TwoTrack {
 public:
  /// The four corners' tyres, each mounted on its side (corner_tyres.h).
  Status Configure(const VehicleParams& p, const CornerTyres& tyres, const TwoTrackConfig& c, Dt dt) noexcept;
  /// One file per axle, mounted on both sides: Configure(p, MountCorners(front, rear), c, dt).
  Status Configure(const VehicleParams& p, const Model& front, const Model& rear, const TwoTrackConfig& c,
                   Dt dt) noexcept {
    return Configure(p, MountCorners(front, rear), c, dt);
  }
  void Reset() noexcept;
  const VehicleOutput& Step(const TwoTrackInput& in) noexcept;

  const TwoTrackState& state() const noexcept { return s_; }
  void Restore(const TwoTrackState& s) noexcept;
  const VehicleOutput& output() const noexcept { return out_; }
  double time_s() const noexcept { return static_cast<double>(s_.tick) * dt_s_; }
  /// Puts every wheel on `road` with the tyres' contact (TwoTrackConfig::contact): from the next
  /// step each wheel centre sits at its load's height above the road's contact plane under it
  /// (the plane its tyre steps on), instead of the flat road z = 0. Not for the loop.
  Status AttachRoad(const roads::Road& road, TwoTrackRoad& storage) noexcept;
  /// Moves the body to (x_m, y_m) heading yaw_rad (E), velocities unchanged (a road's start).
  void Place(double x_m, double y_m, double yaw_rad) noexcept;
  /// The last step's road height under wheel i's centre (the contact plane's), m; 0 off a road.
  double road_height_m(int wheel) const noexcept { return road_z_m_[wheel]; }
  /// Wheel steps since AttachRoad where the road had no height (the previous sample was kept).
  std::int64_t road_misses() const noexcept { return road_misses_; }
  /// Per-wheel loads the quasi-static transfer asks for at the present state, N.
  void TargetLoads(double (&Fz_N)[kWheels]) const noexcept;
  const VehicleParams& params() const noexcept { return p_; }
  double rolling_radius_m(int wheel) const noexcept { return Re_m_[wheel]; }

 private:
  double PenetrationFor(int wheel, double Fz_N) const noexcept;

  VehicleParams p_{};
  TwoTrackConfig c_{};
  Model model_[kWheels]{};
  double dt_s_ = 0;
  double Re_m_[kWheels]{};
  double pos_x_m_[kWheels]{}, pos_y_m_[kWheels]{};
  Corner corner_[kWheels]{};
  TwoTrackRoad* road_ = nullptr;       ///< the attached road (AttachRoad), the caller's
  RoadSample road_sample_[kWheels]{};  ///< each wheel's last road sample (kept on a miss)
  double road_z_m_[kWheels]{};
  std::int64_t road_misses_ = 0;
  TwoTrackState s_{};
  VehicleOutput out_{};
};

}  // namespace rtire::vehicle
