// Contact-deflection relaxation (runtime.md §5): exact zero-order hold, wind-up limit.
#include "rtire/transient.h"

#include <algorithm>
#include <cmath>

namespace rtire {

namespace {
constexpr Real kPi = Real(3.141592653589793);
}  // namespace

Real ZohStep(Real x, Real drive, Real lambda_ps, Real dt_s, Real& phi_s) noexcept {
  if (!(lambda_ps > 0)) {
    phi_s = dt_s;  // the lambda -> 0 limit: pure integration
    return x + drive * dt_s;
  }
  const Real em1 = std::expm1(-lambda_ps * dt_s);  // e^(-lambda dt) - 1, accurate for small steps
  phi_s = -em1 / lambda_ps;
  return x + em1 * x + drive * phi_s;
}

Real LowSpeedWeight(Real vx_mps, Real v_low_mps) noexcept {
  const Real a = std::abs(vx_mps);
  if (!(a < v_low_mps)) return Real(0);
  return Real(0.5) * (Real(1) + std::cos(kPi * a / v_low_mps));
}

Real DeflectionLimit(Real sigma_m, Real slip_sat, Real vs_mps, Real vx_mps, Real v_low_mps) noexcept {
  const Real slip_now = std::abs(vs_mps) / std::max(std::abs(vx_mps), v_low_mps);
  return sigma_m * std::max(slip_sat, slip_now);
}

namespace {

// One direction: ZOH then the wind-up clamp. Returns the new deflection.
Real AdvanceOne(Real x, Real drive, Real sigma_m, Real sat, Real vs_mps, Real vx_mps,
                Real v_low_mps, Real dt_s, Real& phi_s, bool& limited) noexcept {
  if (sigma_m < kNoLagSigma_m) {
    phi_s = 0;
    return 0;  // no lag: the caller uses the kinematic slip
  }
  const Real lambda_ps = std::abs(vx_mps) / sigma_m;
  const Real next = ZohStep(x, drive, lambda_ps, dt_s, phi_s);
  const Real lim = DeflectionLimit(sigma_m, sat, vs_mps, vx_mps, v_low_mps);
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

}  // namespace

DeflectionStep AdvanceDeflection(const Deflection& d, const RelaxationParams& p, Real vx_mps,
                                 Real vsx_mps, Real vsy_mps, Real dt_s) noexcept {
  DeflectionStep s;
  s.next.u_m = AdvanceOne(d.u_m, -vsx_mps, p.sigma_x_m, p.kappa_sat, vsx_mps, vx_mps, p.v_low_mps,
                          dt_s, s.phi_x_s, s.limited);
  s.next.v_m = AdvanceOne(d.v_m, vsy_mps, p.sigma_y_m, std::tan(p.alpha_sat_rad), vsy_mps, vx_mps,
                          p.v_low_mps, dt_s, s.phi_y_s, s.limited);
  return s;
}

}  // namespace rtire
