// Contact-deflection relaxation (runtime.md §5): exact zero-order hold, wind-up limit. The bodies
// are in transient_inline.h (the tyre step inlines them); these are the public entry points.
#include "rtire/transient.h"

#include "transient_inline.h"

namespace rtire {

Real ZohStep(Real x, Real drive, Real lambda_ps, Real dt_s, Real& phi_s) noexcept {
  const detail::ZohGains g = detail::Gains(lambda_ps, dt_s);
  phi_s = g.phi_s;
  return detail::Apply(x, drive, g);
}

Real LowSpeedWeight(Real vx_mps, Real v_low_mps) noexcept {
  return detail::LowSpeedWeight(vx_mps, v_low_mps);
}

Real DeflectionLimit(Real sigma_m, Real slip_sat, Real vs_mps, Real vx_mps, Real v_low_mps) noexcept {
  return detail::DeflectionLimit(sigma_m, slip_sat, vs_mps, vx_mps, v_low_mps);
}

DeflectionStep AdvanceDeflection(const Deflection& d, const RelaxationParams& p, Real vx_mps,
                                 Real vsx_mps, Real vsy_mps, Real dt_s) noexcept {
  return detail::AdvanceDeflection(d, p, vx_mps, vsx_mps, vsy_mps, dt_s);
}

DeflectionRates HostDeflectionRates(const Deflection& d, const RelaxationParams& p, Real vx_mps,
                                    Real vsx_mps, Real vsy_mps) noexcept {
  return detail::HostDeflectionRates(d, p, vx_mps, vsx_mps, vsy_mps);
}

}  // namespace rtire
