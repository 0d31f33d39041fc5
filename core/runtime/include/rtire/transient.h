// rtire: transient slip with contact-deflection states (runtime.md §5). Pure functions.
//
// The relaxation is modelled with the deflections u (longitudinal) and v (lateral) of the contact
// point, not with lagged slips, so nothing divides by the speed and the tyre is a damped spring
// at standstill:
//     du/dt = -V_sx - (|V_x|/sigma_x) u        kappa' = u / sigma_x
//     dv/dt =  V_sy - (|V_x|/sigma_y) v        tan(alpha') = v / sigma_y
// At constant speed the steady state is kappa' = kappa, alpha' = alpha exactly. The update is the
// exact zero-order hold over one step (inputs held): unconditionally stable for every dt and
// speed, including zero and reverse.
#pragma once

#include "rtire/types.h"

namespace rtire {

/// A relaxation length below this means "no lag" (the deflection follows the slip at once).
inline constexpr Real kNoLagSigma_m = Real(1e-4);

/// The two contact deflections (part of TireState).
struct Deflection {
  Real u_m = 0;  ///< longitudinal deflection, m (kappa' = u/sigma_x; > 0 driving)
  Real v_m = 0;  ///< lateral deflection, m (tan alpha' = v/sigma_y; > 0 for alpha > 0)
};

/// What the update needs from the model and the runtime configuration, for one step.
struct RelaxationParams {
  Real sigma_x_m = 0;      ///< longitudinal relaxation length, m (< kNoLagSigma_m: no lag)
  Real sigma_y_m = 0;      ///< lateral relaxation length, m (< kNoLagSigma_m: no lag)
  Real kappa_sat = 0;      ///< |kappa| at which the model's F_x saturates (wind-up limit), > 0
  Real alpha_sat_rad = 0;  ///< |alpha| at which the model's F_y saturates, rad, in (0, pi/2)
  Real v_low_mps = 1;      ///< low-speed threshold V_low, m/s (> 0)
  /// tan(alpha_sat_rad) when the caller has it already (>= 0; the Tire keeps it while alpha_sat
  /// does not change), < 0: computed here.
  Real tan_alpha_sat = -1;
};

/// Exact ZOH update of dx/dt = drive - lambda x over dt_s with drive and lambda >= 0 held:
///   x+ = x e^(-lambda dt) + drive phi,   phi = -expm1(-lambda dt)/lambda  (phi = dt as lambda -> 0).
/// `phi_s` returns phi (s), the sensitivity of x+ to the drive.
Real ZohStep(Real x, Real drive, Real lambda_ps, Real dt_s, Real& phi_s) noexcept;

/// Low-speed weight w = ½(1 + cos(pi |V_x| / V_low)) for |V_x| < V_low, else 0. C1, in [0, 1];
/// 1 at standstill.
Real LowSpeedWeight(Real vx_mps, Real v_low_mps) noexcept;

/// Wind-up limit of a deflection: sigma * max(slip_sat, |V_s| / max(|V_x|, V_low)). The
/// deflection may never exceed what saturates the force or what the present slip justifies, so
/// after a slide the force recovers at once; in steady state above V_low it never binds.
Real DeflectionLimit(Real sigma_m, Real slip_sat, Real vs_mps, Real vx_mps, Real v_low_mps) noexcept;

/// One step of both deflections (ZOH, then the wind-up limit). With sigma < kNoLagSigma_m the
/// deflection is set to its steady state sigma*slip (i.e. no lag; the caller uses the kinematic
/// slip). Sensitivities d(u+)/d(V_sx) = -phi_x and d(v+)/d(V_sy) = phi_y are returned for
/// linearised wheel-spin integrators (Corner).
struct DeflectionStep {
  Deflection next{};     ///< deflections after the step
  Real phi_x_s = 0;      ///< ZOH gain of the longitudinal drive, s
  Real phi_y_s = 0;      ///< ZOH gain of the lateral drive, s
  bool limited = false;  ///< the wind-up limit bound this step
};
DeflectionStep AdvanceDeflection(const Deflection& d, const RelaxationParams& p, Real vx_mps,
                                 Real vsx_mps, Real vsy_mps, Real dt_s) noexcept;

/// The host-integrated form of the same equations (an STI host integrates the deflections:
/// port/sti): at the host's deflection d, the deflection the force uses and d's time derivative.
/// Within the wind-up limit: `used` = d and rate = the ODE's right-hand side
/// (du/dt = -V_sx - |V_x|/sigma_x u, dv/dt = V_sy - |V_x|/sigma_y v). Beyond it, `used` is the
/// limit (the force is released at once, as the step's clamp does) and a rate that drives d
/// outward is replaced by a return to the limit at max(|V_x|, V_low)/sigma. Without lag
/// (sigma < kNoLagSigma_m) that direction's used deflection and rate are 0.
struct DeflectionRates {
  Deflection used{};     ///< deflections the force uses, m
  Deflection rate{};     ///< du/dt, dv/dt, m/s
  bool limited = false;  ///< d was at or beyond the wind-up limit
};
DeflectionRates HostDeflectionRates(const Deflection& d, const RelaxationParams& p, Real vx_mps,
                                    Real vsx_mps, Real vsy_mps) noexcept;

}  // namespace rtire
