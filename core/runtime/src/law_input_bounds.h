// The law input's bounds (law.h LawInput), private to the runtime: the relaxation step
// (tire.cpp) and the rigid ring's patch (ring.cpp) check the input they form here, once, and
// call the law through its runtime entry, which does not check again (runtime_entries.h).
#pragma once

#include <cmath>

#include "rmath_inline.h"
#include "rtire/law.h"
#include "rtire/model.h"
#include "rtire/status.h"
#include "rtire/types.h"

// A rare path kept out of line, so that its locals are not in the step's frame.
#if defined(__GNUC__)
#define RTIRE_LAW_INPUT_OUT_OF_LINE __attribute__((noinline))
#else
#define RTIRE_LAW_INPUT_OUT_OF_LINE
#endif

namespace rtire::detail {

// The law's input bounds (model.h InputLimits: the ones every law assumes). The step checks the
// law's input here, once, and calls the law without its own check (runtime_entries.h). Configure
// ties slip_limits, wheel_limits and the built-in road to these bounds (LawLimitsTied), so F_z,
// gamma, omega, p and mu_road are within them already. The slips the step forms and the
// contact-point speeds are not: |kappa| reaches millions at standstill under a spinning wheel, the
// damping terms push kappa_t and alpha_t beyond their bounds, V_x and the penetration rate of
// the contact point add the carrier's rotation to the wheel-centre speed.
inline constexpr InputLimits kLawLimits{};

// The slip angles' bound as tangents (law.h kMaxTanAlpha: InputLimits' alpha_max_rad).
RTIRE_RMATH_INLINE bool FormedInputWithin(const LawInput& s) noexcept {
  return std::abs(s.kappa) <= kLawLimits.kappa_max && std::abs(s.kappa_t) <= kLawLimits.kappa_max &&
         std::abs(s.tan_alpha) <= kMaxTanAlpha && std::abs(s.tan_alpha_t) <= kMaxTanAlpha &&
         std::abs(s.phit_1pm) <= kLawLimits.phit_max_1pm && std::abs(s.vx_mps) <= kLawLimits.vx_max_mps &&
         std::abs(s.pen_rate_mps) <= kLawLimits.pen_rate_max_mps;
}

// The operating point of a law call: LawInput's fields that are not slips.
struct LawPoint {
  Real Fz_N = 0;          // vertical load, N, >= 0
  Real gamma_rad = 0;     // inclination, rad (> 0 wheel top leaning to -y)
  Real sin_gamma = 0;     // sin(gamma_rad) (-)
  Real cos_gamma = 1;     // cos(gamma_rad) (-), >= 0
  Real vx_mps = 0;        // contact-point longitudinal speed, m/s; sign = running direction
  Real omega_radps = 0;   // wheel spin rate, rad/s (> 0 forward rolling)
  Real p_pa = 0;          // inflation pressure, Pa (<= 0: nominal)
  Real mu_road = 1;       // road friction scale (-)
  Real pen_rate_mps = 0;  // penetration rate, m/s (> 0 compressing)
};

// The law's input as both steps form it (the relaxation step and the ring's patch): the
// kinematic slips (ISO kappa, tan alpha, turn slip phi_t in 1/m) faded out with the low-speed
// weight w in [0, 1] and the transient slips (kappa_t, tan alpha_t) faded in, because the
// kinematic slips are not defined at standstill. Not checked: FormedInputWithin next.
RTIRE_RMATH_INLINE LawInput FormLawInput(const LawPoint& at, Real w, Real kappa_kin, Real tan_alpha_kin,
                                         Real phit_kin_1pm, Real kappa_t, Real tan_alpha_t) noexcept {
  const Real fade = Real(1) - w;
  LawInput s;
  s.Fz_N = at.Fz_N;
  s.kappa = fade * kappa_kin + w * kappa_t;
  s.tan_alpha = fade * tan_alpha_kin + w * tan_alpha_t;
  s.gamma_rad = at.gamma_rad;
  s.sin_gamma = at.sin_gamma;
  s.cos_gamma = at.cos_gamma;
  s.phit_1pm = fade * phit_kin_1pm;
  s.vx_mps = at.vx_mps;
  s.omega_radps = at.omega_radps;
  s.p_pa = at.p_pa;
  s.mu_road = at.mu_road;
  s.kappa_t = kappa_t;
  s.tan_alpha_t = tan_alpha_t;
  s.pen_rate_mps = at.pen_rate_mps;
  return s;
}

// SanitizeSlipInput's rule for one value (law.cpp): non-finite -> safe (kNonFiniteInput), beyond
// +-bound -> clamped (kInputClamped), else as is.
inline Real CleanSlip(Real v, Real safe, Real bound, Health& health) noexcept {
  if (std::abs(v) <= bound) return v;
  if (!std::isfinite(v)) {
    health.Raise(Health::kNonFiniteInput);
    return safe;
  }
  health.Raise(Health::kInputClamped);
  return v < 0 ? -bound : bound;
}

// The slips the step formed, clamped into the law's bounds (kInputClamped into `health`) as
// SanitizeSlipInput clamps a SlipInput: the transient slips fall back to the kinematic ones. The
// other fields are within the bounds already (Configure: LawLimitsTied). Out of line: a rare path.
RTIRE_LAW_INPUT_OUT_OF_LINE inline void ClampFormedInput(LawInput& s, Health& health) noexcept {
  const InputLimits& lim = kLawLimits;
  s.kappa = CleanSlip(s.kappa, Real(0), lim.kappa_max, health);
  s.kappa_t = CleanSlip(s.kappa_t, s.kappa, lim.kappa_max, health);
  s.tan_alpha = CleanSlip(s.tan_alpha, Real(0), kMaxTanAlpha, health);
  s.tan_alpha_t = CleanSlip(s.tan_alpha_t, s.tan_alpha, kMaxTanAlpha, health);
  s.phit_1pm = CleanSlip(s.phit_1pm, Real(0), lim.phit_max_1pm, health);
  s.vx_mps = CleanSlip(s.vx_mps, Real(0), lim.vx_max_mps, health);
  s.pen_rate_mps = CleanSlip(s.pen_rate_mps, Real(0), lim.pen_rate_max_mps, health);
}

}  // namespace rtire::detail
