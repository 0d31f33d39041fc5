// Test-side helpers for the runtime tests: the project's Harty car tyre, wheel inputs for a
// prescribed rolling state, the step-size manoeuvre, a point-mass body on a road, bit-exact
// state comparison.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "rtire/corner.h"
#include "rtire/tire.h"
#include "support/step_record.h"
#include "support/tyres.h"

namespace rtire::test {

inline std::string ProjectTyre(const std::string& name) {
  return std::string(RTIRE_SOURCE_DIR) + "/data/tyres/" + name;
}

/// data/tyres/harty_car.tir (the project's own file: no shared data needed).
inline Model HartyCar() {
  static const std::unique_ptr<LoadedTyre> t = LoadTyreFile(ProjectTyre("harty_car.tir"));
  EXPECT_EQ(t->status, Status::kOk) << "data/tyres/harty_car.tir failed to load: " << t->load.key;
  return t->model;
}

inline Model HartyTg2() {
  static const std::unique_ptr<LoadedTyre> t = LoadTyreFile(ProjectTyre("harty_tg2.tir"));
  EXPECT_EQ(t->status, Status::kOk) << "data/tyres/harty_tg2.tir failed to load: " << t->load.key;
  return t->model;
}

using test_support::StepRecord;

/// `cfg` with every diagnostic group on.
inline TireConfig AllDiagnostics(TireConfig cfg = {}) {
  cfg.diagnostics = kDiagAll;
  return cfg;
}

/// A tyre with the default configuration and the diagnostic groups `diagnostics`.
inline Tire MakeTireWith(const Model& m, std::uint32_t diagnostics) {
  TireConfig cfg;
  cfg.diagnostics = diagnostics;
  Tire t;
  EXPECT_EQ(t.Configure(m, cfg, Dt{1'000'000}), Status::kOk);
  return t;
}

/// A tyre configured with `cfg` and every diagnostic group on (the runtime tests read them).
inline Tire MakeTire(const Model& m, TireConfig cfg = {}, std::int64_t dt_ns = 1'000'000) {
  cfg.diagnostics = kDiagAll;
  Tire t;
  EXPECT_EQ(t.Configure(m, cfg, Dt{dt_ns}), Status::kOk);
  return t;
}

/// Carrier rotated by the inclination gamma about x_E (y_C = (0, cos g, sin g)) and yawed by psi.
inline Mat33 CarrierRotation(double gamma_rad, double psi_rad = 0) {
  const Mat33 Rz = Eigen::AngleAxis<Real>(psi_rad, Vec3::UnitZ()).toRotationMatrix();
  const Mat33 Rx = Eigen::AngleAxis<Real>(gamma_rad, Vec3::UnitX()).toRotationMatrix();
  return Rz * Rx;
}

/// A rolling state on the flat road z = 0: speed V (sign = running direction) along the heading
/// x_E, slip angle alpha, slip kappa (with R_e = loaded radius of Harty, R0 - Fz/Kz), camber gamma,
/// static load Fz (penetration Fz/Kz, no penetration rate).
struct Rolling {
  double V_mps = 20, kappa = 0, alpha_rad = 0, gamma_rad = 0, Fz_N = 4000;
};

inline WheelInput RollingInput(const Model& m, const Rolling& r) {
  const ModelGeometry g = Geometry(m);
  const double rho_m = r.Fz_N / g.Kz_Npm;
  const double Rl_m = g.R0_m - rho_m;
  WheelInput in;
  in.carrier.R_EC = CarrierRotation(r.gamma_rad);
  in.carrier.centre_pos_E_m = Vec3(0, 0, Rl_m * std::cos(r.gamma_rad));
  // Contact-point velocity V (cos a, sin a) in the road plane; the centre moves with it (no
  // carrier rotation, so V_c = v_centre).
  const double vx = r.V_mps * std::cos(r.alpha_rad);
  in.carrier.centre_vel_E_mps = Vec3(vx, std::abs(r.V_mps) * std::sin(r.alpha_rad), 0);
  // kappa = -(V_x - R_e omega)/|V_x|  ->  omega = (V_x + kappa |V_x|)/R_e.
  in.omega_radps = (vx + r.kappa * std::abs(vx)) / Rl_m;
  return in;
}

/// The law's steady state for the same rolling state.
inline ForceOutput SteadyLaw(const Model& m, const Rolling& r) {
  const ModelGeometry g = Geometry(m);
  SlipInput s;
  s.Fz_N = r.Fz_N;
  s.kappa = r.kappa;
  s.alpha_rad = r.alpha_rad;
  s.gamma_rad = r.gamma_rad;
  s.vx_mps = r.V_mps * std::cos(r.alpha_rad);
  s.omega_radps = (s.vx_mps + r.kappa * std::abs(s.vx_mps)) / (g.R0_m - r.Fz_N / g.Kz_Npm);
  s.omega_given = true;  // every law takes the ISO slip, as the runtime gives it
  return Evaluate(m, MakeSteadyState(s));
}

/// F_x, F_y, M_z of a run, one sample every `every` steps.
struct Trace {
  std::vector<double> Fx, Fy, Mz;
};

/// The combined-slip step-size manoeuvre (runtime.md §9): duration_s at 20 m/s on 4 kN, slip
/// angle 5 deg sin(2 pi t), slip ratio 0.1 sin(2 pi t + 1), at the step dt_ns.
inline Trace RunManoeuvre(const Model& m, double duration_s, std::int64_t dt_ns, int every) {
  constexpr double kPi = 3.141592653589793;
  Tire tire = MakeTire(m, TireConfig{}, dt_ns);
  const double dt = static_cast<double>(dt_ns) * 1e-9;
  const int n = static_cast<int>(std::llround(duration_s / dt));
  Trace t;
  StepOutput o;
  for (int i = 0; i < n; ++i) {
    const double time = i * dt;
    Rolling r{20, 0.1 * std::sin(2 * kPi * time + 1), 5 * kPi / 180 * std::sin(2 * kPi * time), 0, 4000};
    EXPECT_EQ(tire.Step(RollingInput(m, r), o), StepStatus::kAccepted);
    if (i % every == 0) {
      t.Fx.push_back(o.contact.Fx_N);
      t.Fy.push_back(o.contact.Fy_N);
      t.Mz.push_back(o.contact.Mz_Nm);
    }
  }
  return t;
}

/// RMS of a - ref over the peak |ref|.
inline double RmsOfPeak(const std::vector<double>& a, const std::vector<double>& ref) {
  double se = 0, peak = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    se += (a[i] - ref[i]) * (a[i] - ref[i]);
    peak = std::max(peak, std::abs(ref[i]));
  }
  return std::sqrt(se / static_cast<double>(ref.size())) / peak;
}

