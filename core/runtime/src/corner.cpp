// Corner: wheel spin with inertia, Coulomb brake with static hold, optional vertical DOF
// (runtime.md §6). Semi-implicit: the spin equation is linearised in omega with the Tire's
// dF_x/domega, so the stiff low-speed slip mode is integrated stably at any speed.
#include "rtire/corner.h"

#include <algorithm>
#include <cmath>

namespace rtire {
namespace {

constexpr Real kTorqueMax_Nm = Real(1e6);  // |drive|, |brake| beyond this: absurd input
constexpr Real kForceMax_N = Real(1e7);    // |susp_force| beyond this: absurd input

bool Finite(Real v) noexcept { return std::isfinite(v); }

}  // namespace

Status Corner::Configure(const Model& model, const TireConfig& config, const CornerParams& p,
                         Dt dt) noexcept {
  configured_ = false;
  const bool finite = Finite(p.spin_inertia_kgm2) && Finite(p.mass_kg) &&
                      Finite(p.susp_stiffness_Npm) && Finite(p.susp_damping_Nspm) &&
                      Finite(p.gravity_mps2);
  if (!finite || !(p.spin_inertia_kgm2 > 0) || p.susp_stiffness_Npm < 0 ||
      p.susp_damping_Nspm < 0 || p.gravity_mps2 < 0 || (p.vertical_dof && !(p.mass_kg > 0)))
    return Status::kInvalidArgument;
  TireConfig tire_config = config;
  // The semi-implicit spin step needs dF_x/domega and the contact frame and point (its lever).
  tire_config.diagnostics |= kDiagContact | kDiagSpinLinearisation;
  const Status s = tire_.Configure(model, tire_config, dt);
  if (s != Status::kOk) return s;
  params_ = p;
  dt_s_ = dt.s();
  configured_ = true;
  Reset();
  return Status::kOk;
}

void Corner::Reset(Real omega_radps, Real z_m, Real vz_mps) noexcept {
  tire_.Reset();
  omega_radps_ = Finite(omega_radps) ? omega_radps : Real(0);
  z_m_ = Finite(z_m) ? z_m : Real(0);
  vz_mps_ = Finite(vz_mps) ? vz_mps : Real(0);
  out_ = CornerOutput{};
}

CornerState Corner::state() const noexcept {
  CornerState s;
  s.tire = tire_.state();
  s.omega_radps = omega_radps_;
  s.z_m = z_m_;
  s.vz_mps = vz_mps_;
  return s;
}

void Corner::Restore(const CornerState& s) noexcept {
  tire_.Restore(s.tire);
  omega_radps_ = s.omega_radps;
  z_m_ = s.z_m;
  vz_mps_ = s.vz_mps;
}

StepStatus Corner::Step(const CornerInput& in) noexcept { return Step(in, out_); }

StepStatus Corner::Step(const CornerInput& in, CornerOutput& out) noexcept { return Advance(in, nullptr, out); }

StepStatus Corner::Step(const CornerInput& in, RoadContact& road, CornerOutput& out) noexcept {
  return Advance(in, &road, out);
}

StepStatus Corner::Advance(const CornerInput& in, RoadContact* road, CornerOutput& out) noexcept {
  out = CornerOutput{};
  out.omega_radps = omega_radps_;
  out.z_m = z_m_;
  out.vz_mps = vz_mps_;
  if (!configured_) return StepStatus::kUnconfigured;
  const bool finite = Finite(in.drive_torque_Nm) && Finite(in.brake_torque_Nm) && Finite(in.susp_force_N);
  if (!finite || std::abs(in.drive_torque_Nm) > kTorqueMax_Nm ||
      std::abs(in.brake_torque_Nm) > kTorqueMax_Nm || std::abs(in.susp_force_N) > kForceMax_N) {
    HeldStepOutput(tire_.state(), finite ? Health{} : Health{Health::kNonFiniteInput}, out.tire);
    out.health = out.tire.health;
    return StepStatus::kRejectedHeld;  // nothing applied: state untouched
  }

  WheelInput w = in.wheel;
  w.omega_radps = omega_radps_;
  const Real z_mount_m = w.carrier.centre_pos_E_m.z();
  const Real vz_mount_mps = w.carrier.centre_vel_E_mps.z();
  if (params_.vertical_dof) {
    w.carrier.centre_pos_E_m.z() = z_m_;
    w.carrier.centre_vel_E_mps.z() = vz_mps_;
  }
  out.tire_input = w;
  const TireState tire_before = tire_.state();  // restored if the spin or height diverges
  const StepStatus tyre_status = road != nullptr ? tire_.Step(w, *road, out.tire) : tire_.Step(w, out.tire);
  const StepOutput& t = out.tire;
  const StepDiagnostics& d = tire_.diagnostics();  // the contact frame and point, dF_x/domega
  out.health = t.health;
  if (tyre_status != StepStatus::kAccepted) return tyre_status;  // nothing moves

  // Spin: I domega/dt = T_drive + T_tyre - T_friction. T_tyre is the tyre's moment about +y_C
  // at the centre without the rolling-resistance part; M_y acts as Coulomb resistance.
  const Vec3 y_C = in.wheel.carrier.R_EC.col(1).normalized();
  const Vec3 y_W = d.R_EW.col(1);
  const Real T_rr_Nm = t.contact.My_Nm * y_W.dot(y_C);
  const Real T_tyre_Nm = t.centre.M_E_Nm.dot(y_C) - T_rr_Nm;
  // dT_tyre/domega = L dF_x/domega with the lever L = ((P - centre) × x_W) · y_C (= -R_l, disc);
  // on the ring the step's own derivative of the centre moment (the wind-up damper and spring).
  const Vec3 r = d.P_E_m - w.carrier.centre_pos_E_m;
  const Real lever_m = r.cross(Vec3(d.R_EW.col(0))).dot(y_C);
  const Real D_Nms = tire_.ring().active ? std::max(-d.dTy_domega_Nmsprad, Real(0))
                                         : std::max(-lever_m * d.dFx_domega_Nsprad, Real(0));
  const Real I_eff = params_.spin_inertia_kgm2 + dt_s_ * D_Nms;
  const Real T_free_Nm = in.drive_torque_Nm + T_tyre_Nm;
  const Real T_cap_Nm = std::max(in.brake_torque_Nm, Real(0)) + std::abs(T_rr_Nm);
  // Friction torque that would stop the wheel exactly within this step.
  const Real T_req_Nm = T_free_Nm + omega_radps_ * I_eff / dt_s_;
  Real T_fric_Nm = 0;
  Real omega_next = 0;
  if (std::abs(T_req_Nm) <= T_cap_Nm) {
    T_fric_Nm = T_req_Nm;  // static hold: exactly at rest
    omega_next = 0;
    out.holding = true;
  } else {
    T_fric_Nm = std::copysign(T_cap_Nm, T_req_Nm);
    omega_next = omega_radps_ + dt_s_ * (T_free_Nm - T_fric_Nm) / I_eff;
  }
  out.brake_torque_Nm = T_fric_Nm;
  out.tyre_torque_Nm = -T_tyre_Nm;

  // Vertical DOF: semi-implicit Euler, the suspension damper implicit.
  Real z_next = z_m_, vz_next = vz_mps_;
  if (params_.vertical_dof) {
    const Real m = params_.mass_kg;
    const Real c = params_.susp_damping_Nspm;
    const Real F_N = in.susp_force_N - params_.susp_stiffness_Npm * (z_m_ - z_mount_m) +
                     c * vz_mount_mps + t.centre.F_E_N.z() - m * params_.gravity_mps2;
    vz_next = (m * vz_mps_ + dt_s_ * F_N) / (m + dt_s_ * c);
    z_next = z_m_ + dt_s_ * vz_next;
  }
  if (!Finite(omega_next) || !Finite(z_next) || !Finite(vz_next)) {
    // Never store a non-finite value: spin, height and the tyre's state stay as they were.
    tire_.Restore(tire_before);
    HeldStepOutput(tire_before, Health{Health::kUnstable}, out.tire);
    out.health = out.tire.health;
    out.brake_torque_Nm = 0;
    out.holding = false;
    out.tyre_torque_Nm = 0;
    return StepStatus::kRejectedHeld;
  }
  omega_radps_ = omega_next;
  z_m_ = z_next;
  vz_mps_ = vz_next;
  out.omega_radps = omega_next;
  out.z_m = z_next;
  out.vz_mps = vz_next;
  return StepStatus::kAccepted;
}

}  // namespace rtire
