// rtire: the common force-law interface. Every law (Harty, linear, HSRI, Fiala, elastic
// foundation, brush, Magic Formula) is a pure, noexcept, allocation-free function
//     ForceOutput Evaluate(const XParams&, const SlipInput&)
// of its parameters and the slip state. No state, no time. The runtime (tire.h) and the tools
// reach every law through the tagged `Model` below.
//
// Axis system: ISO 8855 / TYDEX-W contact frame W at the contact point: x forward in the wheel
// plane, y left, z up along the road normal. SI units throughout.
#pragma once

#include <cmath>
#include <cstdint>
#include <string_view>

#include "rtire/status.h"
#include "rtire/layout_hash.h"
#include "rtire/types.h"

namespace rtire {

/// Slip state at the contact point (ISO-W). Steady state: the transient slips equal the
/// kinematic ones (use MakeSteadyState). In the runtime they come from the deflection states.
struct SlipInput {
  Real Fz_N = 0;           ///< vertical load, N, >= 0 (compression)
  /// Longitudinal slip, ISO: -V_sx/|V_x| (-), for every law: > 0 driving, -1 a locked wheel
  /// running forward, +1 a locked wheel running backwards. Harty and the Magic Formula convert to
  /// their running-direction slip -V_sx/V_x (ADAMS, MFeval) inside. Forward running: the same
  /// number; reverse: the sign flipped (`rtire eval --kappa running` converts a table).
  Real kappa = 0;
  Real alpha_rad = 0;      ///< slip angle, rad: tan(alpha) = V_sy/|V_x|; alpha > 0 gives F_y < 0
  Real gamma_rad = 0;      ///< inclination, rad: > 0 when the wheel top leans to -y (right)
  Real phit_1pm = 0;       ///< turn slip, 1/m (ecosystem-notes §1.3)
  Real vx_mps = 0;         ///< longitudinal speed of the contact point, m/s; sign = running direction
  Real omega_radps = 0;    ///< wheel spin rate about +y_C, rad/s (> 0 forward rolling); see omega_given
  Real p_pa = 0;           ///< inflation pressure, Pa; <= 0 means the model's nominal pressure
  Real mu_road = 1;        ///< road friction scale (-)
  Real kappa_t = 0;        ///< transient (lagged) longitudinal slip (-), ISO as kappa
  Real alpha_t_rad = 0;    ///< transient (lagged) slip angle, rad
  Real pen_rate_mps = 0;   ///< penetration rate, m/s (> 0 compressing); for models whose moments use it
  bool omega_given = false;  ///< omega_radps is meaningful (else the model assumes free rolling)
};

/// The kinematic slips also as the transient ones: steady-state evaluation.
constexpr SlipInput MakeSteadyState(SlipInput in) noexcept {
  in.kappa_t = in.kappa;
  in.alpha_t_rad = in.alpha_rad;
  return in;
}

/// The law's input as the tyre runtime forms it (its laws' runtime entries): SlipInput's
/// fields with the slip angles as their tangents and the inclination with its sine and cosine,
/// the forms the kinematics and the deflections give without inverse trigonometry
/// (tan alpha = V_sy/|V_x|, tan alpha_t = v/sigma_y, sin gamma = y_C . n, cos gamma = |y_C x n|).
/// A law that needs an angle computes it from these (rmath Atan); one that needs a tangent reads it.
/// The runtime puts every field within InputLimits{} (|tan alpha| within kMaxTanAlpha).
struct LawInput {
  Real Fz_N = 0;          ///< vertical load, N, >= 0 (compression)
  Real kappa = 0;         ///< longitudinal slip, ISO -V_sx/|V_x| (-), as SlipInput::kappa
  Real tan_alpha = 0;     ///< tangent of the slip angle (-): V_sy/|V_x|; > 0 gives F_y < 0
  Real gamma_rad = 0;     ///< inclination, rad: > 0 when the wheel top leans to -y
  Real sin_gamma = 0;     ///< sin(gamma_rad) (-)
  Real cos_gamma = 1;     ///< cos(gamma_rad) (-), >= 0
  Real phit_1pm = 0;      ///< turn slip, 1/m
  Real vx_mps = 0;        ///< contact-point longitudinal speed, m/s; sign = running direction
  Real omega_radps = 0;   ///< wheel spin rate about +y_C, rad/s (> 0 forward rolling); given
  Real p_pa = 0;          ///< inflation pressure, Pa; <= 0 means the model's nominal pressure
  Real mu_road = 1;       ///< road friction scale (-)
  Real kappa_t = 0;       ///< transient longitudinal slip (-), ISO as kappa
  Real tan_alpha_t = 0;   ///< tangent of the transient slip angle (-)
  Real pen_rate_mps = 0;  ///< penetration rate, m/s (> 0 compressing)
};

/// The bound of LawInput's slip-angle tangents: tan of the largest double below pi/2, the
/// tangent of InputLimits' alpha_max_rad bound as the law's Tan gives it (-).
inline constexpr Real kMaxTanAlpha = Real(1.633123935319537e16);

/// Derived quantities a law reports beside the wrench (NaN-free; 0 where a law has no notion).
struct ModelExtras {
  Real Re_m = 0;              ///< effective rolling radius used for kappa, m
  Real Rl_m = 0;              ///< loaded radius, m
  Real rho_m = 0;             ///< vertical deflection, m
  Real contact_length_m = 0;  ///< contact length 2a, m
  Real contact_width_m = 0;   ///< contact width 2b, m
  Real trail_m = 0;           ///< pneumatic trail t, m
  Real Mzr_Nm = 0;            ///< residual aligning moment, N m
  Real mu_x = 0;              ///< longitudinal friction coefficient in use (-)
  Real mu_y = 0;              ///< lateral friction coefficient in use (-)
  Real Cx_Npm = 0;            ///< longitudinal carcass stiffness, N/m
  Real Cy_Npm = 0;            ///< lateral carcass stiffness, N/m
  Real Cz_Npm = 0;            ///< vertical stiffness, N/m
  Real Kxk_N = 0;             ///< longitudinal slip stiffness dF_x/dkappa at zero slip, N
  Real Kya_Nprad = 0;         ///< cornering stiffness dF_y/dalpha at zero slip, N/rad (< 0 normal tyre)
  Real sigma_x_m = 0;         ///< longitudinal relaxation length, m (< 1e-4: no lag)
  Real sigma_y_m = 0;         ///< lateral relaxation length, m (< 1e-4: no lag)
  Real kappa_sat = 0;         ///< |kappa| beyond which F_x no longer grows (runtime wind-up limit)
  Real alpha_sat_rad = 0;     ///< |alpha| beyond which F_y no longer grows, rad
};

/// What the tyre runtime needs from a law before the step's evaluation (runtime.md §5): the
/// effective rolling radius, relaxation lengths, zero-slip stiffnesses and saturation slips at
/// the present load. Each is the value the law reports in ModelExtras when evaluated at zero slip
/// with the same load, camber, speed, spin, pressure and friction (tested bit for bit), obtained
/// without evaluating forces (models.h ZeroSlipProperties).
struct RuntimeProperties {
  Real Re_m = 0;           ///< effective rolling radius, m (ModelExtras::Re_m)
  Real sigma_x_m = 0;      ///< longitudinal relaxation length, m (< 1e-4: no lag)
  Real sigma_y_m = 0;      ///< lateral relaxation length, m (< 1e-4: no lag)
  Real Kxk_N = 0;          ///< longitudinal slip stiffness at zero slip, N
  Real Kya_Nprad = 0;      ///< cornering stiffness at zero slip, N/rad (< 0 normal tyre)
  Real kappa_sat = 0;      ///< |kappa| beyond which F_x no longer grows (-)
  Real alpha_sat_rad = 0;  ///< |alpha| beyond which F_y no longer grows, rad
};

/// The operating point of ZeroSlipProperties: a zero-slip SlipInput's remaining fields, already
/// sanitised as SanitizeSlipInput would (models.cpp does it once for every law).
struct ZeroSlipPoint {
  Real Fz_N = 0;         ///< vertical load, N, in [0, Fz_max]
  Real gamma_rad = 0;    ///< inclination, rad
  Real vx_mps = 0;       ///< contact-point longitudinal speed, m/s
  Real omega_radps = 0;  ///< spin rate, rad/s (given: omega_given = true)
  Real p_pa = 0;         ///< inflation pressure, Pa (<= 0: nominal)
  Real mu_road = 1;      ///< road friction scale (-)
};

/// Geometry and vertical properties the runtime needs from any law.
struct ModelGeometry {
  Real R0_m = 0;          ///< unloaded radius, m
  Real width_m = 0;       ///< tread width, m
  Real crown_radius_m = 0;  ///< toroidal crown radius, m (0: disc geometry)
  Real Kz_Npm = 0;        ///< vertical stiffness at nominal load, N/m
  Real Cz_Nspm = 0;       ///< vertical damping, N s/m: VerticalForce(rho, v) = max(0, VerticalForce(rho, 0) + Cz_Nspm v)
  Real vx_low_mps = 1;    ///< low-speed threshold the law's file gives (VXLOW), m/s
  Real Fz_rated_N = 0;    ///< the law's nominal (rated) load, N; 0 if the law has none
  const char* Fz_rated_key = "";  ///< its property-file key ("FNOMIN", "RATED_LOAD"), "" if none
};

/// Forces and moments at the contact point, ISO-W, plus extras and health.
struct ForceOutput {
  Real Fx_N = 0;   ///< longitudinal force, N (> 0 forward)
  Real Fy_N = 0;   ///< lateral force, N (> 0 left)
  Real Fz_N = 0;   ///< vertical load, N (>= 0)
  Real Mx_Nm = 0;  ///< overturning moment about x_W, N m
  Real My_Nm = 0;  ///< rolling-resistance moment about y_W, N m (< 0 opposes forward rolling)
  Real Mz_Nm = 0;  ///< aligning moment about z_W, N m
  ModelExtras extras{};
  Health health{};
};

/// What a law call computes beside the wrench, F_z and health. The extras cost a law 10-25 % of
/// its call; a real-time step that does not read them skips them (TireConfig::law_extras).
enum class Outputs : std::uint8_t {
  kAll = 0,     ///< wrench, health and every ModelExtras field (the default)
  /// Wrench, health, ModelExtras::Re_m and Rl_m. Harty and the Magic Formula leave the other
  /// extras 0; linear and Fiala all but rho_m and Cz_Npm; HSRI and foundation the zero-slip ones
  /// (K_xk, K_ya, sigma, the saturation slips); the brush computes them anyway.
  kWrench = 1,
};

/// How a law bounds the combined force (LawTraits::bound).
enum class FrictionBound : std::uint8_t {
  kNone = 0,  ///< no bound: the force grows without limit (linear law)
  kEllipse,   ///< (F_x/mu_x F_z)^2 + (F_y/mu_y F_z)^2 <= 1 (a circle when mu_x = mu_y)
  kPerAxis,   ///< |F_x| <= mu_x F_z and |F_y| <= mu_y F_z separately (Fiala: resultant up to sqrt 2)
  kWeighting, ///< the Magic Formula's: weighting functions G_xa, G_yk <= 1, each combined force
              ///< within its pure-slip force (|F_x| <= |F_x0|, |F_y - S_Vyk| <= |F_y0|)
};

/// A law's physical facts, stated by the law itself (each law's Traits(const Params&)) and read
/// by the rig's checks (docs/rig.md, "Which checks apply to which law"): a check whose property
/// the law does not have is reported "n/a (reason)", never dropped. The reasons quote
/// docs/models.md and docs/magic-formula.md. What a law mirrors between forward and reverse is
/// measured on the law itself, not stated here.
struct LawTraits {
  bool camber_force = true;        ///< F_y responds to camber (sign towards the lean)
  const char* no_camber_why = "";  ///< why not, when !camber_force
  FrictionBound bound = FrictionBound::kEllipse;
  const char* no_bound_why = "";   ///< why not, when bound == kNone
  bool flags_saturation = true;    ///< the law raises Health::kSaturated where it truncates; else
                                   ///< "truncation reached" means the bound is approached (>= 90 %)
  bool contact_mx_zero_without_camber = false;  ///< contact M_x is exactly 0 at zero camber
  Real mz_mirror_sign = 1;         ///< reverse M_z = sign * forward M_z; -1: the law keeps its
                                   ///< trail in the wheel's frame, +1: the trail follows the motion
  const char* mz_why = "";         ///< why M_z mirrors with that sign
};

// Prepared: each law's `Prepared` is its `Params` (the file's parameters, nothing else) with the
// constants the law derives from them once, derived in place by the law's
// `PrepareInPlace(Prepared&)` (`Prepare(const Params&)` returns a Prepared made through it). A
// Model holds the Prepared (MakeModel and LoadModel prepare its member in place), the law
// evaluates it (only on a Prepared: its constants are never derived per call), the model blob
// stores the Params alone and prepares on load. A law that derives nothing has
// `using Prepared = Params`.

/// The simple laws (linear, HSRI, Fiala, foundation, brush) form kappa and alpha with |V_x| and
/// return the moment of forward running in reverse too (docs/models.md "Reverse running"): M_z
/// is odd in (alpha, gamma), so in the antiphase reverse it changes sign.
inline constexpr const char* kSimpleLawMzWhy =
    "M_z is the forward-running moment in reverse too (docs/models.md, Reverse running): it changes sign";

/// The traits the simple laws share (M_z mirrors with sign -1, kSimpleLawMzWhy); each law's
/// Traits adjusts what differs.
constexpr LawTraits SimpleLawTraits() noexcept {
  LawTraits t;
  t.mz_mirror_sign = -1;
  t.mz_why = kSimpleLawMzWhy;
  return t;
}

/// A law parameter (SI) is zero or has a magnitude in [kMinParamMagnitude, kMaxParamMagnitude].
/// Beyond, a product with a load or a division by the value overflows (1e308 N/m, 1e-308 m):
/// the .tir loaders (ParamReader) and every law's Validate reject such a value. Shipped and
/// reference files use magnitudes from 1e-7 to 1e7.
inline constexpr double kMaxParamMagnitude = 1e20;
inline constexpr double kMinParamMagnitude = 1e-20;
/// True for zero or a finite magnitude within the bounds above (false for NaN and infinities).
inline bool ParamMagnitudeSane(double v) noexcept {
  const double a = std::abs(v);
  return a <= kMaxParamMagnitude && (!(a > 0) || a >= kMinParamMagnitude);
}

/// Bounds beyond which an input is "absurd": clamped and flagged before any law sees it.
struct InputLimits {
  Real Fz_max_N = Real(1e6);
  Real kappa_max = Real(100);
  Real alpha_max_rad = Real(1.5707963267948966);  ///< pi/2: tan(alpha) beyond is meaningless
  Real gamma_max_rad = Real(3.141592653589793);
  Real phit_max_1pm = Real(1e3);
  Real vx_max_mps = Real(1e3);
  Real omega_max_radps = Real(1e4);
  Real p_max_pa = Real(1e8);
  Real mu_road_max = Real(10);
  Real pen_rate_max_mps = Real(1e3);
};

/// Replaces non-finite fields by safe values (0 slips, 0 load, mu_road 1, nominal pressure) and
/// clamps absurd ones, raising kNonFiniteInput / kInputClamped. Pure; every law calls it first.
SlipInput SanitizeSlipInput(const SlipInput& in, const InputLimits& lim, Health& health) noexcept;

/// True when every field is finite and within `lim` (NaN fails every comparison), i.e. when
/// SanitizeSlipInput would return the input unchanged with no bit raised. The common case of a
/// law call: a compare and a branch per field, no copy.
inline bool SlipInputWithin(const SlipInput& s, const InputLimits& lim) noexcept {
  return s.Fz_N >= 0 && s.Fz_N <= lim.Fz_max_N && std::abs(s.kappa) <= lim.kappa_max &&
         std::abs(s.kappa_t) <= lim.kappa_max && std::abs(s.alpha_rad) <= lim.alpha_max_rad &&
         std::abs(s.alpha_t_rad) <= lim.alpha_max_rad && std::abs(s.gamma_rad) <= lim.gamma_max_rad &&
         std::abs(s.vx_mps) <= lim.vx_max_mps && s.mu_road >= 0 && s.mu_road <= lim.mu_road_max &&
         std::abs(s.phit_1pm) <= lim.phit_max_1pm && std::abs(s.omega_radps) <= lim.omega_max_radps &&
         std::abs(s.p_pa) <= lim.p_max_pa && std::abs(s.pen_rate_mps) <= lim.pen_rate_max_mps;
}

/// The input itself when it is within the limits (no copy), else its sanitised copy in `scratch`
/// with the bits raised in `health`. Laws use it as `const SlipInput& in = SanitizedView(...)`.
inline const SlipInput& SanitizedView(const SlipInput& raw, const InputLimits& lim,
                                      SlipInput& scratch, Health& health) noexcept {
  if (SlipInputWithin(raw, lim)) return raw;
  scratch = SanitizeSlipInput(raw, lim, health);
  return scratch;
}

}  // namespace rtire
