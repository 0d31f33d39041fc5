#include "vehicle/single_track.h"

#include <cmath>

#include "rtire/rmath.h"
#include "vehicle/tyre_step.h"

namespace rtire::vehicle {

Status SingleTrack::Configure(const VehicleParams& p, const CornerTyres& tyres, const SingleTrackConfig& c,
                              Dt dt) noexcept {
  if (!(c.speed_mps > 0) || !(p.mass_kg > 0) || !(p.wheelbase_m > p.cg_to_front_m) || !(p.cg_to_front_m > 0))
    return Status::kInvalidArgument;
  p_ = p;
  c_ = c;
  dt_s_ = static_cast<double>(dt.ns) * 1e-9;
  TireConfig tc;
  tc.transient = c.transient;
  tc.diagnostics = kDiagSlips;  // the wheel samples record the slips
  const double L = p.wheelbase_m;
  for (int i = 0; i < kWheels; ++i) {
    const bool is_front = i < 2;
    Model m = tyres.wheel[i];
    (void)MountOnSide(m, WheelSide(i));  // already mounted by MountCorners; idempotent
    if (const Status st = tyre_[i].Configure(m, tc, dt); st != Status::kOk) return st;
    const double axle_share = is_front ? p.cg_to_rear_m() / L : p.cg_to_front_m / L;
    const double Fz_N = 0.5 * p.mass_kg * c.gravity_mps2 * axle_share;
    const RuntimeProperties rp = ZeroSlipProperties(m, Fz_N, 0, c.speed_mps, c.speed_mps / Geometry(m).R0_m, 0, 1);
    Re_m_[i] = rp.Re_m > 0 ? rp.Re_m : Geometry(m).R0_m;
  }
  Reset();
  return Status::kOk;
}

void SingleTrack::Reset() noexcept {
  for (Tire& t : tyre_) t.Reset();
  s_ = SingleTrackState{};
  s_.vx_mps = c_.speed_mps;
  for (int i = 0; i < kWheels; ++i) s_.tyre[i] = tyre_[i].state();
  out_ = VehicleOutput{};
}

void SingleTrack::Restore(const SingleTrackState& s) noexcept {
  s_ = s;
  for (int i = 0; i < kWheels; ++i) tyre_[i].Restore(s.tyre[i]);
}

const VehicleOutput& SingleTrack::Step(const SingleTrackInput& in) noexcept {
  const double a = p_.cg_to_front_m, b = p_.cg_to_rear_m(), L = p_.wheelbase_m, m = p_.mass_kg;
  const double delta = std::isfinite(in.steer_rad) ? in.steer_rad : 0.0;
  const double ax_cmd = std::isfinite(in.ax_mps2) ? in.ax_mps2 : 0.0;
  const double vx = s_.vx_mps, vy = s_.vy_mps, r = s_.yaw_rate_radps;
  double sin_d = 0, cos_d = 1;
  if (!c_.linear_slip) rmath::SinCos(delta, sin_d, cos_d);

  // Axle loads: static plus the longitudinal transfer of the prescribed acceleration.
  const double transfer_N = m * ax_cmd * p_.cg_height_m / L;
  const double Fz_axle_N[2] = {m * c_.gravity_mps2 * b / L - transfer_N, m * c_.gravity_mps2 * a / L + transfer_N};

  // Contact-point velocities in each wheel's frame.
  const double vy_front = vy + a * r, vy_rear = vy - b * r;
  const double vxw[2] = {vx * cos_d + vy_front * sin_d, vx};
  const double vyw[2] = {-vx * sin_d + vy_front * cos_d, vy_rear};
  double alpha[2];
  if (c_.linear_slip) {
    alpha[0] = vy_front / vx - delta;
    alpha[1] = vy_rear / vx;
  } else {
    for (int k = 0; k < 2; ++k) alpha[k] = rmath::Atan(vyw[k] / std::fmax(std::fabs(vxw[k]), 1e-3));
  }

  out_.health = Health{};
  double Fx_axle[2] = {0, 0}, Fy_axle[2] = {0, 0};
  for (int i = 0; i < kWheels; ++i) {
    const int k = i < 2 ? 0 : 1;
    SlipLevelInput si;
    si.Fz_N = 0.5 * std::fmax(Fz_axle_N[k], 0.0);
    si.alpha_rad = alpha[k];
    si.vx_mps = vxw[k];
    si.omega_radps = vxw[k] / Re_m_[i];
    const StepOutput& o = StepTyreSlip(tyre_[i], si);
    Fx_axle[k] += o.contact.Fx_N;
    Fy_axle[k] += o.contact.Fy_N;
    const StepDiagnostics& d = tyre_[i].diagnostics();
    out_.wheel[i] = WheelSample{o.contact.Fz_N, o.contact.Fx_N, o.contact.Fy_N, d.kappa, d.alpha_rad, si.omega_radps};
    out_.health.Merge(o.health);
  }

  // Body forces (body frame) and the equations of motion.
  const double Fy_front_body = Fy_axle[0] * cos_d + Fx_axle[0] * sin_d;
  const double Fx_body = Fx_axle[0] * cos_d - Fy_axle[0] * sin_d + Fx_axle[1];
  const double Fy_body = Fy_front_body + Fy_axle[1];
  const double Mz = a * Fy_front_body - b * Fy_axle[1];
  (void)Fx_body;  // the speed is prescribed: the longitudinal balance is not integrated
  const double ay = Fy_body / m;
  const double vy_dot = ay - vx * r;
  const double r_dot = Mz / p_.izz_kgm2;

  s_.vx_mps = vx + dt_s_ * ax_cmd;
  s_.vy_mps = vy + dt_s_ * vy_dot;
  s_.yaw_rate_radps = r + dt_s_ * r_dot;
  s_.yaw_rad += dt_s_ * s_.yaw_rate_radps;
  double sin_psi, cos_psi;
  rmath::SinCos(s_.yaw_rad, sin_psi, cos_psi);
  s_.x_m += dt_s_ * (s_.vx_mps * cos_psi - s_.vy_mps * sin_psi);
  s_.y_m += dt_s_ * (s_.vx_mps * sin_psi + s_.vy_mps * cos_psi);
  ++s_.tick;
  for (int i = 0; i < kWheels; ++i) s_.tyre[i] = tyre_[i].state();

  out_.ax_mps2 = ax_cmd - vy * r;
  out_.ay_mps2 = ay;
  out_.steer_rad = delta;
  return out_;
}

}  // namespace rtire::vehicle
