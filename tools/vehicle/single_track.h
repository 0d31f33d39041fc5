// rtire vehicle host: the single-track (bicycle) model (docs/vehicle.md §single-track).
//
// Planar body, lateral and yaw DoF at a constant or prescribed (driven) speed. Body frame x
// forward, y left, z up (ISO 8855); yaw > 0 to the left. The axle forces come from rtire tyres at
// slip level: two identical tyres per axle (Tire::StepSlip), each at half the axle load, the
// static load plus the longitudinal transfer m a_x h / L of the prescribed acceleration. The
// tyres free-roll (kappa = 0).
//   exact slips:   alpha_f = atan(v_yw / |v_xw|) of the front contact velocity in the wheel frame
//                  (steered by delta), alpha_r = atan((v_y - b r)/|v_x|)
//   --linear-slip: alpha_f = beta + a r / V - delta, alpha_r = beta - b r / V, beta = v_y / v_x,
//                  and the steer's cos/sin on the front forces dropped (the textbook equations)
//   m (dv_y/dt + v_x r) = F_yf cos(delta) + F_xf sin(delta) + F_yr
//   I_zz dr/dt         = a (F_yf cos(delta) + F_xf sin(delta)) - b F_yr
// Integration: explicit Euler for the velocities (the tyres are evaluated once per step, at the
// step's start), the positions with the new velocities. Step() does not allocate.
#pragma once

#include <cstdint>
#include <type_traits>

#include "rtire/model.h"
#include "vehicle/corner_tyres.h"
#include "rtire/tire.h"
#include "vehicle/vehicle.h"
#include "vehicle/vehicle_output.h"

namespace rtire::vehicle {

struct SingleTrackConfig {
  bool linear_slip = false;   ///< the linearised slips and force projection (textbook comparison)
  bool transient = true;      ///< the tyres' relaxation (TireConfig::transient)
  double speed_mps = 20;      ///< initial forward speed v_x, m/s (> 0)
  double gravity_mps2 = 9.80665;
};

struct SingleTrackInput {
  double steer_rad = 0;   ///< road-wheel steer angle delta, rad (> 0 to the left)
  double ax_mps2 = 0;     ///< prescribed dv_x/dt (driven speed), m/s^2; 0: constant speed
};

/// The whole model state: one trivially copyable value (snapshot = copy, replay = restore).
struct SingleTrackState {
  std::int64_t tick = 0;       ///< steps since Reset (time = tick * dt)
  double x_m = 0, y_m = 0;     ///< CG position in the earth frame, m
  double yaw_rad = 0;          ///< heading, rad (> 0 to the left)
  double vx_mps = 0;           ///< body-x speed of the CG, m/s
  double vy_mps = 0;           ///< body-y speed of the CG, m/s
  double yaw_rate_radps = 0;   ///< r, rad/s
  TireState tyre[kWheels]{};
};
static_assert(std::is_trivially_copyable_v<SingleTrackState>, "replay copies the state");

class SingleTrack {
 public:
  /// Configures the four tyres, each mounted on its side (corner_tyres.h).
  Status Configure(const VehicleParams& p, const CornerTyres& tyres, const SingleTrackConfig& c, Dt dt) noexcept;
  /// One file per axle on both sides: Configure(p, MountCorners(front, rear), c, dt).
  Status Configure(const VehicleParams& p, const Model& front, const Model& rear,
                   const SingleTrackConfig& c, Dt dt) noexcept {
    return Configure(p, MountCorners(front, rear), c, dt);
  }
  void Reset() noexcept;
  /// One fixed step. RT-safe, no allocation.
  const VehicleOutput& Step(const SingleTrackInput& in) noexcept;

  const SingleTrackState& state() const noexcept { return s_; }
  void Restore(const SingleTrackState& s) noexcept;
  const VehicleOutput& output() const noexcept { return out_; }
  double time_s() const noexcept { return static_cast<double>(s_.tick) * dt_s_; }

 private:
  VehicleParams p_{};
  SingleTrackConfig c_{};
  double dt_s_ = 0;
  double Re_m_[kWheels]{};   ///< free-rolling radius at the static load (for the spin input)
  Tire tyre_[kWheels]{};
  SingleTrackState s_{};
  VehicleOutput out_{};
};

}  // namespace rtire::vehicle
