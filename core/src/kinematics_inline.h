// The body of rtire/kinematics.h's ComputeSlip, always inlined into the tyre step: the slips then
// reach the step in registers instead of through a returned struct and a call across translation
// units (measured -13 instructions per step). kinematics.cpp's ComputeSlip calls this, so there
// is one body. (ComputeContact inlined the same way saved only 5 more: not done.)
#pragma once

#include <algorithm>
#include <cmath>

#include "rmath_inline.h"  // deterministic elementary functions (rtire/rmath.h), inline
#include "rtire/kinematics.h"

namespace rtire::detail {

RTIRE_RMATH_INLINE KinematicSlip ComputeSlip(Real vx_mps, Real vy_mps, Real yaw_rate_radps, Real omega_radps,
                                             Real Re_m, Real v_eps_mps) noexcept {
  KinematicSlip s;
  s.vsx_mps = vx_mps - Re_m * omega_radps;
  s.vsy_mps = vy_mps;
  const Real den_mps = std::max(std::abs(vx_mps), v_eps_mps);  // named floor, never a bare 1/|V_x|
  s.kappa = -s.vsx_mps / den_mps;
  s.alpha_rad = rmath::inl::Atan(s.vsy_mps / den_mps);
  s.phit_1pm = -yaw_rate_radps / den_mps;
  return s;
}

}  // namespace rtire::detail
