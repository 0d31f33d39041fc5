// Shared helpers of the force-law tests (linear, HSRI, Fiala, foundation, brush).
#pragma once

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "rtire/model.h"
#include "support/tyres.h"

namespace rtire::test {

/// Path of a default property file shipped in data/tyres/.
inline std::string DefaultTyre(const std::string& name) {
  return std::string(RTIRE_SOURCE_DIR) + "/data/tyres/" + name;
}

/// Loads a default file; fails the test if it does not load.
inline Model LoadDefault(const std::string& name) {
  const auto t = LoadTyreFile(DefaultTyre(name));
  EXPECT_EQ(t->status, Status::kOk) << name << ": line " << t->load.line << " key "
                                    << std::string(t->load.key) << ": " << t->load.message
                                    << " (parse line " << t->parse.line << ": " << t->parse.message
                                    << ")";
  return t->model;
}

/// Steady-state slip input at a load, running forward at 20 m/s.
inline SlipInput Slip(double Fz_N, double kappa, double alpha_rad, double gamma_rad = 0.0,
                      double phit_1pm = 0.0) {
  SlipInput in;
  in.Fz_N = Fz_N;
  in.kappa = kappa;
  in.alpha_rad = alpha_rad;
  in.gamma_rad = gamma_rad;
  in.phit_1pm = phit_1pm;
  in.vx_mps = 20.0;
  return MakeSteadyState(in);
}

inline bool AllFinite(const ForceOutput& o) {
  const double v[] = {o.Fx_N, o.Fy_N, o.Fz_N, o.Mx_Nm, o.My_Nm, o.Mz_Nm, o.extras.Re_m,
                      o.extras.Rl_m, o.extras.rho_m, o.extras.contact_length_m,
                      o.extras.trail_m, o.extras.mu_x, o.extras.mu_y, o.extras.Kxk_N,
                      o.extras.Kya_Nprad, o.extras.sigma_x_m, o.extras.sigma_y_m,
                      o.extras.kappa_sat, o.extras.alpha_sat_rad};
  for (const double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

constexpr double kDeg = 0.017453292519943295;

}  // namespace rtire::test
