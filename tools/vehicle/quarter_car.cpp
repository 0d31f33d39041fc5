#include "vehicle/quarter_car.h"

#include <cmath>

#include "vehicle/tyre_step.h"

namespace rtire::vehicle {
namespace {

double Load(const Model& m, double pen_m, double pen_rate_mps) {
  SlipInput in{};
  return static_cast<double>(VerticalForce(m, pen_m, pen_rate_mps, in));
}

}  // namespace

Status QuarterCar::Configure(const VehicleParams& p, const Model& file_tyre, Dt dt, double gravity_mps2) noexcept {
  if (!p.has_suspension) return Status::kInvalidArgument;
  p_ = p;
  dt_s_ = static_cast<double>(dt.ns) * 1e-9;
  Model tyre = file_tyre;
  (void)MountOnSide(tyre, kSide);
  TireConfig tc;
  tc.transient = false;
  if (const Status st = tyre_.Configure(tyre, tc, dt); st != Status::kOk) return st;
  Fz_static_N_ = (p.sprung_mass_kg + p.unsprung_mass_kg) * gravity_mps2;
  // Static penetration by bisection on the monotone vertical law (Configure only).
  double lo = 0, hi = 0.5 * Geometry(tyre).R0_m;
  if (!(Load(tyre, hi, 0) > Fz_static_N_)) return Status::kInvalidArgument;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (Load(tyre, mid, 0) < Fz_static_N_ ? lo : hi) = mid;
  }
  pen0_m_ = 0.5 * (lo + hi);
  const double h = 1e-6;
  kt_Npm_ = (Load(tyre, pen0_m_ + h, 0) - Load(tyre, pen0_m_ - h, 0)) / (2 * h);
  ct_Nspm_ = static_cast<double>(Geometry(tyre).Cz_Nspm);
  Reset();
  return Status::kOk;
}

void QuarterCar::Reset() noexcept {
  tyre_.Reset();
  s_ = QuarterCarState{};
  s_.tyre = tyre_.state();
  out_ = VehicleOutput{};
}

const VehicleOutput& QuarterCar::Step(double road_z_m, double road_vz_mps) noexcept {
  const double zr = std::isfinite(road_z_m) ? road_z_m : 0.0;
  const double vr = std::isfinite(road_vz_mps) ? road_vz_mps : 0.0;
  SlipLevelInput si;
  si.use_penetration = true;
  si.pen_m = pen0_m_ + zr - s_.zu_m;
  si.pen_rate_mps = vr - s_.vu_mps;
  si.vx_mps = 20;  // rolling, so that no low-speed regime is active; the slips are zero
  const StepOutput& o = StepTyreSlip(tyre_, si);
  const double Fz = o.contact.Fz_N;
  const double Fs = p_.spring_Npm * (s_.zu_m - s_.zs_m) + p_.damper_Nspm * (s_.vu_mps - s_.vs_mps);
  s_.vs_mps += dt_s_ * Fs / p_.sprung_mass_kg;
  s_.vu_mps += dt_s_ * (-Fs + Fz - Fz_static_N_) / p_.unsprung_mass_kg;
  s_.zs_m += dt_s_ * s_.vs_mps;
  s_.zu_m += dt_s_ * s_.vu_mps;
  ++s_.tick;
  s_.tyre = tyre_.state();
  out_ = VehicleOutput{};
  out_.wheel[kFL].fz_N = Fz;
  out_.health = o.health;
  return out_;
}

QuarterCarResponse QuarterCarTransfer(double ms, double mu, double k, double c, double kt, double ct, double omega) {
  const std::complex<double> s(0, omega);
  const std::complex<double> m11 = ms * s * s + c * s + k, m12 = -(c * s + k);
  const std::complex<double> m22 = mu * s * s + (c + ct) * s + k + kt;
  const std::complex<double> det = m11 * m22 - m12 * m12;
  const std::complex<double> road = ct * s + kt;
  QuarterCarResponse r;
  r.upright = m11 * road / det;
  r.body = -m12 * road / det;
  return r;
}

}  // namespace rtire::vehicle