/// Every bound of InputLimits, for tests that go through them one by one.
using SlipBound = Real InputLimits::*;
inline constexpr SlipBound kSlipBounds[] = {
    &InputLimits::Fz_max_N,        &InputLimits::kappa_max,   &InputLimits::alpha_max_rad,
    &InputLimits::gamma_max_rad,   &InputLimits::phit_max_1pm, &InputLimits::vx_max_mps,
    &InputLimits::omega_max_radps, &InputLimits::p_max_pa,    &InputLimits::mu_road_max,
    &InputLimits::pen_rate_max_mps};

/// The model as the step evaluates it: the law's own low-speed model off (only the Magic Formula
/// has one; tire.h Configure).
inline Model AsTheStepEvaluatesIt(Model m) {
  if (m.kind == KindOf<mf::Params>()) m.mf.options.low_speed_model = false;
  return m;
}

/// The law's input a step reports (StepOutput: as given to the law), with the spin rate,
/// pressure and road friction of the step's input: what the law's checked entry is compared on.
inline SlipInput LawInputOf(const StepRecord& o, Real omega_radps, Real p_pa, Real mu_road) {
  SlipInput s;
  s.Fz_N = o.contact.Fz_N;
  s.kappa = o.kappa;
  s.alpha_rad = o.alpha_rad;
  s.gamma_rad = o.gamma_rad;
  s.phit_1pm = o.phit_1pm;
  s.vx_mps = o.vx_mps;
  s.omega_radps = omega_radps;
  s.omega_given = true;
  s.p_pa = p_pa;
  s.mu_road = mu_road;
  s.kappa_t = o.kappa_t;
  s.alpha_t_rad = o.alpha_t_rad;
  s.pen_rate_mps = o.rho_dot_mps;
  return s;
}

