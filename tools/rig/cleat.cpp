#include "rig/cleat.h"

#include <algorithm>
#include <cmath>

#include "rtire/tire.h"

namespace rtire::rig {
namespace {

// One step at rest, the wheel centre at axle_z_m over a flat road at road_z_m: its F_z, N
// (negative when the step is not accepted).
double RestLoad(const Model& model, double axle_z_m, double road_z_m) {
  Tire tire;
  TireConfig cfg;
  cfg.road = FlatRoad(static_cast<Real>(road_z_m));
  if (tire.Configure(model, cfg, Dt{1'000'000}) != Status::kOk) return -1;
  WheelInput in;
  in.carrier.centre_pos_E_m = Vec3(0, 0, static_cast<Real>(axle_z_m));
  StepOutput out;
  if (tire.Step(in, out) != StepStatus::kAccepted) return -1;
  return static_cast<double>(out.contact.Fz_N);
}

}  // namespace

bool StaticAxleHeight(const Model& model, double load_N, double road_z_m, double& axle_z_m) {
  const double r0 = static_cast<double>(Geometry(model).R0_m);
  double lo = 0, hi = 0.5 * r0;  // penetration, m
  if (!(RestLoad(model, road_z_m + r0 - hi, road_z_m) >= load_N)) return false;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (RestLoad(model, road_z_m + r0 - mid, road_z_m) < load_N ? lo : hi) = mid;
  }
  axle_z_m = road_z_m + r0 - 0.5 * (lo + hi);
  return true;
}

double WidthAbove(const std::vector<CleatSample>& samples, double threshold_N) {
  double width = 0;
  for (std::size_t k = 0; k + 1 < samples.size(); ++k)
    if (samples[k].Fz_N > threshold_N) width += samples[k + 1].x_m - samples[k].x_m;
  return width;
}

CleatRun RunCleat(const Model& model, const roads::ContactSetup& contact, const roads::Road& road,
                  const CleatPath& path, double speed_mps) {
  CleatRun r;
  Tire tire;
  TireConfig cfg;
  cfg.diagnostics = kDiagContact;  // the penetration
  const auto dt_ns = static_cast<std::int64_t>(std::llround(path.dt_s * 1e9));
  if (tire.Configure(model, cfg, Dt{dt_ns}) != Status::kOk) {
    r.all_accepted = false;
    return r;
  }
  const double r0 = static_cast<double>(Geometry(model).R0_m);
  roads::GridHint hint;
  double re_m = r0;  // the previous step's effective rolling radius: the wheel rolls freely
  const long n = static_cast<long>(std::floor((path.x_to_m - path.x_from_m) / (speed_mps * path.dt_s)));
  r.samples.reserve(static_cast<std::size_t>(n + 1));
  for (long k = 0; k <= n; ++k) {
    const double t = path.dt_s * static_cast<double>(k);
    WheelInput in;
    in.carrier.centre_pos_E_m = Vec3(static_cast<Real>(path.x_from_m + speed_mps * t), static_cast<Real>(path.y_m),
                                     static_cast<Real>(path.axle_z_m));
    in.carrier.centre_vel_E_mps = Vec3(static_cast<Real>(speed_mps), 0, 0);
    in.omega_radps = static_cast<Real>(speed_mps / re_m);
    in.road_given = true;
    StepOutput out;
    StepDiagnostics diag;
    const bool sampled = roads::SampleContact(contact, road, in.carrier.centre_pos_E_m, in.carrier.R_EC.col(1), hint,
                                              in.road) == Status::kOk;
    if (!sampled || tire.Step(in, out, diag) != StepStatus::kAccepted) r.all_accepted = false;
    if (out.Re_m > 0) re_m = static_cast<double>(out.Re_m);
    CleatSample s;
    s.t_s = t;
    s.x_m = static_cast<double>(in.carrier.centre_pos_E_m.x());
    s.Fz_N = static_cast<double>(out.contact.Fz_N);
    s.Fx_N = static_cast<double>(out.contact.Fx_N);
    s.rho_m = static_cast<double>(diag.rho_m);
    r.finite = r.finite && std::isfinite(s.Fz_N) && std::isfinite(s.Fx_N) && std::isfinite(s.rho_m);
    r.peak_Fz_N = std::max(r.peak_Fz_N, s.Fz_N);
    r.peak_abs_Fx_N = std::max(r.peak_abs_Fx_N, std::abs(s.Fx_N));
    r.max_rho_m = std::max(r.max_rho_m, s.rho_m);
    r.samples.push_back(s);
  }
  if (!r.samples.empty()) r.static_Fz_N = r.samples.front().Fz_N;
  r.rise_width_m = WidthAbove(r.samples, r.static_Fz_N + 0.1 * (r.peak_Fz_N - r.static_Fz_N));
  return r;
}

}  // namespace rtire::rig
