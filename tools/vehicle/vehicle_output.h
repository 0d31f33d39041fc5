// rtire vehicle host: what every vehicle model reports per step (the CSV columns of rtire drive).
#pragma once

#include <cstdint>

#include "rtire/status.h"

namespace rtire::vehicle {

/// Wheel order of every per-wheel array: front left, front right, rear left, rear right.
enum Wheel : std::uint8_t { kFL = 0, kFR = 1, kRL = 2, kRR = 3 };
inline constexpr int kWheels = 4;
inline constexpr const char* kWheelNames[kWheels] = {"fl", "fr", "rl", "rr"};

/// One tyre's outputs in its contact frame (ISO-W: F_x forward, F_y left, F_z >= 0).
struct WheelSample {
  double fz_N = 0;         ///< vertical load, N
  double fx_N = 0;         ///< longitudinal force, N
  double fy_N = 0;         ///< lateral force, N
  double kappa = 0;        ///< kinematic longitudinal slip, ISO -V_sx/|V_x| (-)
  double alpha_rad = 0;    ///< kinematic slip angle, rad (tan alpha = V_sy/|V_x|)
  double omega_radps = 0;  ///< spin rate, rad/s (> 0 rolling forward)
};

/// Body accelerations and the tyres after one step. Body frame: x forward, y left, z up (ISO 8855).
struct VehicleOutput {
  double ax_mps2 = 0;       ///< body-x acceleration of the CG (dv_x/dt - v_y r), m/s^2
  double ay_mps2 = 0;       ///< body-y acceleration of the CG (dv_y/dt + v_x r), m/s^2
  double steer_rad = 0;     ///< road-wheel steer angle used (> 0 to the left), rad
  WheelSample wheel[kWheels]{};
  Health health{};          ///< the tyres' bits merged
};

}  // namespace rtire::vehicle
