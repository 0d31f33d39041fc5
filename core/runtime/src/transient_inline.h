// The bodies of rtire/transient.h's AdvanceDeflection and LowSpeedWeight, always inlined into the
// tyre step: the relaxation parameters and the result stay in registers instead of going through
// memory and a call across translation units. transient.cpp's public functions call these, so
// each has one body.
#pragma once

#include <algorithm>
#include <cmath>

#include "rmath_inline.h"  // deterministic elementary functions, inline
#include "rtire/transient.h"

namespace rtire::detail {

// The ZOH gains of one step: e^(-lambda dt) - 1 and phi = -expm1(-lambda dt)/lambda (phi = dt
// as lambda -> 0). Both directions share them when sigma_x = sigma_y (one expm1 per step).
struct ZohGains {
  Real em1 = 0;          // e^(-lambda dt) - 1
  Real phi_s = 0;        // sensitivity of x+ to the drive, s
  bool decays = false;   // lambda > 0
};

RTIRE_RMATH_INLINE ZohGains Gains(Real lambda_ps, Real dt_s) noexcept {
  ZohGains g;
  if (!(lambda_ps > 0)) {
    g.phi_s = dt_s;  // the lambda -> 0 limit: pure integration
    return g;
  }
  g.em1 = rmath::inl::Expm1(-lambda_ps * dt_s);  // e^(-lambda dt) - 1, accurate for small steps
  g.phi_s = -g.em1 / lambda_ps;
  g.decays = true;
  return g;
}

RTIRE_RMATH_INLINE Real Apply(Real x, Real drive, const ZohGains& g) noexcept {
  return g.decays ? x + g.em1 * x + drive * g.phi_s : x + drive * g.phi_s;
}

RTIRE_RMATH_INLINE Real DeflectionLimit(Real sigma_m, Real slip_sat, Real vs_mps, Real vx_mps,
                                        Real v_low_mps) noexcept {
  const Real slip_now = std::abs(vs_mps) / std::max(std::abs(vx_mps), v_low_mps);
  return sigma_m * std::max(slip_sat, slip_now);
}

// One direction: ZOH (gains g) then the wind-up clamp at +-lim. Returns the new deflection.
RTIRE_RMATH_INLINE Real AdvanceOne(Real x, Real drive, const ZohGains& g, Real lim, Real& phi_s,
                                   bool& limited) noexcept {
  const Real next = Apply(x, drive, g);
  phi_s = g.phi_s;
  if (next > lim) {
    limited = true;
    phi_s = 0;  // clamped: no longer sensitive to the drive
    return lim;
  }
  if (next < -lim) {
    limited = true;
    phi_s = 0;
    return -lim;
  }
  return next;
}

// transient.h LowSpeedWeight: 1/2 (1 + cos(pi |V_x| / V_low)) below V_low, else 0.
RTIRE_RMATH_INLINE Real LowSpeedWeight(Real vx_mps, Real v_low_mps) noexcept {
  constexpr Real kPi = Real(3.141592653589793);
  const Real a = std::abs(vx_mps);
  if (!(a < v_low_mps)) return Real(0);
  return Real(0.5) * (Real(1) + rmath::inl::Cos(kPi * a / v_low_mps));
}

// The low-speed damping k_low (Pacejka's k_Vlow), N s/m: fixed_Nspm when > 0, else zeta times
// critical damping of the deflection spring K/sigma (N/m) against the carried mass F_z/g (kg).
RTIRE_RMATH_INLINE Real LowSpeedDamping(Real fixed_Nspm, Real zeta, Real mass_kg, Real K_N, Real sigma_m) noexcept {
  return fixed_Nspm > 0 ? fixed_Nspm : zeta * Real(2) * std::sqrt(mass_kg * K_N / sigma_m);
}

RTIRE_RMATH_INLINE bool SameLength(Real a, Real b) noexcept { return !(a < b) && !(a > b); }

RTIRE_RMATH_INLINE DeflectionStep AdvanceDeflection(const Deflection& d, const RelaxationParams& p,
                                                    Real vx_mps, Real vsx_mps, Real vsy_mps,
                                                    Real dt_s) noexcept {
  DeflectionStep s;
  const bool lag_x = p.sigma_x_m >= kNoLagSigma_m;
  const bool lag_y = p.sigma_y_m >= kNoLagSigma_m;
  const Real abs_vx = std::abs(vx_mps);
  ZohGains gx, gy;
  if (lag_x) gx = Gains(abs_vx / p.sigma_x_m, dt_s);
  if (lag_y) gy = lag_x && SameLength(p.sigma_x_m, p.sigma_y_m) ? gx : Gains(abs_vx / p.sigma_y_m, dt_s);
  // No lag: deflection 0 and phi 0 (the caller uses the kinematic slip).
  if (lag_x) {
    const Real lim = DeflectionLimit(p.sigma_x_m, p.kappa_sat, vsx_mps, vx_mps, p.v_low_mps);
    s.next.u_m = AdvanceOne(d.u_m, -vsx_mps, gx, lim, s.phi_x_s, s.limited);
  }
  if (lag_y) {
    const Real tan_sat = p.tan_alpha_sat >= 0 ? p.tan_alpha_sat : rmath::inl::Tan(p.alpha_sat_rad);
    const Real lim = DeflectionLimit(p.sigma_y_m, tan_sat, vsy_mps, vx_mps, p.v_low_mps);
    s.next.v_m = AdvanceOne(d.v_m, vsy_mps, gy, lim, s.phi_y_s, s.limited);
  }
  return s;
}

// One direction of the host-integrated form: x is the host's deflection, drive its ODE drive
// (-V_sx or V_sy), lambda = |V_x|/sigma, lim the wind-up limit, k_back = max(|V_x|, V_low)/sigma.
RTIRE_RMATH_INLINE Real HostRateOne(Real x, Real drive, Real lambda_ps, Real lim, Real k_back_ps,
                                    Real& used, bool& limited) noexcept {
  used = std::clamp(x, -lim, lim);
  const Real rate = drive - lambda_ps * x;
  if (!(std::abs(x) >= lim)) return rate;
  limited = true;
  // At or beyond the limit: never further out; back to the limit when beyond it.
  const bool outward = x > 0 ? rate > 0 : rate < 0;
  return outward ? -k_back_ps * (x - used) : rate;
}

RTIRE_RMATH_INLINE DeflectionRates HostDeflectionRates(const Deflection& d, const RelaxationParams& p,
                                                       Real vx_mps, Real vsx_mps, Real vsy_mps) noexcept {
  DeflectionRates r;
  const Real abs_vx = std::abs(vx_mps);
  const Real v_back = std::max(abs_vx, p.v_low_mps);
  if (p.sigma_x_m >= kNoLagSigma_m) {
    const Real lim = DeflectionLimit(p.sigma_x_m, p.kappa_sat, vsx_mps, vx_mps, p.v_low_mps);
    r.rate.u_m = HostRateOne(d.u_m, -vsx_mps, abs_vx / p.sigma_x_m, lim, v_back / p.sigma_x_m,
                             r.used.u_m, r.limited);
  }
  if (p.sigma_y_m >= kNoLagSigma_m) {
    const Real tan_sat = p.tan_alpha_sat >= 0 ? p.tan_alpha_sat : rmath::inl::Tan(p.alpha_sat_rad);
    const Real lim = DeflectionLimit(p.sigma_y_m, tan_sat, vsy_mps, vx_mps, p.v_low_mps);
    r.rate.v_m = HostRateOne(d.v_m, vsy_mps, abs_vx / p.sigma_y_m, lim, v_back / p.sigma_y_m,
                             r.used.v_m, r.limited);
  }
  return r;
}

}  // namespace rtire::detail
