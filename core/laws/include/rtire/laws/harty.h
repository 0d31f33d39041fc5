// rtire: the Harty tyre model (ADAMS TYR501 "Prodrive Concept Tyre Model", 2013 Fortran).
// Equations: ../shared/specs/harty.md §3, decisions §10; user docs: docs/harty.md.
// Faithful to the original by default (reader quirks, REAL*4 degree factor, lagged/unlagged
// slip mix); deviates only where the original is not finite or runs away (documented in
// docs/harty.md, each deviation tested).
#pragma once

#include <cstdint>

#include "rtire/load_error.h"
#include "rtire/law.h"

namespace rtire::harty {

/// Effective SI parameters, as the original reader (RPF501) stores them.
struct Params {
  Real R0_m = 0;            ///< UNLOADED_RADIUS, m
  Real width_m = 0;         ///< WIDTH, m (contact-point shift clipped at width/2)
  Real Kz_Npm = 0;          ///< VERTICAL_STIFFNESS, N/m
  Real Cz_Nspm = 0;         ///< VERTICAL_DAMPING, N s/m
  Real crr_m = 0;           ///< ROLLING_RESISTANCE, lever arm, m (read raw: never unit-converted)
  Real Cmx = 1;             ///< CMX, contact-patch lateral-shift shape factor (-)
  Real Cgamma = 0;          ///< CGAMMA, camber multiplier of tan(gamma) (-), scaled by force/angle
  Real mu_min = 0;          ///< UMIN, friction at combined slip 1 (-)
  Real mu_max = 0;          ///< UMAX, friction at zero slip (-)
  Real sigma_m = 0;         ///< RELAXATION_LENGTH, m (< 1e-4: no lag)
  Real alpha_c_deg = 0;     ///< ALPHA_CRITICAL, degrees (scaled by the angle factor, as the original)
  Real Ay = 0;              ///< CURVATURE_FACTOR_ANGLE (-)
  Real B0 = 0;              ///< SCALE_FACTOR_LATERAL (-)
  Real Fr_N = 0;            ///< RATED_LOAD, N (scaled by the *mass* factor, as the original)
  Real kB_pN = 0;           ///< SCALE_FACTOR_DIM, 1/N (ABS, or signed with use_signed_kB)
  Real sc_pct = 0;          ///< SLIP_RATIO_CRITICAL, percent
  Real Ax = 0;              ///< CURVATURE_FACTOR_RATIO (-)
  Real tp = 0;              ///< PNEUM_TRAILING_SCALING (-)
  Real lgamma_m = 0;        ///< PNEUMATIC_LEAD_CAMBER, m
  Real T = 0;               ///< LIMIT_CAMBER_ONSET_FRIC, camber clip threshold (-)
  std::int32_t use_mode = 0;  ///< USE_MODE (informative: the original's start-up STEP is dead code)
  /// Optional features of MSC's template that the 2013 source computes but never applies
  /// (spec §6). Off by default to match the original.
  bool startup_ramp = false;    ///< multiply outputs by STEP(t; 0, 0; 0.5 s, 1) (runtime only)
  bool offground_fade = false;  ///< multiply outputs by STEP(Fz; 0, 0; 448 N, 1)
  bool signed_kB = false;       ///< use the signed SCALE_FACTOR_DIM the file intended
  /// Lateral scale floor when signed_kB makes B fall with load (validated B > 0 at zero load).
  Real B_min = Real(1e-3);

};

/// Every field of Params, in order: the model blob's layout hash (rtire/layout_hash.h).
#define RTIRE_HARTY_FIELDS(X) \
  X(R0_m) X(width_m) X(Kz_Npm) X(Cz_Nspm) X(crr_m) X(Cmx) X(Cgamma) X(mu_min) X(mu_max) \
  X(sigma_m) X(alpha_c_deg) X(Ay) X(B0) X(Fr_N) X(kB_pN) X(sc_pct) X(Ax) X(tp) X(lgamma_m) \
  X(T) X(use_mode) X(startup_ramp) X(offground_fade) X(signed_kB) X(B_min)
RTIRE_PARAMS_LAYOUT(RTIRE_HARTY_FIELDS)

/// Constants derived from a Params, so that a call computes only what depends on its input
/// (e.g. the saturated shapes 1 - e^-Ax, 1 - e^-Ay).
struct Derived {
  Real shape_x_sat = 0;     ///< 1 - e^-Ax (-)
  Real shape_y_sat = 0;     ///< 1 - e^-Ay (-)
  Real Ax_per_sc = 0;       ///< Ax / s_c, 1/percent
  Real Ay_per_ac = 0;       ///< Ay / alpha_c, 1/degree
  Real inv_ac = 0;          ///< 1 / alpha_c, 1/degree
  Real inv_Kz = 0;          ///< 1 / Kz, m/N
  Real R0_sq = 0;           ///< R0^2, m^2
  Real dmu = 0;             ///< UMIN - UMAX (-)
  Real tan_c_per_mu = 0;    ///< T / Cgamma: tan(gamma_c) per unit friction (-); 0 if Cgamma = 0
  Real clip_gain = 0;       ///< 1 / (1 - T Cgamma) (-)
  Real one_m_T = 0;         ///< 1 - T (-)
  Real one_m_T_Cg = 0;      ///< (1 - T) Cgamma (-)
  Real T_sq = 0;            ///< T^2 (-)
  Real half_w = 0;          ///< width / 2, m
  Real e_per_gamma = 0;     ///< width (Cmx - 1): contact-point shift per radian of camber, m
  Real Kxk_per_load = 0;    ///< UMAX Ax 100 / s_c: dF_x/dkappa per N of load and unit mu_road
  Real Kya_per_load = 0;    ///< -UMAX Ay (deg/rad) / alpha_c: dF_y/dalpha per N, per unit B
  Real kappa_sat = 0;       ///< s_c / 100 (-)
  Real alpha_sat_rad = 0;   ///< alpha_c in rad
};

/// The parameters with what the law derives from them once (rtire/law.h, "Prepared"): what a
/// Model holds and the law evaluates. Made only by Prepare, so the two cannot disagree.
struct Prepared : Params {
  Derived derived{};
};

/// Derives p's constants from its parameters, in place (MakeModel, LoadModel, the model blob and
/// Prepare(Model&) call it on the Model's member): the rest of p's bytes stay as they are.
void PrepareInPlace(Prepared& p) noexcept;
/// A Prepared holding p, derived by PrepareInPlace.
[[nodiscard]] Prepared Prepare(const Params& p) noexcept;

/// What its reader (rtire/law_load.h Load) can be asked beyond the original's behaviour.
struct LoadOptions {
  bool signed_kB = false;  ///< use SCALE_FACTOR_DIM with its sign (B falls with load)
};

/// Validates parameters (spec §10): sigma >= 0, T > 0, T*Cgamma < 1, s_c > 0, alpha_c > 0, R0 > 0, Kz > 0,
/// UMAX > 0, UMIN >= 0, B > 0 at zero load, width > 0, Cgamma >= 0, Cz >= 0. Sets err.key.
Status Validate(const Params& p, LoadError& err) noexcept;

/// Vertical law: F_z = max(0, Kz*pen + Cz*pen_rate), N (never tensile). pen_m > 0 in contact.
Real VerticalForce(const Params& p, Real pen_m, Real pen_rate_mps) noexcept;

/// Steady-state (or lagged-slip) force law, ISO-W outputs at the contact point. Uses
/// in.kappa/alpha (kinematic) and in.kappa_t/alpha_t (lagged) as the original does: friction and
/// lateral force/trail use the lagged slips, F_x and the deep-slip blend the kinematic kappa.
/// Running direction d = +1 if vx >= 0 (incl. -0), else -1, applied to F_x and M_y; kappa and
/// kappa_t are ISO (model.h), the original's running-direction slip is d kappa, formed here.
/// Outputs::kWrench leaves the extras other than Re_m and Rl_m at 0.
ForceOutput Evaluate(const Prepared& p, const SlipInput& in, Outputs outputs = Outputs::kAll) noexcept;

/// The geometry and vertical properties the runtime needs (model.h ModelGeometry).
ModelGeometry Geometry(const Params& p) noexcept;
/// The runtime's zero-slip properties at z (model.h RuntimeProperties): the extras Evaluate
/// reports at zero slip (the same function computes both), without the forces.
RuntimeProperties ZeroSlipProperties(const Prepared& p, const ZeroSlipPoint& z) noexcept;
/// The vertical law in the registry's form (the slips are not used).
inline Real VerticalForce(const Params& p, Real pen_m, Real pen_rate_mps, const SlipInput&) noexcept {
  return VerticalForce(p, pen_m, pen_rate_mps);
}

/// The original's relaxation derivatives (spec §3 D), ISO signs (kappa's rate is the ISO slip's,
/// sign(V_x) times the original's): d(kappa_t)/dt, d(alpha_t)/dt.
/// Zero when sigma < 1e-4 m. Used to check the reference; the runtime uses deflection states.
struct LagRates {
  Real dkappa_t_ps = 0;     ///< 1/s
  Real dalpha_t_radps = 0;  ///< rad/s
};
LagRates LaggedSlipRates(const Params& p, const SlipInput& in) noexcept;

/// The model's friction coefficient at the transient slips, before rtire's floor (spec Q1);
/// Evaluate raises Health::kFrictionFloored when the floor applies.
Real RawFriction(const Params& p, Real kappa_t, Real alpha_t_rad, Real mu_road) noexcept;

/// Degree factor of the original: 45 / ATAN(1.0) with ATAN in REAL*4 (spec §1.2, Q12).
inline constexpr Real kDegPerRad = static_cast<Real>(45.0 / 0.785398185253143310546875);

/// The law's physical facts the rig checks (rtire/law.h LawTraits).
constexpr LawTraits Traits(const Params&) noexcept {
  // harty.md: the contact point moves only with camber; Q33 keeps trail and lead in the wheel's
  // own frame; the combined force is truncated to the ellipse (mu, mu B).
  LawTraits t;
  t.contact_mx_zero_without_camber = true;
  t.mz_mirror_sign = -1;
  t.mz_why = "Harty keeps trail and lead in the wheel's frame (Q33): M_z changes sign";
  return t;
}

}  // namespace rtire::harty
