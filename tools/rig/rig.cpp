// The virtual tyre test rig: carriage, guide (vertical DOF with anti angle), yaw/roll, spin.
#include "rig/rig.h"

#include <algorithm>
#include <cmath>

#include "rtire/csv_io.h"

namespace rtire::rig {
namespace {

bool Finite(Real v) noexcept { return std::isfinite(v); }

// Slope of a ramp at t (0 outside the ramp), 1/s.
Real RampRate(const Ramp& r, Real t_s) noexcept {
  if (!(r.t1_s > r.t0_s) || t_s < r.t0_s || t_s >= r.t1_s) return 0;
  return (r.v1 - r.v0) / (r.t1_s - r.t0_s);
}

Mat33 CarrierRotation(Real psi_rad, Real gamma_rad) noexcept {
  const Real cp = std::cos(psi_rad), sp = std::sin(psi_rad);
  const Real cg = std::cos(gamma_rad), sg = std::sin(gamma_rad);
  Mat33 Rz, Rx;
  Rz << cp, -sp, 0, sp, cp, 0, 0, 0, 1;
  Rx << 1, 0, 0, 0, cg, -sg, 0, sg, cg;
  return Rz * Rx;
}

// Yaw of the rig that gives the tyre the commanded slip angle: tan(alpha) = -sign(V) tan(psi).
Real YawFor(Real alpha_rad, Real speed_mps) noexcept {
  return speed_mps < 0 ? alpha_rad : Real(0) - alpha_rad;  // 0 - x: no negative zero in the CSV
}

}  // namespace

Real Ramp::At(Real t_s) const noexcept {
  if (t_s <= t0_s) return v0;
  if (!(t1_s > t0_s) || t_s >= t1_s) return v1;
  return v0 + (v1 - v0) * (t_s - t0_s) / (t1_s - t0_s);
}

const char* SpinModeName(SpinMode m) noexcept {
  switch (m) {
    case SpinMode::kFree: return "free";
    case SpinMode::kOverspeed: return "overspeed";
    case SpinMode::kStationary: return "stationary";
    case SpinMode::kTorque: return "torque";
  }
  return "?";
}

const char* RunStatusName(RunStatus s) noexcept {
  switch (s) {
    case RunStatus::kOk: return "ok";
    case RunStatus::kUnstable: return "unstable";
    case RunStatus::kConfigError: return "config-error";
  }
  return "?";
}

Status Rig::Configure(const TyreSetup& tyre, const RigSetup& setup, Dt dt) noexcept {
  const bool finite = Finite(setup.speed_mps) && Finite(setup.mass_kg) && Finite(setup.anti_rad) &&
                      Finite(setup.drop_m) && Finite(setup.damping_zeta) && Finite(setup.gravity_mps2);
  if (!finite || !(setup.mass_kg > 0) || setup.drop_m < 0 || setup.damping_zeta < 0 ||
      !(std::abs(setup.anti_rad) < Real(1.4)) || dt.ns <= 0)
    return Status::kInvalidArgument;
  CornerParams cp;
  cp.spin_inertia_kgm2 = setup.spin_inertia_kgm2;
  cp.vertical_dof = false;  // the rig integrates its own guide (with the anti angle)
  cp.gravity_mps2 = setup.gravity_mps2;
  TireConfig tire_config = tyre.config;
  // The samples record the kinematics, the slips and extras.mu_x and mu_y.
  tire_config.diagnostics |= kDiagContact | kDiagSlips | kDiagLawExtras;
  const Status s = corner_.Configure(tyre.model, tire_config, cp, dt);
  if (s != Status::kOk) return s;
  setup_ = setup;
  dt_ = dt;
  dt_s_ = dt.s();
  const ModelGeometry g = Geometry(tyre.model);
  const Real W_N = dead_load_N();
  c_guide_Nspm_ = setup.damping_zeta * Real(2) * std::sqrt(g.Kz_Npm * setup.mass_kg);
  // Start: the wheel centre at the height giving the static deflection (or the drop gap).
  const Real rho_static_m = W_N / g.Kz_Npm;
  const Real rho0_m = setup.drop_m > 0 ? -setup.drop_m : rho_static_m;
  const Real gamma0 = setup.camber_rad.At(0);
  const ContactGeometry& geo = corner_.tire().geometry();
  Real h0_m = 0;
  if (geo.shape == ContactShape::kToroidal)
    h0_m = geo.crown_radius_m + (geo.R0_m - geo.crown_radius_m) * std::cos(gamma0) - rho0_m;
  else
    h0_m = (geo.R0_m - rho0_m) * std::cos(gamma0);
  const Real cth = std::cos(setup.anti_rad);
  s0_m_ = h0_m / cth;  // guide coordinate (along u) of the start, from the road-level reference
  const bool torus = geo.shape == ContactShape::kToroidal;
  camber_lever_m_ = torus ? geo.R0_m - geo.crown_radius_m : geo.R0_m - rho_static_m;
  crown_radius_m_ = torus ? geo.crown_radius_m : Real(0);
  gamma0_rad_ = gamma0;
  s_m_ = 0;
  sdot_mps_ = 0;
  s_static_m_ = setup.drop_m > 0 ? -(setup.drop_m + rho_static_m) / cth : Real(0);
  Re_prev_m_ = g.R0_m - rho_static_m;
  tick_ = 0;
  unstable_ = false;
  last_ = Sample{};
  const bool spinning = setup.spin == SpinMode::kFree || setup.spin == SpinMode::kTorque;
  const Real vx0_mps = setup.speed_mps * std::cos(YawFor(setup.slip_angle_rad.At(0), setup.speed_mps));
  const Real omega0 = !spinning ? Real(0) : setup.start_rolling ? vx0_mps / Re_prev_m_ : setup.omega0_radps;
  corner_.Reset(omega0);
  return Status::kOk;
}

Real Rig::time_s() const noexcept {
  return static_cast<Real>(static_cast<double>(tick_) * static_cast<double>(dt_.ns) * 1e-9);
}

bool Rig::Step(Sample& out) noexcept {
  if (unstable_) {
    out = last_;
    return false;
  }
  const Real t = time_s();
  const Real V = setup_.speed_mps;
  const Real dir = V < 0 ? Real(-1) : Real(1);
  const Real alpha_cmd = setup_.slip_angle_rad.At(t);
  const Real psi = YawFor(alpha_cmd, V);
  const Real psi_rate = YawFor(RampRate(setup_.slip_angle_rad, t), V);
  const Real gamma = setup_.camber_rad.At(t);
  const Real gamma_rate = RampRate(setup_.camber_rad, t);
  const Mat33 R_EC = CarrierRotation(psi, gamma);
  const Vec3 x_head(std::cos(psi), std::sin(psi), 0);  // heading in the road plane
  const Real sth = std::sin(setup_.anti_rad), cth = std::cos(setup_.anti_rad);
  const Vec3 u = -sth * x_head + cth * Vec3::UnitZ();   // guide direction (up)

  CornerInput in;
  CarrierMotion& m = in.wheel.carrier;
  // Reference point of the guide: road-level point below the carriage, s0 along u.
  // Camber is applied as the tyre rolls over its own crown, as a leaning wheel does: the centre
  // moves sideways by -(L sin(gamma) + r_c gamma), so the material at the contact point has no
  // lateral velocity from the camber rate (L: centre to crown centre, r_c: crown radius; a disc
  // has r_c = 0 and L = R_l). Without this the camber sweep itself would make a slip angle.
  const Vec3 y_head(-std::sin(psi), std::cos(psi), 0);
  const Real L_m = camber_lever_m_, rc_m = crown_radius_m_;
  const Real offset_m = L_m * std::sin(gamma) + rc_m * gamma;
  // The camber head also lifts the mount by the crown geometry, h(gamma) = r_c + L cos(gamma),
  // so the tyre's deflection (and the guide) are not disturbed by the camber motion itself.
  const Real lift_m = L_m * (std::cos(gamma) - std::cos(gamma0_rad_));
  const Real lift_rate_mps = -L_m * std::sin(gamma) * gamma_rate;
  const Vec3 base(V * t, 0, lift_m);
  m.centre_pos_E_m = base + (s0_m_ + s_m_) * u - offset_m * y_head;
  m.centre_vel_E_mps = Vec3(V, 0, lift_rate_mps) + sdot_mps_ * u -
                       (L_m * std::cos(gamma) + rc_m) * gamma_rate * y_head + psi_rate * offset_m * x_head;
  m.R_EC = R_EC;
  m.carrier_angvel_E_radps = psi_rate * Vec3::UnitZ() + gamma_rate * Vec3(R_EC.col(0));

  Real overspeed = 0, torque = 0;
  switch (setup_.spin) {
    case SpinMode::kFree: break;
    case SpinMode::kTorque:
      torque = dir * setup_.torque_Nm.At(t);
      in.drive_torque_Nm = torque;
      break;
    case SpinMode::kOverspeed:
    case SpinMode::kStationary: {
      overspeed = setup_.spin == SpinMode::kStationary ? Real(-1) : setup_.overspeed.At(t);
      const Real vx = V * std::cos(psi);
      CornerState cs = corner_.state();
      cs.omega_radps = setup_.spin == SpinMode::kStationary ? Real(0) : (1 + overspeed) * vx / Re_prev_m_;
      corner_.Restore(cs);
      break;
    }
  }
  const Real omega_before = corner_.state().omega_radps;
  const StepStatus step = corner_.Step(in);  // the rig's own inputs: a rejection is a divergence
  const CornerOutput& co = corner_.output();
  const StepOutput& to = co.tire;
  const StepDiagnostics& d = corner_.tire().diagnostics();
  const bool prescribed = setup_.spin == SpinMode::kOverspeed || setup_.spin == SpinMode::kStationary;

  // Guide: m s'' = F_tyre . u - m g cos(theta) - c s'  (semi-implicit, damper implicit).
  const Real mass = setup_.mass_kg;
  const Real F_u = to.centre.F_E_N.dot(u) - mass * setup_.gravity_mps2 * cth;
  const Real sdot_next = (mass * sdot_mps_ + dt_s_ * F_u) / (mass + dt_s_ * c_guide_Nspm_);
  const Real s_next = s_m_ + dt_s_ * sdot_next;

  Sample smp;
  smp.t_s = t;
  smp.speed_mps = V;
  smp.vx_mps = d.vx_mps;
  smp.yaw_rad = psi;
  smp.camber_rad = gamma;
  smp.overspeed = overspeed;
  smp.torque_Nm = torque;
  smp.kappa = d.kappa;
  smp.alpha_rad = d.alpha_rad;
  smp.gamma_rad = d.gamma_rad;
  smp.kappa_t = d.kappa_t;
  smp.alpha_t_rad = d.alpha_t_rad;
  smp.phit_1pm = d.phit_1pm;
  smp.pen_rate_mps = d.rho_dot_mps;
  smp.Fx_N = to.contact.Fx_N;
  smp.Fy_N = to.contact.Fy_N;
  smp.Fz_N = to.contact.Fz_N;
  smp.Mx_Nm = to.contact.Mx_Nm;
  smp.My_Nm = to.contact.My_Nm;
  smp.Mz_Nm = to.contact.Mz_Nm;
  smp.Mx_centre_Nm = to.centre.M_E_Nm.dot(Vec3(R_EC.col(0)));
  smp.spin_torque_Nm = -co.tyre_torque_Nm;
  smp.omega_radps = prescribed ? omega_before : co.omega_radps;
  smp.Re_m = to.Re_m;
  smp.Rl_m = to.Rl_m;
  smp.z_m = m.centre_pos_E_m.z();
  smp.travel_m = s_m_;
  smp.mu_x = d.extras.mu_x;
  smp.mu_y = d.extras.mu_y;
  Health h = co.health;

  // Divergence: load or travel runaway, or anything non-finite. Stop, flag, never NaN.
  const bool finite = Finite(s_next) && Finite(sdot_next) && Finite(smp.Fx_N) && Finite(smp.Fy_N) &&
                      Finite(smp.Fz_N) && Finite(smp.Mx_Nm) && Finite(smp.My_Nm) &&
                      Finite(smp.Mz_Nm) && Finite(smp.omega_radps);
  const bool runaway = smp.Fz_N > setup_.unstable_load_factor * dead_load_N() ||
                       std::abs(s_next - s_static_m_) > setup_.unstable_travel_m;
  if (!finite || runaway || step != StepStatus::kAccepted) {
    h.Raise(Health::kUnstable);
    unstable_ = true;
    if (!finite) smp = last_;  // keep the record finite
  } else {
    s_m_ = s_next;
    sdot_mps_ = sdot_next;
    if (to.Re_m > 0) Re_prev_m_ = to.Re_m;
  }
  smp.health = h.bits;
  last_ = smp;
  out = smp;
  ++tick_;
  return !unstable_;
}

RunResult Run(const TyreSetup& tyre, const RigSetup& setup, Dt dt, Real duration_s) {
  RunResult r;
  Rig rig;
  if (rig.Configure(tyre, setup, dt) != Status::kOk) {
    r.status = RunStatus::kConfigError;
    r.message = "the rig or tyre rejected the configuration";
    return r;
  }
  r.dead_load_N = rig.dead_load_N();
  const std::int64_t n = static_cast<std::int64_t>(std::llround(static_cast<double>(duration_s) * 1e9 /
                                                                static_cast<double>(dt.ns)));
  r.samples.reserve(static_cast<std::size_t>(std::max<std::int64_t>(n, 0)) + 1);
  Sample s;
  for (std::int64_t i = 0; i < n; ++i) {
    const bool ok = rig.Step(s);
    r.samples.push_back(s);
    if (!ok) {
      r.status = RunStatus::kUnstable;
      r.message = s.Fz_N > setup.unstable_load_factor * r.dead_load_N
                      ? "vertical load ran away (F_z above the rig's limit)"
                      : "wheel travel ran away (guide beyond the rig's limit)";
      break;
    }
  }
  r.t_stop_s = r.samples.empty() ? Real(0) : r.samples.back().t_s;
  return r;
}

std::string ToCsv(const RunResult& r) {
  std::string o =
      "t_s,speed_mps,yaw_rad,camber_rad,overspeed,torque_nm,kappa,alpha_rad,gamma_rad,fx_n,fy_n,fz_n,"
      "mx_nm,my_nm,mz_nm,mx_hub_nm,spin_torque_nm,omega_radps,re_m,rl_m,z_m,travel_m,mu_x,mu_y,health\n";
  o.reserve(r.samples.size() * 420);
  for (const Sample& s : r.samples) {
    const Real v[] = {s.t_s, s.speed_mps, s.yaw_rad, s.camber_rad, s.overspeed, s.torque_Nm, s.kappa,
                      s.alpha_rad, s.gamma_rad, s.Fx_N, s.Fy_N, s.Fz_N, s.Mx_Nm, s.My_Nm, s.Mz_Nm,
                      s.Mx_centre_Nm, s.spin_torque_Nm, s.omega_radps, s.Re_m, s.Rl_m, s.z_m,
                      s.travel_m, s.mu_x, s.mu_y};
    for (const Real x : v) {
      o += tools::FormatExact(x);
      o += ',';
    }
    char flags[160];
    FormatHealth(Health{s.health}, flags, sizeof flags);
    o += flags[0] != '\0' ? flags : "ok";
    o += '\n';
  }
  return o;
}

}  // namespace rtire::rig
