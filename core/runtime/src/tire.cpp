// The tyre runtime (runtime.md §1-§8). One accepted step: kinematics -> vertical load -> the law's
// zero-slip properties (R_e, relaxation lengths, slip stiffnesses; ZeroSlipProperties, no law
// call) -> deflection update (ZOH) -> low-speed fade and damping -> the law (once) -> wrench at
// the centre. A rejected sample (non-finite or absurd) is never applied: the held wrench is
// returned, the state is untouched.
#include "rtire/tire.h"

#include <algorithm>
#include <cmath>

#include "rmath_inline.h"  // deterministic elementary functions (rtire/rmath.h), inline
#include "kinematics_inline.h"  // ComputeSlip and WrenchAtCentre, inlined
#include "transient_inline.h"  // AdvanceDeflection and LowSpeedWeight, inlined
#include "runtime_entries.h"  // the laws' entries for the runtime (no second input check)
#include "ring_step.h"  // the rigid ring's step
#include "law_input_bounds.h"  // the law input's bounds, checked once per step

#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
#error "rtire core must be compiled with -fno-exceptions (runtime.md §9 item 9)"
#endif

namespace rtire {
namespace {

using detail::ClampFormedInput;
using detail::FormedInputWithin;
using detail::FormLawInput;
using detail::LawPoint;
using detail::kLawLimits;

constexpr Real kFdSlip = Real(1e-6);  // slip step of the dF_x/domega finite difference (-)
constexpr Real kSecantSlipFloor = Real(1e-3);  // |kappa| floor of the secant slope (-)
constexpr Real kMinSatSlip = Real(1e-3);  // wind-up limit floor when a law reports no saturation
constexpr Real kMaxSatAngle_rad = Real(1.5);  // alpha_sat cap below pi/2 (tan stays finite)
// The envelope's rule where a law lacks a number (ContactCams): the rows' span, m, and the
// nominal load of the contact half-length, N (the values `rtire road envelope --tir` uses).
constexpr Real kDefaultCamWidth_m = Real(0.2);
constexpr Real kDefaultCamLoad_N = Real(4000);

// On a helper of a rare path: kept out of line, so that its locals are not in the step's frame
// (which sits under the law's: tools/stack_usage.py).
#if defined(__GNUC__)
#define RTIRE_OUT_OF_LINE __attribute__((noinline))
#else
#define RTIRE_OUT_OF_LINE
#endif

bool Finite(Real v) noexcept { return std::isfinite(v); }
bool Within(Real v, Real bound) noexcept { return std::abs(v) <= bound; }

// v * 0 is 0 for a finite v and NaN for NaN or +-Inf, and NaN survives a sum: a sum of these is
// finite exactly when every value is. One test for many values instead of a branch per value.
Real Z(Real v) noexcept { return v * Real(0); }
Real Z(const Vec3& v) noexcept { return Z(v.x()) + Z(v.y()) + Z(v.z()); }
bool WithinNorm(const Vec3& v, Real bound) noexcept { return v.squaredNorm() <= bound * bound; }

// The spin axis y_C = R_EC.col(1) is the only part of R_EC the kinematics read (W comes from
// y_C and the road normal), so it is the only part checked: unit length within tol. False for
// NaN and +-Inf too. The entry (1, 1) of R^T R - I, the rest of which the step never needs.
bool SpinAxisUnit(const Mat33RowMajor& R_EC, Real tol) noexcept {
  return std::abs(Vec3(R_EC.col(1)).squaredNorm() - Real(1)) <= tol;
}

}  // namespace

// The common part of both input levels, after the load is known.
struct Tire::ContactState {
  Real Fz_N = 0;
  Real pen_rate_mps = 0;
  Real gamma_rad = 0;
  Real sin_gamma = 0;      // sin and cos of gamma: the law's input (law.h LawInput)
  Real cos_gamma = 1;
  Real vx_mps = 0;
  Real omega_radps = 0;
  Real p_pa = 0;
  Real mu_road = 1;
  KinematicSlip kin{};     // slip velocities and kinematic slips (ComputeSlip, or given)
  Real den_mps = 1;        // max(|V_x|, v_eps): d(kappa_kin)/d(omega) = Re/den
  Real Re_m = 0;

