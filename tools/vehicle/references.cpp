#include "vehicle/references.h"

#include <cmath>

#include "vehicle/drive_common.h"
#include "vehicle/tyre_step.h"

namespace rtire::vehicle {

LinearRef Linearise(const VehicleParams& p, const Model& front, const Model& rear, double V) {
  const double L = p.wheelbase_m, a = p.cg_to_front_m, b = p.cg_to_rear_m();
  const double Fzf = 0.5 * p.mass_kg * kG * b / L, Fzr = 0.5 * p.mass_kg * kG * a / L;
  const double Cf = 2 * std::fabs(ZeroSlipProperties(front, Fzf, 0, V, V / Geometry(front).R0_m, 0, 1).Kya_Nprad);
  const double Cr = 2 * std::fabs(ZeroSlipProperties(rear, Fzr, 0, V, V / Geometry(rear).R0_m, 0, 1).Kya_Nprad);
  return LinearRef{Cf, Cr, p.mass_kg / L * (b / Cf - a / Cr)};
}

double RollingResistanceCoefficient(const Model& tyre) {
  Tire t;
  TireConfig cfg;
  cfg.transient = false;
  if (t.Configure(tyre, cfg, Dt{}) != Status::kOk) return 0;
  SlipLevelInput in;
  in.Fz_N = 3000;
  in.vx_mps = 20;
  in.omega_radps = 20 / Geometry(tyre).R0_m;
  const StepOutput& so = StepTyreSlip(t, in);
  return std::fabs(so.contact.My_Nm) / (in.Fz_N * static_cast<double>(Geometry(tyre).R0_m));
}

void PeakSlip(const Model& tyre, double Fz_N, double& kappa_peak, double& mu_peak) {
  Tire t;
  TireConfig tc;
  tc.transient = false;
  kappa_peak = 0;
  mu_peak = 0;
  if (t.Configure(tyre, tc, Dt{}) != Status::kOk) return;
  double best = -1;
  for (int i = 5; i <= 600; ++i) {
    SlipLevelInput in;
    in.Fz_N = Fz_N;
    in.kappa = 0.001 * i;
    in.vx_mps = 20;
    in.omega_radps = 20 * (1 + in.kappa) / Geometry(tyre).R0_m;
    const double Fx = StepTyreSlip(t, in).contact.Fx_N;
    if (Fx > best) {
      best = Fx;
      kappa_peak = in.kappa;
    }
  }
  mu_peak = best / Fz_N;
}

double MuTable::At(double Fz_N) const {
  if (Fz_N <= Fz_N_[0]) return mu_[0];
  for (int i = 1; i < kPoints; ++i)
    if (Fz_N <= Fz_N_[i]) {
      const double w = (Fz_N - Fz_N_[i - 1]) / (Fz_N_[i] - Fz_N_[i - 1]);
      return mu_[i - 1] + w * (mu_[i] - mu_[i - 1]);
    }
  return mu_[kPoints - 1];
}

MuTable MuTable::Of(const Model& tyre, double Fz_lo_N, double Fz_hi_N) {
  MuTable t;
  for (int i = 0; i < kPoints; ++i) {
    t.Fz_N_[i] = Fz_lo_N + (Fz_hi_N - Fz_lo_N) * i / (kPoints - 1);
    double kappa;
    PeakSlip(tyre, t.Fz_N_[i], kappa, t.mu_[i]);
  }
  return t;
}

double HandCalcAccelerate(const VehicleParams& p, const MuTable& mu_front, const MuTable& mu_rear, double f_rr,
                          double R_m, double V_from_mps, double V_target_mps) {
  const double m = p.mass_kg, W = m * kG, L = p.wheelbase_m, h = p.cg_height_m;
  const double Wf = W * p.cg_to_rear_m() / L, Wr = W * p.cg_to_front_m / L;
  const bool front = p.driven != Driven::kRear, rear = p.driven != Driven::kFront;
  auto accel = [&](double V) {
    const double q = 0.5 * p.air_density_kgpm3 * p.aero_area_m2 * V * V;
    // Grip limit: each driven wheel at its peak friction mu(F_z) F_z, the axle loads with the
    // weight transfer W_t = h F / L of the tractive force F itself (a fixed point).
    double grip = 0, Ff = 0, Fr = 0;
    for (int it = 0; it < 60; ++it) {
      Ff = Wf + q * p.cl_front - h * grip / L;
      Fr = Wr + q * p.cl_rear + h * grip / L;
      grip = (front ? Ff * mu_front.At(0.5 * Ff) : 0.0) + (rear ? Fr * mu_rear.At(0.5 * Fr) : 0.0);
    }
    double F = std::fmin(grip, p.max_wheel_torque_Nm / R_m);
    if (V > 0) F = std::fmin(F, p.max_power_W / V);
    const double non_driven = (front ? 0.0 : Ff) + (rear ? 0.0 : Fr);
    // The non-driven wheels' spin inertia as an equivalent mass (the driven wheels' is carried
    // by the drive torque; their tyre force is the grip limit either way).
    const double m_eff = m + (front ? 0 : 2) * p.wheel_inertia_kgm2 / (R_m * R_m) +
                         (rear ? 0 : 2) * p.wheel_inertia_kgm2 / (R_m * R_m);
    return (F - q * p.cd - f_rr * non_driven) / m_eff;
  };
  // t = integral of dV / a(V), Simpson's rule over 2000 intervals.
  const int n = 2000;
  const double dV = (V_target_mps - V_from_mps) / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double a = accel(V_from_mps + i * dV);
    if (!(a > 0)) return -1;
    sum += (i == 0 || i == n ? 1.0 : i % 2 == 1 ? 4.0 : 2.0) / a;
  }
  return sum * dV / 3;
}

}  // namespace rtire::vehicle
