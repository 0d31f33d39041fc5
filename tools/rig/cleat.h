// The cleat test (docs/roads.md, "rtire rig --scenario cleat"): the wheel centre at a fixed
// height, the axle moving along +x at constant speed with the wheel rolling freely (omega = V / R_e, the previous step's R_e),
// over a road with an obstacle, one contact method per run. The checks compare point and
// envelope runs at the same speed. No I/O here: the command (tools/rtire/rig_cleat.cpp) writes.
#pragma once

#include <vector>

#include "rtire/model.h"
#include "rtire/roads/contact.h"
#include "rtire/roads/surface.h"

namespace rtire::rig {

/// One step of a cleat run.
struct CleatSample {
  double t_s = 0;     ///< time since the run's start, s
  double x_m = 0;     ///< wheel-centre x, E, m
  double Fz_N = 0;    ///< vertical load, N (>= 0)
  double Fx_N = 0;    ///< longitudinal force, W, N (> 0 forward)
  double rho_m = 0;   ///< penetration of the contact plane the tyre stepped on, m (> 0 in contact)
};

/// Where and how the wheel runs.
struct CleatPath {
  double axle_z_m = 0;    ///< wheel-centre height, E, m (fixed)
  double y_m = 0;         ///< wheel-centre y, E, m (fixed)
  double x_from_m = 0;    ///< first wheel-centre x, m
  double x_to_m = 0;      ///< last wheel-centre x, m (> x_from_m)
  double dt_s = 0.001;    ///< fixed step, s
};

struct CleatRun {
  std::vector<CleatSample> samples;
  bool all_accepted = true;  ///< every step kAccepted and every road sample found
  bool finite = true;        ///< every recorded number finite
  double static_Fz_N = 0;    ///< F_z of the first step (the flat road before the obstacle), N
  double peak_Fz_N = 0;      ///< largest F_z, N
  double peak_abs_Fx_N = 0;  ///< largest |F_x|, N
  double rise_width_m = 0;   ///< x travelled while F_z > static + 10 % of (peak - static), m
  double max_rho_m = 0;      ///< largest penetration, m
};

/// The wheel-centre height above a flat road at road_z_m at which the tyre, at rest, carries
/// load_N: bisection on the penetration in (0, R0/2), into axle_z_m. False when it carries less
/// than load_N even at R0/2 (or the tyre does not configure).
bool StaticAxleHeight(const Model& model, double load_N, double road_z_m, double& axle_z_m);

/// Runs the wheel along `path` at speed_mps (> 0) with `contact` on `road`.
CleatRun RunCleat(const Model& model, const roads::ContactSetup& contact, const roads::Road& road,
                  const CleatPath& path, double speed_mps);

/// The x travelled while F_z exceeds threshold_N, summed over the samples (each sample stands
/// for the distance to the next), m.
double WidthAbove(const std::vector<CleatSample>& samples, double threshold_N);

}  // namespace rtire::rig