inline bool BitEqual(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline bool BitEqual(const TireState& a, const TireState& b) {
  const HeldWrench &x = a.held, &y = b.held;
  bool eq = a.tick == b.tick && BitEqual(a.defl.u_m, b.defl.u_m) && BitEqual(a.defl.v_m, b.defl.v_m) &&
            a.in_contact == b.in_contact && BitEqual(x.Fx_N, y.Fx_N) && BitEqual(x.Fy_N, y.Fy_N) &&
            BitEqual(x.Fz_N, y.Fz_N) && BitEqual(x.Mx_Nm, y.Mx_Nm) && BitEqual(x.My_Nm, y.My_Nm) &&
            BitEqual(x.Mz_Nm, y.Mz_Nm);
  for (int i = 0; i < 3; ++i)
    eq = eq && BitEqual(x.F_E_N[i], y.F_E_N[i]) && BitEqual(x.M_E_Nm[i], y.M_E_Nm[i]);
  return eq;
}

inline bool OutputFinite(const StepOutput& o) {
  const ContactWrench& c = o.contact;
  return std::isfinite(c.Fx_N) && std::isfinite(c.Fy_N) && std::isfinite(c.Fz_N) &&
         std::isfinite(c.Mx_Nm) && std::isfinite(c.My_Nm) && std::isfinite(c.Mz_Nm) &&
         o.centre.F_E_N.allFinite() && o.centre.M_E_Nm.allFinite() && std::isfinite(o.Re_m) &&
         std::isfinite(o.Rl_m);
}

/// The output and every diagnostic finite.
inline bool OutputFinite(const StepRecord& o) {
  return OutputFinite(static_cast<const StepOutput&>(o)) && o.P_E_m.allFinite() && o.R_EW.allFinite() &&
         std::isfinite(o.kappa) && std::isfinite(o.alpha_rad) && std::isfinite(o.kappa_t) &&
         std::isfinite(o.alpha_t_rad) && std::isfinite(o.rho_m) && std::isfinite(o.dFx_domega_Nsprad) &&
         std::isfinite(o.vsx_mps) && std::isfinite(o.vsy_mps);
}

/// A point mass carried by one corner on a road (test-side "vehicle"): semi-implicit Euler in
/// E, no rotation. The carrier is level (y_C = y_E) and heads along +x_E.
struct PointMassCorner {
  Corner corner;
  double mass_kg = 400;
  double g_mps2 = 9.80665;
  Vec3 pos_E_m = Vec3::Zero();
  Vec3 vel_E_mps = Vec3::Zero();
  double dt_s = 1e-3;

  void Place(const RoadPlane& road, double along_m) {
    // Centre at static equilibrium along the normal: distance R0 - m g cos(theta)/Kz.
    const Model& m = corner.tire().model();
    const ModelGeometry g = Geometry(m);
    const Vec3 n = RoadNormal(road);
    // Static deflection of the model's own vertical law (bisection: MF's is not linear).
    const double load_N = mass_kg * g_mps2 * n.z();
    double lo = 0, hi = 0.5 * g.R0_m;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (VerticalForce(m, mid, 0, SlipInput{}) < load_N ? lo : hi) = mid;
    }
    const double rho0 = 0.5 * (lo + hi);
    const Vec3 dir = Vec3(std::cos(road.heading_rad), std::sin(road.heading_rad), 0);
    const RoadSample s = SampleRoad(road, along_m * dir);
    pos_E_m = s.point_E_m + (g.R0_m - rho0) * n;
    vel_E_mps.setZero();
  }

  CornerOutput Step(double drive_Nm, double brake_Nm, const RoadPlane* road = nullptr) {
    CornerInput in;
    in.wheel.carrier.centre_pos_E_m = pos_E_m;
    in.wheel.carrier.centre_vel_E_mps = vel_E_mps;
    if (road != nullptr) {
      in.wheel.road_given = true;
      in.wheel.road = SampleRoad(*road, pos_E_m);
    }
    in.drive_torque_Nm = drive_Nm;
    in.brake_torque_Nm = brake_Nm;
    EXPECT_EQ(corner.Step(in), StepStatus::kAccepted);
    const CornerOutput out = corner.output();
    const Vec3 F = out.tire.centre.F_E_N + Vec3(0, 0, -mass_kg * g_mps2);
    vel_E_mps += dt_s * F / mass_kg;
    pos_E_m += dt_s * vel_E_mps;
    return out;
  }
};

}  // namespace rtire::test