  // Sets the operating point (both levels) and returns the law's properties there.
  RuntimeProperties Start(const Model& m, Real Fz, Real pen_rate, Real gamma, Real sin_g, Real cos_g,
                          Real vx, Real omega, Real p, Real mu) noexcept {
    Fz_N = Fz;
    pen_rate_mps = pen_rate;
    gamma_rad = gamma;
    sin_gamma = sin_g;
    cos_gamma = cos_g;
    vx_mps = vx;
    omega_radps = omega;
    p_pa = p;
    mu_road = mu;
    // F_z and mu_road are within the law's limits (Configure ties them: LawLimitsTied).
    return ZeroSlipPropertiesInRuntime(m, ZeroSlipPoint{Fz, gamma, vx, omega, p, mu});
  }
};

namespace {

// A host's road sample with its normal normalised (it is within kRoadNormalTolerance of unit:
// checked with the input).
RoadSample HostRoad(const RoadSample& given) noexcept {
  RoadSample r = given;
  r.normal_E.normalize();
  return r;
}

}  // namespace

void HeldStepOutput(const TireState& st, Health why, StepOutput& out) noexcept {
  out = StepOutput{};
  out.status = StepStatus::kRejectedHeld;
  const HeldWrench& h = st.held;
  out.contact.Fx_N = h.Fx_N;
  out.contact.Fy_N = h.Fy_N;
  out.contact.Fz_N = h.Fz_N;
  out.contact.Mx_Nm = h.Mx_Nm;
  out.contact.My_Nm = h.My_Nm;
  out.contact.Mz_Nm = h.Mz_Nm;
  out.centre.F_E_N = Vec3(h.F_E_N[0], h.F_E_N[1], h.F_E_N[2]);
  out.centre.M_E_Nm = Vec3(h.M_E_Nm[0], h.M_E_Nm[1], h.M_E_Nm[2]);
  out.health = why;
  out.health.Raise(Health::kRejected);
  if (!(h.Fz_N > 0)) out.health.Raise(Health::kAirborne);
}

namespace {

// Built as a value and assigned whole: out and the state may alias as far as the compiler
// knows, so field-by-field stores would be 12 ordered scalar copies; this is 6 paired ones.
void Hold(const StepOutput& out, HeldWrench& held) noexcept {
  const ContactWrench& c = out.contact;
  const Wrench& w = out.centre;
  const HeldWrench h{c.Fx_N,
                     c.Fy_N,
                     c.Fz_N,
                     c.Mx_Nm,
                     c.My_Nm,
                     c.Mz_Nm,
                     {w.F_E_N.x(), w.F_E_N.y(), w.F_E_N.z()},
                     {w.M_E_Nm.x(), w.M_E_Nm.y(), w.M_E_Nm.z()}};
  held = h;
}

// RTIRE_RMATH_INLINE (rmath_inline.h: always_inline on GCC/Clang) on the small helpers the step
// calls from more than one place: inlined, their values stay in registers.

// Vertical load from penetration and rate (§4): the law's, with the continuous-touchdown option
// limiting the damping part to ±(spring part). One law call, for the spring part: every law's
// vertical force is max(0, spring + Cz rho_dot) with Cz its geometry's damping (law.h
// ModelGeometry::Cz_Nspm, Configure keeps it; tests/runtime/test_law_input.cpp holds it bit for
// bit for every shipped tyre), so the full load is formed here as the law would.
RTIRE_RMATH_INLINE Real VerticalLoad(const Model& m, Real Cz_Nspm, bool continuous, Real rho_m,
                                     Real rho_dot_mps) noexcept {
  if (!(rho_m > 0)) return Real(0);
  static constexpr SlipInput none{};  // the laws' vertical force ignores the slips
  const Real spring_N = VerticalForce(m, rho_m, Real(0), none);
  const Real sum_N = spring_N + Cz_Nspm * rho_dot_mps;
  const Real full_N = sum_N > 0 ? sum_N : Real(0);
  if (!continuous) return full_N;
  const Real damp_N = std::clamp(full_N - spring_N, -spring_N, spring_N);
  return spring_N + damp_N;
}

// The load limited to the laws' input bound F_z,max; true when the limit acted (the step then
// raises kInputClamped: clamped and used).
RTIRE_RMATH_INLINE bool ClampLoad(Real& Fz_N, Real Fz_max_N) noexcept {
  if (!(Fz_N > Fz_max_N)) return false;
  Fz_N = Fz_max_N;
  return true;
}

// Absurd-input bounds on the accepted path: every test is false for NaN and +-Inf as well, so a
// non-finite sample never passes; whether to add kNonFiniteInput to kRejected is worked out only
// for a rejected sample.
bool WheelInputSane(const WheelInput& in, const WheelInputLimits& lim) noexcept {
  const CarrierMotion& m = in.carrier;
  return WithinNorm(m.centre_pos_E_m, lim.pos_max_m) &&
         WithinNorm(m.centre_vel_E_mps, lim.vel_max_mps) &&
         WithinNorm(m.carrier_angvel_E_radps, lim.angvel_max_radps) &&
         Within(in.omega_radps, lim.omega_max_radps) && Within(in.p_pa, lim.p_max_pa) &&
         SpinAxisUnit(m.R_EC, lim.spin_axis_tol) &&
         (!in.road_given || RoadSampleValid(in.road, lim.mu_max, lim.pos_max_m, lim.vel_max_mps));
}

// Always inlined: the step and the host form (EvaluateAt) both call it, and GCC inlines a function
// with two callers no longer on its own (the step's count, bench/instruction_limits.csv).
RTIRE_RMATH_INLINE bool WheelInputOk(const WheelInput& in, const WheelInputLimits& lim, Health& why) noexcept {
  if (WheelInputSane(in, lim)) return true;
  const CarrierMotion& m = in.carrier;
  // Only the values the step reads (x_C and z_C of R_EC are not: tire.h WheelInput).
  Real z = Z(m.centre_pos_E_m) + Z(m.centre_vel_E_mps) + Z(Vec3(m.R_EC.col(1))) +
           Z(m.carrier_angvel_E_radps) + Z(in.omega_radps) + Z(in.p_pa);
  if (in.road_given)
    z += Z(in.road.point_E_m) + Z(in.road.normal_E) + Z(in.road.velocity_E_mps) + Z(in.road.mu_scale);
  if (!Finite(z)) why.Raise(Health::kNonFiniteInput);
  return false;
}

bool SlipInputSane(const SlipLevelInput& in, const InputLimits& lim, Real pos_max_m) noexcept {
  return Within(in.Fz_N, lim.Fz_max_N) && Within(in.pen_m, pos_max_m) &&
         Within(in.pen_rate_mps, lim.pen_rate_max_mps) && Within(in.kappa, lim.kappa_max) &&
         std::abs(in.alpha_rad) < lim.alpha_max_rad && Within(in.gamma_rad, lim.gamma_max_rad) &&
         Within(in.phit_1pm, lim.phit_max_1pm) && Within(in.vx_mps, lim.vx_max_mps) &&
         Within(in.omega_radps, lim.omega_max_radps) && Within(in.p_pa, lim.p_max_pa) &&
         in.mu_road >= 0 && in.mu_road <= lim.mu_road_max && Within(in.vsx_mps, lim.vx_max_mps) &&
         Within(in.vsy_mps, lim.vx_max_mps);
}

bool SlipInputOk(const SlipLevelInput& in, const InputLimits& lim, Real pos_max_m, Health& why) noexcept {
  if (SlipInputSane(in, lim, pos_max_m)) return true;
  const Real z = Z(in.Fz_N) + Z(in.pen_m) + Z(in.pen_rate_mps) + Z(in.kappa) + Z(in.alpha_rad) +
                 Z(in.gamma_rad) + Z(in.phit_1pm) + Z(in.vx_mps) + Z(in.omega_radps) + Z(in.p_pa) +
                 Z(in.mu_road) + Z(in.vsx_mps) + Z(in.vsy_mps);
  if (!Finite(z)) why.Raise(Health::kNonFiniteInput);
  return false;
}

// Last line of defence: a law or geometry bug must never reach the host or the state. A step
// whose wrench or new deflection is not finite is treated as rejected (kUnstable, kRejected). At wheel
// level the centre wrench R_EW F_W, R_EW M_W + r x F holds every contact component in each of
// its components, and NaN and +-Inf survive a product (even by 0) and a sum: it is finite only
// if the contact wrench is, so testing it covers both. Always inlined, so that its values stay in
// registers.
// The slips given to the law need no test: FormedInputWithin is false for a non-finite one, and
// SanitizeSlipInput makes it finite. dF_x/domega (0 when not computed) is tested with the wrench.
RTIRE_RMATH_INLINE bool Committable(const StepOutput& o, const Deflection& next, Real dFx_domega,
                                    bool wheel_level) noexcept {
  const ContactWrench& c = o.contact;
  const Real wrench = wheel_level ? Z(o.centre.F_E_N) + Z(o.centre.M_E_Nm)
                                  : Z(c.Fx_N) + Z(c.Fy_N) + Z(c.Fz_N) + Z(c.Mx_Nm) + Z(c.My_Nm) + Z(c.Mz_Nm);
  return Finite(wrench + Z(next.u_m) + Z(next.v_m) + Z(dFx_domega));
}

// The diagnostic groups asked for, zeroed: a rejected or out-of-contact step's.
// groups != 0 only with a caller's `diag`.
void ZeroDiagnostics(std::uint32_t groups, StepDiagnostics* diag) noexcept {
  if (groups == 0) return;
  StepDiagnostics& d = *diag;
  const StepDiagnostics zero{};
  if ((groups & kDiagContact) != 0) {
    d.P_E_m = zero.P_E_m;
    d.R_EW = zero.R_EW;
    d.rho_m = d.rho_dot_mps = d.gamma_rad = d.vx_mps = d.vy_mps = d.vsx_mps = d.vsy_mps = 0;
  }
  if ((groups & kDiagSlips) != 0)
    d.kappa = d.alpha_rad = d.phit_1pm = d.kappa_t = d.alpha_t_rad = d.low_speed_weight = d.k_low_Nspm = 0;
  if ((groups & kDiagLawExtras) != 0) d.extras = ModelExtras{};
  if ((groups & kDiagSpinLinearisation) != 0) d.dFx_domega_Nsprad = d.dTy_domega_Nmsprad = 0;
}

// Out of contact (airborne or degenerate): zero wrench, deflections reset, state advanced.
void NoContact(TireState& st, Health::Bit why, StepOutput& out) noexcept {
  out.contact = ContactWrench{};
  out.centre = Wrench{};
  out.health.Raise(why);
  st.defl = Deflection{};
  st.in_contact = 0;
  st.held = HeldWrench{};
  st.tick += 1;
}

// The wheel level's contact diagnostics (the slip velocities are written with the slips).
void SetGeometry(const ContactKinematics& k, StepDiagnostics& d) noexcept {
  d.P_E_m = k.P_E_m;
  d.R_EW = k.R_EW;
  d.rho_m = k.rho_m;
  d.rho_dot_mps = k.rho_dot_mps;
  d.gamma_rad = k.gamma_rad;
  d.vx_mps = k.vx_mps;
  d.vy_mps = k.vy_mps;
}

// The contact diagnostics the slip level has (no contact point or frame).
void SetSlipLevelGeometry(const SlipLevelInput& in, StepDiagnostics& d) noexcept {
  d.P_E_m.setZero();
  d.R_EW.setIdentity();
  d.rho_m = in.use_penetration ? in.pen_m : Real(0);
  d.rho_dot_mps = in.use_penetration ? in.pen_rate_mps : Real(0);
  d.gamma_rad = in.gamma_rad;
  d.vx_mps = in.vx_mps;
  d.vy_mps = 0;
}

// Every absurd-input bound finite and > 0 (false for NaN), and the angle bounds in order: |alpha|
// below pi/2 (tan beyond is meaningless), |gamma| up to pi, the spin-axis tolerance below 1.
bool Positive(Real v) noexcept { return v > 0 && Finite(v); }

bool LimitsValid(const InputLimits& s, const WheelInputLimits& w) noexcept {
  const bool positive = Positive(s.Fz_max_N) && Positive(s.kappa_max) && Positive(s.alpha_max_rad) &&
                        Positive(s.gamma_max_rad) && Positive(s.phit_max_1pm) && Positive(s.vx_max_mps) &&
                        Positive(s.omega_max_radps) && Positive(s.p_max_pa) && Positive(s.mu_road_max) &&
                        Positive(s.pen_rate_max_mps) && Positive(w.pos_max_m) && Positive(w.vel_max_mps) &&
                        Positive(w.angvel_max_radps) && Positive(w.omega_max_radps) &&
                        Positive(w.spin_axis_tol) && Positive(w.p_max_pa) && Positive(w.mu_max);
  return positive && w.spin_axis_tol < Real(1);
}

// The runtime's bounds within the law's (kLawLimits), so that what passed the step's input check
// is within the law's limits without a second check: every slip_limits bound at most the law's;
// the wheel level's spin rate, pressure and friction bounds at most the slip level's; the
// built-in road's friction within the wheel level's bound.
bool LawLimitsTied(const InputLimits& s, const WheelInputLimits& w, const RoadPlane& road) noexcept {
  const InputLimits& law = kLawLimits;
  return s.Fz_max_N <= law.Fz_max_N && s.kappa_max <= law.kappa_max &&
         s.alpha_max_rad <= law.alpha_max_rad && s.gamma_max_rad <= law.gamma_max_rad &&
         s.phit_max_1pm <= law.phit_max_1pm && s.vx_max_mps <= law.vx_max_mps &&
         s.omega_max_radps <= law.omega_max_radps && s.p_max_pa <= law.p_max_pa &&
         s.mu_road_max <= law.mu_road_max && s.pen_rate_max_mps <= law.pen_rate_max_mps &&
         w.omega_max_radps <= s.omega_max_radps && w.p_max_pa <= s.p_max_pa &&
         w.mu_max <= s.mu_road_max && road.mu_scale <= w.mu_max;
}

}  // namespace

Status ContactCams(const Model& model, const TireContact& contact, roads::CamGeometry& out) noexcept {
  if (contact.cams_given) {
    if (const Status s = roads::ValidateCams(contact.cams); s != Status::kOk) return s;
    out = contact.cams;
    return Status::kOk;
  }
  const ModelGeometry g = Geometry(model);
  const Real width_m = g.width_m > 0 ? g.width_m : kDefaultCamWidth_m;
  const Real fz_N = g.Fz_rated_N > 0 ? g.Fz_rated_N : contact.fz_nominal_N > 0 ? contact.fz_nominal_N : kDefaultCamLoad_N;
  if (!(g.R0_m > 0) || !(g.Kz_Npm > 0) || !Finite(g.R0_m) || !Finite(g.Kz_Npm)) return Status::kInvalidParameter;
  return roads::CamsForTyre(contact.factors, g.R0_m, width_m, fz_N, g.Kz_Npm, out);
}

Status Tire::Configure(const Model& model, const TireConfig& config, Dt dt) noexcept {
  configured_ = false;
  if (dt.ns <= 0) return Status::kInvalidArgument;
  if (model.kind == ModelKind::kNone) return Status::kUnsupported;
  const bool finite_cfg = Finite(config.crown_radius_m) && Finite(config.v_low_mps) &&
                          Finite(config.lowspeed_zeta) && Finite(config.lowspeed_damping_Nspm) &&
                          Finite(config.v_eps_mps) && Finite(config.gravity_mps2) &&
                          Finite(config.road.height_m) && Finite(config.road.grade_rad) &&
                          Finite(config.road.heading_rad) && Finite(config.road.mu_scale);
  if (!finite_cfg || !LimitsValid(config.slip_limits, config.wheel_limits) ||
      !LawLimitsTied(config.slip_limits, config.wheel_limits, config.road))
    return Status::kInvalidArgument;
  if (config.lowspeed_zeta < 0 || config.lowspeed_damping_Nspm < 0 || !(config.v_eps_mps > 0) ||
      !(config.gravity_mps2 > 0) || config.road.mu_scale < 0 ||
      !(std::abs(config.road.grade_rad) < Real(1.5)))
    return Status::kInvalidArgument;
  if (static_cast<std::uint8_t>(config.ring) > static_cast<std::uint8_t>(RingMode::kOn))
    return Status::kInvalidArgument;
  const ModelGeometry g = Geometry(model);
  if (!(g.R0_m > 0) || !Finite(g.R0_m)) return Status::kInvalidParameter;
  RingPrepared ring;
  if (config.ring == RingMode::kOn || (config.ring == RingMode::kAsModel && ModelAsksForRing(model))) {
    // The totals the residual springs complete: the law's K/sigma at its rated load where the
    // structure gives none (an MF file gives LONGITUDINAL_STIFFNESS and LATERAL_STIFFNESS).
    const Real Fz_ref_N = g.Fz_rated_N > 0 ? g.Fz_rated_N : Real(4000);
    const RuntimeProperties x0 =
        ZeroSlipPropertiesInRuntime(model, ZeroSlipPoint{Fz_ref_N, Real(0), Real(0), Real(0), Real(0), Real(1)});
    const Real Cx = x0.sigma_x_m >= kNoLagSigma_m ? std::abs(x0.Kxk_N) / x0.sigma_x_m : Real(0);
    const Real Cy = x0.sigma_y_m >= kNoLagSigma_m ? std::abs(x0.Kya_Nprad) / x0.sigma_y_m : Real(0);
    const Real lever_m = g.R0_m - Fz_ref_N / g.Kz_Npm;  // the loaded radius at the rated load
    const Status rs =
        PrepareRing(RingStructureOf(model, config.ring_structure), g.Kz_Npm, Cx, Cy, lever_m, dt.s(), ring);
    if (rs != Status::kOk) return rs;
  }
  ContactGeometry geo;
  geo.shape = config.shape;
  geo.R0_m = g.R0_m;
  if (config.shape == ContactShape::kToroidal) {
    Real rc = config.crown_radius_m > 0 ? config.crown_radius_m
              : g.crown_radius_m > 0    ? g.crown_radius_m
                                        : g.width_m / Real(2);
    if (!(rc > 0) || rc > g.R0_m) return Status::kInvalidParameter;
    geo.crown_radius_m = rc;
  }
  if (config.contact.method == roads::ContactMethod::kEnvelope) {
    roads::CamGeometry cams{};  // checked here so that AttachRoad cannot fail on them
    if (const Status s = ContactCams(model, config.contact, cams); s != Status::kOk) return s;
  } else if (config.contact.method != roads::ContactMethod::kPoint) {
    return Status::kInvalidArgument;
  }
  model_ = model;
  config_ = config;
  ring_ = ring;
  road_ = PrepareRoad(config.road);  // the built-in road's sin/cos/tan, once
  dt_ = dt;
  dt_s_ = dt.s();
  geo_ = geo;
  vertical_damping_Nspm_ = g.Cz_Nspm;
  v_low_mps_ = config.v_low_mps > 0 ? config.v_low_mps : (g.vx_low_mps > 0 ? g.vx_low_mps : Real(1));
  // The tan(alpha_sat) memo primed at zero load: a pure function of its key, so this changes no
  // result; it lets EvaluateAt (which never writes it) hit it for a law whose alpha_sat does not
  // depend on the operating point (Harty, linear). A NaN key never hits.
  const Real alpha_sat0 =
      std::clamp(ZeroSlipPropertiesInRuntime(model_, ZeroSlipPoint{}).alpha_sat_rad, kMinSatSlip, kMaxSatAngle_rad);
  tan_sat_.alpha_rad = alpha_sat0;
  tan_sat_.tan = rmath::inl::Tan(alpha_sat0);
  configured_ = true;
  Reset();
  return Status::kOk;
}

void Tire::Reset() noexcept { state_ = TireState{}; }

Real Tire::time_s() const noexcept {
  return static_cast<Real>(static_cast<double>(state_.tick) * static_cast<double>(dt_.ns) * 1e-9);
}

StepStatus Tire::Step(const WheelInput& in) noexcept { return Wheel<false>(in, out_, &diag_, nullptr, nullptr); }

StepStatus Tire::StepSlip(const SlipLevelInput& in) noexcept { return Slip(in, out_, &diag_); }

// Transient slip, low-speed fade and damping, the law (once), the outputs and the commit; shared
// by both levels. k: the wheel-level kinematics (nullptr at slip level: no centre wrench, no
// dF_x/domega, R_l from the law). Inlined into both (defined before them for that): the
// operating point and the properties then pass in registers, not through memory and a call.
template <bool kHost>
RTIRE_RMATH_INLINE StepStatus Tire::Advance(const ContactState& c, const RuntimeProperties& x, const ContactKinematics* k,
                                            const Vec3& centre_E_m, StepOutput& out, StepDiagnostics* diag,
                                            [[maybe_unused]] const Deflection* host,
                                            [[maybe_unused]] Deflection* rate) noexcept {
  const TireConfig& cfg = config_;
  std::uint32_t groups = diag != nullptr ? cfg.diagnostics : 0u;
  if constexpr (kHost) groups &= ~std::uint32_t{kDiagSpinLinearisation};
  const Real w = detail::LowSpeedWeight(c.vx_mps, v_low_mps_);

  RelaxationParams rp;
  rp.sigma_x_m = cfg.transient ? x.sigma_x_m : Real(0);
  rp.sigma_y_m = cfg.transient ? x.sigma_y_m : Real(0);
  rp.kappa_sat = std::max(x.kappa_sat, kMinSatSlip);
  rp.alpha_sat_rad = std::clamp(x.alpha_sat_rad, kMinSatSlip, kMaxSatAngle_rad);
  rp.v_low_mps = v_low_mps_;
  // tan(alpha_sat), kept while alpha_sat is unchanged (constant for Harty and the linear law):
  // a pure function of its key, so it is not state (snapshot/restore need not copy it).
  // The host form reads the memo but never writes it (it changes nothing).
  const bool memo_hit = tan_sat_.alpha_rad >= rp.alpha_sat_rad && tan_sat_.alpha_rad <= rp.alpha_sat_rad;
  if constexpr (kHost) {
    rp.tan_alpha_sat = memo_hit ? tan_sat_.tan : Real(-1);  // < 0: HostDeflectionRates computes it
  } else {
    if (!memo_hit) {
      tan_sat_.alpha_rad = rp.alpha_sat_rad;
      tan_sat_.tan = rmath::inl::Tan(rp.alpha_sat_rad);
    }
    rp.tan_alpha_sat = tan_sat_.tan;
  }
  DeflectionStep ds;
  if constexpr (kHost) {
    const DeflectionRates hr = detail::HostDeflectionRates(*host, rp, c.vx_mps, c.kin.vsx_mps, c.kin.vsy_mps);
    ds.next = hr.used;
    ds.limited = hr.limited;
    *rate = hr.rate;
  } else {
    ds = detail::AdvanceDeflection(state_.defl, rp, c.vx_mps, c.kin.vsx_mps, c.kin.vsy_mps, dt_s_);
  }
  const bool lag_x = rp.sigma_x_m >= kNoLagSigma_m;
  const bool lag_y = rp.sigma_y_m >= kNoLagSigma_m;

  // Deflection slips; without lag the kinematic slip, faded out below V_low (it is not defined
  // at standstill: there only the damping acts).
  const Real fade = Real(1) - w;
  // The slip angles as tangents (the law's input, law.h LawInput): tan alpha' = v/sigma_y.
  const Real kappa_def = lag_x ? ds.next.u_m / rp.sigma_x_m : fade * c.kin.kappa;
  const Real tan_alpha_def = lag_y ? ds.next.v_m / rp.sigma_y_m : fade * c.kin.tan_alpha;

  // Low-speed damping (Pacejka's k_Vlow): a force -k_low w V_s, applied through the slips with
  // the zero-slip stiffnesses. Default k_low: zeta times critical damping of the deflection
  // spring C/sigma against the carried mass F_z/g.
  // k_low only where it is read: below V_low, and in the slip diagnostics.
  const Real mass_kg = c.Fz_N / cfg.gravity_mps2;
  const Real sy_m = std::max(lag_y ? rp.sigma_y_m : Real(0), kNoLagSigma_m);
  const Real Kx_N = std::abs(x.Kxk_N);
  const Real Ky_N = std::abs(x.Kya_Nprad);
  Real kx = 0;
  if (w > 0 || (groups & kDiagSlips) != 0) {
    const Real sx_m = std::max(lag_x ? rp.sigma_x_m : Real(0), kNoLagSigma_m);
    kx = detail::LowSpeedDamping(cfg.lowspeed_damping_Nspm, cfg.lowspeed_zeta, mass_kg, Kx_N, sx_m);
  }
  Real dkappa = 0, dalpha = 0;
  if (w > 0 && Kx_N > 0) dkappa = -w * kx * c.kin.vsx_mps / Kx_N;
  // Kya < 0 for a normal tyre: F_y ~ Kya alpha, so -k v_sy needs alpha += k v_sy / |Kya| (added
  // to tan alpha_t: the same to first order in the small slips of the low-speed range).
  if (w > 0 && Ky_N > 0) {
    const Real ky = detail::LowSpeedDamping(cfg.lowspeed_damping_Nspm, cfg.lowspeed_zeta, mass_kg, Ky_N, sy_m);
    dalpha = w * ky * c.kin.vsy_mps / Ky_N;
  }

  const Real kappa_t = kappa_def + dkappa;
  const Real tan_alpha_t = tan_alpha_def + dalpha;
  // ISO slips for every law (law.h LawInput), checked once below.
  const LawPoint at{c.Fz_N, c.gamma_rad, c.sin_gamma, c.cos_gamma, c.vx_mps, c.omega_radps, c.p_pa, c.mu_road,
                    c.pen_rate_mps};
  LawInput s = FormLawInput(at, w, c.kin.kappa, c.kin.tan_alpha, c.kin.phit_1pm, kappa_t, tan_alpha_t);
  const Real kappa_iso = s.kappa;

  // Out of the law's bounds: clamped (kInputClamped) as the law's own check would (the same
  // values and bits), here instead of in the law.
  if (!FormedInputWithin(s)) ClampFormedInput(s, out.health);

  // The law, once, through its runtime entry (no input check, its own low-speed model off:
  // runtime_entries.h). Its ForceOutput lives in this block alone, so the spin linearisation's
  // second call below reuses its stack slot; what the step keeps of it is in `out`.
  const bool extras = (groups & kDiagLawExtras) != 0;
  Real Rl_law_m = 0;
  {
    const ForceOutput f = EvaluateInRuntime(model_, s, extras ? Outputs::kAll : Outputs::kWrench);
    out.contact = ContactWrench{f.Fx_N, f.Fy_N, f.Fz_N, f.Mx_Nm, f.My_Nm, f.Mz_Nm};
    out.health.Merge(f.health);
    if (extras) diag->extras = f.extras;
    Rl_law_m = f.extras.Rl_m;
  }
  out.Re_m = c.Re_m;
  if (w > 0) out.health.Raise(Health::kLowSpeed);
  if (ds.limited) out.health.Raise(Health::kSaturated);
  if ((groups & kDiagContact) != 0) {
    diag->vsx_mps = c.kin.vsx_mps;
    diag->vsy_mps = c.kin.vsy_mps;
  }
  if ((groups & kDiagSlips) != 0) {
    diag->kappa = s.kappa;
    diag->alpha_rad = rmath::inl::Atan(s.tan_alpha);  // the angles of the law's tangents
    diag->phit_1pm = s.phit_1pm;
    diag->kappa_t = s.kappa_t;
    diag->alpha_t_rad = rmath::inl::Atan(s.tan_alpha_t);
    diag->low_speed_weight = w;
    diag->k_low_Nspm = kx;
  }

  Real dFx_domega_Nsprad = 0;
  if (k != nullptr) {
    if (!kHost && (groups & kDiagSpinLinearisation) != 0) {
      // dF_x/domega (only when asked: Corner) by a forward difference of the law along the
      // slips' dependence on omega: a second law call. d(kappa)/d(omega) through the kinematic
      // slip (Re/den), the deflection (phi Re/sigma) and the low-speed damping (w k Re/K).
      const Real dkdef_domega = lag_x ? ds.phi_x_s * c.Re_m / rp.sigma_x_m : fade * c.Re_m / c.den_mps;
      const Real ddk_domega = w > 0 && Kx_N > 0 ? w * kx * c.Re_m / Kx_N : Real(0);
      const Real dkappa_t_domega = dkdef_domega + ddk_domega;
      const Real dkappa_domega = fade * c.Re_m / c.den_mps + w * (dkdef_domega + ddk_domega);
      const Real gain = std::max(std::abs(dkappa_domega), std::abs(dkappa_t_domega));
      if (gain > 0) {
        const Real h_radps = kFdSlip / gain;
        // The probe's slips in place of the step's (in the diagnostics already): no second
        // LawInput in the frame.
        s.kappa += dkappa_domega * h_radps;
        s.kappa_t += dkappa_t_domega * h_radps;
        Health probe;  // the probe's clamp at the slip bound is not this step's news
        if (!FormedInputWithin(s)) ClampFormedInput(s, probe);
        const Real Fx_N = out.contact.Fx_N;
        const Real slope = (EvaluateInRuntime(model_, s, Outputs::kWrench).Fx_N - Fx_N) / h_radps;
        // Never below the secant |F_x|/|kappa| (times dkappa/domega): in saturation the local
        // slope is ~0 and a spin integrator linearised with it would jump across the peak
        // (limit cycle at low speed); the secant keeps each linearised step short of the
        // equilibrium.
        const Real secant = std::abs(Fx_N) * std::abs(dkappa_domega) /
                            std::max(std::abs(kappa_iso), kSecantSlipFloor);
        dFx_domega_Nsprad = std::max(std::max(slope, secant), Real(0));
      }
    }
    const ContactWrench& cw = out.contact;
    out.centre = detail::WrenchAtCentre(k->R_EW, k->P_E_m, centre_E_m, Vec3(cw.Fx_N, cw.Fy_N, cw.Fz_N),
                                        Vec3(cw.Mx_Nm, cw.My_Nm, cw.Mz_Nm));
  } else {
    out.centre = Wrench{};
    out.Rl_m = Rl_law_m;
  }
  if (!Committable(out, ds.next, dFx_domega_Nsprad, k != nullptr)) {
    HeldStepOutput(state_, Health{Health::kUnstable}, out);
    ZeroDiagnostics(groups, diag);
    if constexpr (kHost) *rate = Deflection{};
    return StepStatus::kRejectedHeld;
  }
  if ((groups & kDiagSpinLinearisation) != 0) diag->dFx_domega_Nsprad = dFx_domega_Nsprad;
  out.status = StepStatus::kAccepted;
  if constexpr (kHost) {
    if (!std::isfinite(rate->u_m + rate->v_m)) {
      HeldStepOutput(state_, Health{Health::kUnstable}, out);
      ZeroDiagnostics(groups, diag);
      *rate = Deflection{};
      return StepStatus::kRejectedHeld;
    }
    return StepStatus::kAccepted;
  }
  state_.defl = ds.next;
  state_.in_contact = 1;
  Hold(out, state_.held);
  state_.tick += 1;
  return StepStatus::kAccepted;
}

namespace {

// Out of contact in the host form: the host's deflections return to zero at
// max(|V_x|, V_low)/sigma (the step resets them at once; the host integrates them).
void ReleaseRates(const Model& m, const TireConfig& cfg, Real v_low_mps, const ContactKinematics& k,
                  const Deflection& d, Deflection& rate) noexcept {
  const RuntimeProperties x =
      ZeroSlipPropertiesInRuntime(m, ZeroSlipPoint{Real(0), k.gamma_rad, k.vx_mps, Real(0), Real(0), Real(1)});
  const Real v_back = std::max(std::abs(k.vx_mps), v_low_mps);
  if (cfg.transient && x.sigma_x_m >= kNoLagSigma_m) rate.u_m = -d.u_m * v_back / x.sigma_x_m;
  if (cfg.transient && x.sigma_y_m >= kNoLagSigma_m) rate.v_m = -d.v_m * v_back / x.sigma_y_m;
}

}  // namespace

template <bool kHost>
RTIRE_RMATH_INLINE StepStatus Tire::Wheel(const WheelInput& in, StepOutput& out, StepDiagnostics* diag,
                                          [[maybe_unused]] const Deflection* host,
                                          [[maybe_unused]] Deflection* rate) noexcept {
  Health why;
  if (!configured_) {
    out = StepOutput{};
    return StepStatus::kUnconfigured;
  }
  std::uint32_t groups = diag != nullptr ? config_.diagnostics : 0u;
  if constexpr (kHost) groups &= ~std::uint32_t{kDiagSpinLinearisation};
  if (!WheelInputOk(in, config_.wheel_limits, why)) {
    HeldStepOutput(state_, why, out);
    ZeroDiagnostics(groups, diag);
    return StepStatus::kRejectedHeld;
  }

  // The road sample lives in the lambda alone (one initialisation, no copy of a sample built
  // elsewhere): its stack slot is free again for the law's input and result below.
  Real mu_road = 1;
  const ContactKinematics k = [&]() noexcept {
    const RoadSample road = in.road_given ? HostRoad(in.road)
                                          : SampleRoad(road_, in.carrier.centre_pos_E_m);  // normal unit at Configure
    mu_road = road.mu_scale;
    return ComputeContact(geo_, in.carrier, road);
  }();
  if constexpr (!kHost) {
    if (ring_.active) return RingAdvance(in, k, mu_road, out, groups != 0 ? diag : nullptr);
  }
  Real Fz_N = 0;
  bool clamped = false;
  if (!k.degenerate) {
    Fz_N = VerticalLoad(model_, vertical_damping_Nspm_, config_.continuous_touchdown, k.rho_m, k.rho_dot_mps);
    clamped = ClampLoad(Fz_N, config_.slip_limits.Fz_max_N);
  }
  if (k.degenerate || !(Fz_N > 0)) {
    const Health::Bit bit = k.degenerate ? Health::kDegenerateGeometry : Health::kAirborne;
    out = StepOutput{};
    out.status = StepStatus::kAccepted;
    out.Rl_m = k.Rl_m;
    ZeroDiagnostics(groups, diag);
    if ((groups & kDiagContact) != 0) SetGeometry(k, *diag);
    if constexpr (kHost) {
      out.health.Raise(bit);
      ReleaseRates(model_, config_, v_low_mps_, k, *host, *rate);
    } else {
      NoContact(state_, bit, out);
    }
    return StepStatus::kAccepted;
  }

  out.health = Health{};
  if (clamped) out.health.Raise(Health::kInputClamped);
  out.Rl_m = k.Rl_m;
  if ((groups & kDiagContact) != 0) SetGeometry(k, *diag);
  ContactState c;
  const RuntimeProperties x = c.Start(model_, Fz_N, k.rho_dot_mps, k.gamma_rad, k.sin_gamma, k.cos_gamma,
                                      k.vx_mps, in.omega_radps, in.p_pa, mu_road);
  c.Re_m = x.Re_m > 0 ? x.Re_m : k.Rl_m;
  c.kin = detail::ComputeSlip(k.vx_mps, k.vy_mps, k.yaw_rate_radps, in.omega_radps, c.Re_m, config_.v_eps_mps);
  c.den_mps = std::max(std::abs(k.vx_mps), config_.v_eps_mps);
  return Advance<kHost>(c, x, &k, in.carrier.centre_pos_E_m, out, groups != 0 ? diag : nullptr, host, rate);
}

namespace {

Real Z(const RingState& r) noexcept {
  return Z(r.x_m) + Z(r.vx_mps) + Z(r.theta_rad) + Z(r.wtheta_radps) + Z(r.u_m) + Z(r.z_m) + Z(r.vz_mps) +
         Z(r.y_m) + Z(r.vy_mps) + Z(r.phi_rad) + Z(r.wphi_radps) + Z(r.psi_rad) + Z(r.wpsi_radps) + Z(r.v_m) + Z(r.beta_rad);
}

}  // namespace

// The ring's step (docs/comfort.md): the rim's kinematics in, the belt's sidewall wrench on the
// rim out (the centre wrench), the patch's law wrench as the contact wrench.
StepStatus Tire::RingAdvance(const WheelInput& in, const ContactKinematics& k, Real mu_road, StepOutput& out,
                             StepDiagnostics* diag) noexcept {
  const std::uint32_t groups = diag != nullptr ? config_.diagnostics : 0u;
  if (k.degenerate) {
    out = StepOutput{};
    out.status = StepStatus::kAccepted;
    out.Rl_m = k.Rl_m;
    ZeroDiagnostics(groups, diag);
    if ((groups & kDiagContact) != 0) SetGeometry(k, *diag);
    NoContact(state_, Health::kDegenerateGeometry, out);
    state_.ring = RingState{};
    return StepStatus::kAccepted;
  }
  const Vec3& centre_E_m = in.carrier.centre_pos_E_m;
  detail::RingRim rim;
  rim.rho_m = k.rho_m;
  rim.rho_dot_mps = k.rho_dot_mps;
  rim.lever_W_m = k.R_EW.transpose() * (k.P_E_m - centre_E_m);
  rim.gamma_rad = k.gamma_rad;
  rim.vx_mps = k.vx_mps;
  rim.vy_mps = k.vy_mps;
  rim.yaw_rate_radps = k.yaw_rate_radps;
  rim.omega_radps = in.omega_radps;
  rim.p_pa = in.p_pa;
  rim.mu_road = mu_road;
  const RingState& last = state_.ring;
  const Vec3& v_E = in.carrier.centre_vel_E_mps;
  if (last.rim_known > 0) {
    rim.dv_W_mps = k.R_EW.transpose() * (v_E - Vec3(last.rim_vx_E_mps, last.rim_vy_E_mps, last.rim_vz_E_mps));
    rim.domega_radps = in.omega_radps - last.rim_omega_radps;
  }
  const bool spin = (groups & kDiagSpinLinearisation) != 0;
  const detail::RingSettings settings{dt_s_, v_low_mps_, config_.v_eps_mps, config_.slip_limits.Fz_max_N,
                                      config_.continuous_touchdown, spin,
                                      config_.lowspeed_zeta,  config_.lowspeed_damping_Nspm, config_.gravity_mps2};
  const bool extras = (groups & kDiagLawExtras) != 0;
  detail::RingResult r;
  detail::RingStep(ring_, model_, settings, rim, state_.ring, extras ? Outputs::kAll : Outputs::kWrench, r);
  r.next.rim_vx_E_mps = v_E.x();
  r.next.rim_vy_E_mps = v_E.y();
  r.next.rim_vz_E_mps = v_E.z();
  r.next.rim_omega_radps = in.omega_radps;
  r.next.rim_known = 1;

  out = StepOutput{};
  const ForceOutput& f = r.patch;
  out.contact = ContactWrench{f.Fx_N, f.Fy_N, f.Fz_N, f.Mx_Nm, f.My_Nm, f.Mz_Nm};
  out.centre.F_E_N = k.R_EW * r.F_rim_W_N;
  out.centre.M_E_Nm = k.R_EW * r.M_rim_W_Nm;
  out.Re_m = r.Re_m;
  out.Rl_m = k.Rl_m;
  out.health = f.health;
  if (r.clamped) out.health.Raise(Health::kInputClamped);
  if (r.limited) out.health.Raise(Health::kSaturated);
  if (r.low_speed_weight > 0) out.health.Raise(Health::kLowSpeed);
  if (!r.in_contact) out.health.Raise(Health::kAirborne);
  const Real z = Z(out.centre.F_E_N) + Z(out.centre.M_E_Nm) + Z(f.Fx_N) + Z(f.Fy_N) + Z(f.Fz_N) + Z(f.Mx_Nm) +
                 Z(f.My_Nm) + Z(f.Mz_Nm) + Z(r.next);
  if (!Finite(z)) {
    HeldStepOutput(state_, Health{Health::kUnstable}, out);
    ZeroDiagnostics(groups, diag);
    return StepStatus::kRejectedHeld;
  }
  ZeroDiagnostics(groups, diag);
  if ((groups & kDiagContact) != 0) {
    SetGeometry(k, *diag);
    diag->vsx_mps = k.vx_mps - r.Re_m * in.omega_radps;
    diag->vsy_mps = k.vy_mps;
  }
  if ((groups & kDiagSlips) != 0) {
    diag->kappa = r.slips.kappa;
    diag->alpha_rad = rmath::inl::Atan(r.slips.tan_alpha);  // the angles of the law's tangents
    diag->phit_1pm = r.slips.phit_1pm;
    diag->kappa_t = r.slips.kappa_t;
    diag->alpha_t_rad = rmath::inl::Atan(r.slips.tan_alpha_t);
    diag->low_speed_weight = r.low_speed_weight;
  }
  if (extras) diag->extras = f.extras;
  if (spin) diag->dTy_domega_Nmsprad = (k.R_EW * r.dM_rim_domega_W).dot(in.carrier.R_EC.col(1).normalized());
  out.status = StepStatus::kAccepted;
  state_.ring = r.next;
  state_.defl = Deflection{};
  state_.in_contact = r.in_contact ? 1u : 0u;
  Hold(out, state_.held);
  state_.tick += 1;
  return StepStatus::kAccepted;
}

StepStatus Tire::Step(const WheelInput& in, StepOutput& out, StepDiagnostics& diag) noexcept {
  return Wheel<false>(in, out, &diag, nullptr, nullptr);
}

StepStatus Tire::Step(const WheelInput& in, StepOutput& out) noexcept {
  return Wheel<false>(in, out, &diag_, nullptr, nullptr);
}

Status Tire::AttachRoad(const roads::Road& road, RoadContact& out) const noexcept {
  if (!configured_) return Status::kUnsupported;
  roads::CamGeometry cams{};
  if (config_.contact.method == roads::ContactMethod::kEnvelope) {
    if (const Status s = ContactCams(model_, config_.contact, cams); s != Status::kOk) return s;
  }
  if (const Status s = roads::ConfigureContact(config_.contact.method, cams, out.own); s != Status::kOk) return s;
  out.road = &road;
  out.setup = nullptr;
  out.hint = roads::GridHint{};
  out.own_ready = true;
  return Status::kOk;
}

StepStatus Tire::Step(const WheelInput& in, RoadContact& road) noexcept { return Step(in, road, out_); }

StepStatus Tire::Step(const WheelInput& in, RoadContact& road, StepOutput& out) noexcept {
  if (!configured_) {
    out = StepOutput{};
    return StepStatus::kUnconfigured;
  }
  WheelInput on_road = in;
  on_road.road_given = true;
  const Vec3 spin_axis_E = in.carrier.R_EC.col(1);
  const roads::ContactSetup* setup = road.setup != nullptr ? road.setup : road.own_ready ? &road.own : nullptr;
  if (road.road == nullptr || setup == nullptr ||
      roads::SampleContact(*setup, *road.road, in.carrier.centre_pos_E_m, spin_axis_E, road.hint, road.scratch,
                           on_road.road) != Status::kOk) {
    HeldStepOutput(state_, Health{Health::kDegenerateGeometry}, out);
    ZeroDiagnostics(config_.diagnostics, &diag_);
    return StepStatus::kRejectedHeld;
  }
  return Step(on_road, out);  // the sample is checked as a host's (WheelInputSane)
}

StepStatus Tire::EvaluateAt(const WheelInput& in, const Deflection& defl, StepOutput& out,
                            Deflection& rate, StepDiagnostics& diag) noexcept {
  rate = Deflection{};
  if (configured_ && !std::isfinite(defl.u_m + defl.v_m)) {
    HeldStepOutput(state_, Health{Health::kNonFiniteInput}, out);
    ZeroDiagnostics(config_.diagnostics & ~std::uint32_t{kDiagSpinLinearisation}, &diag);
    return StepStatus::kRejectedHeld;
  }
  return Wheel<true>(in, out, &diag, &defl, &rate);
}

StepStatus Tire::EvaluateAt(const WheelInput& in, const Deflection& defl, StepOutput& out,
                            Deflection& rate) noexcept {
  rate = Deflection{};
  if (configured_ && !std::isfinite(defl.u_m + defl.v_m)) {
    HeldStepOutput(state_, Health{Health::kNonFiniteInput}, out);
    return StepStatus::kRejectedHeld;
  }
  return Wheel<true>(in, out, nullptr, &defl, &rate);
}

StepStatus Tire::StepSlip(const SlipLevelInput& in, StepOutput& out, StepDiagnostics& diag) noexcept {
  return Slip(in, out, &diag);
}

StepStatus Tire::StepSlip(const SlipLevelInput& in, StepOutput& out) noexcept { return Slip(in, out, &diag_); }

StepStatus Tire::Slip(const SlipLevelInput& in, StepOutput& out, StepDiagnostics* diag) noexcept {
  Health why;
  if (!configured_) {
    out = StepOutput{};
    return StepStatus::kUnconfigured;
  }
  const std::uint32_t groups = config_.diagnostics;
  if (!SlipInputOk(in, config_.slip_limits, config_.wheel_limits.pos_max_m, why)) {
    HeldStepOutput(state_, why, out);
    ZeroDiagnostics(groups, diag);
    return StepStatus::kRejectedHeld;
  }
  Real Fz_N = in.Fz_N;
  bool clamped = false;
  if (in.use_penetration) {
    Fz_N = VerticalLoad(model_, vertical_damping_Nspm_, config_.continuous_touchdown, in.pen_m, in.pen_rate_mps);
    clamped = ClampLoad(Fz_N, config_.slip_limits.Fz_max_N);
  }
  if (!(Fz_N > 0)) {
    out = StepOutput{};
    out.status = StepStatus::kAccepted;
    ZeroDiagnostics(groups, diag);
    if ((groups & kDiagContact) != 0) SetSlipLevelGeometry(in, *diag);
    NoContact(state_, Health::kAirborne, out);
    return StepStatus::kAccepted;
  }
  out.health = Health{};
  if (clamped) out.health.Raise(Health::kInputClamped);
  if ((groups & kDiagContact) != 0) SetSlipLevelGeometry(in, *diag);

  ContactState c;
  Real sin_g = 0, cos_g = 1;
  rmath::inl::SinCos(in.gamma_rad, sin_g, cos_g);
  const RuntimeProperties x = c.Start(model_, Fz_N, in.pen_rate_mps, in.gamma_rad, sin_g, cos_g, in.vx_mps,
                                      in.omega_radps, in.p_pa, in.mu_road);
  c.Re_m = x.Re_m;
  const Real abs_vx = std::abs(in.vx_mps);
  c.kin.tan_alpha = rmath::inl::Tan(in.alpha_rad);
  c.kin.vsx_mps = in.slip_velocity_given ? in.vsx_mps : -in.kappa * abs_vx;
  c.kin.vsy_mps = in.slip_velocity_given ? in.vsy_mps : c.kin.tan_alpha * abs_vx;
  c.kin.kappa = in.kappa;
  c.kin.alpha_rad = in.alpha_rad;
  c.kin.phit_1pm = in.phit_1pm;
  c.den_mps = std::max(abs_vx, config_.v_eps_mps);
  if ((groups & kDiagContact) != 0) diag->vy_mps = c.kin.vsy_mps;
  return Advance<false>(c, x, nullptr, Vec3::Zero(), out, diag, nullptr, nullptr);
}

}  // namespace rtire
