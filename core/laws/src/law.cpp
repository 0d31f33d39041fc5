#include "rtire/law.h"

#include <cmath>

namespace rtire {
namespace {

// Replaces a non-finite value by `safe`, clamps to [lo, hi]; raises the matching bit.
// Fast path first: one range test accepts every finite in-range value (NaN fails both
// comparisons, +-Inf fails one), so the common case costs two compares; the rest is unchanged.
Real Clean(Real v, Real safe, Real lo, Real hi, Health& h) noexcept {
  if (v >= lo && v <= hi) return v;
  if (!std::isfinite(v)) {
    h.Raise(Health::kNonFiniteInput);
    return safe;
  }
  if (v < lo) {
    h.Raise(Health::kInputClamped);
    return lo;
  }
  if (v > hi) {
    h.Raise(Health::kInputClamped);
    return hi;
  }
  return v;
}

}  // namespace

SlipInput SanitizeSlipInput(const SlipInput& in, const InputLimits& lim, Health& h) noexcept {
  if (SlipInputWithin(in, lim)) return in;
  SlipInput s = in;
  s.Fz_N = Clean(in.Fz_N, Real(0), Real(0), lim.Fz_max_N, h);
  s.kappa = Clean(in.kappa, Real(0), -lim.kappa_max, lim.kappa_max, h);
  s.kappa_t = Clean(in.kappa_t, s.kappa, -lim.kappa_max, lim.kappa_max, h);
  s.alpha_rad = Clean(in.alpha_rad, Real(0), -lim.alpha_max_rad, lim.alpha_max_rad, h);
  s.alpha_t_rad = Clean(in.alpha_t_rad, s.alpha_rad, -lim.alpha_max_rad, lim.alpha_max_rad, h);
  s.gamma_rad = Clean(in.gamma_rad, Real(0), -lim.gamma_max_rad, lim.gamma_max_rad, h);
  s.phit_1pm = Clean(in.phit_1pm, Real(0), -lim.phit_max_1pm, lim.phit_max_1pm, h);
  s.vx_mps = Clean(in.vx_mps, Real(0), -lim.vx_max_mps, lim.vx_max_mps, h);
  s.omega_radps = Clean(in.omega_radps, Real(0), -lim.omega_max_radps, lim.omega_max_radps, h);
  s.p_pa = Clean(in.p_pa, Real(0), -lim.p_max_pa, lim.p_max_pa, h);
  s.mu_road = Clean(in.mu_road, Real(1), Real(0), lim.mu_road_max, h);
  s.pen_rate_mps = Clean(in.pen_rate_mps, Real(0), -lim.pen_rate_max_mps, lim.pen_rate_max_mps, h);
  return s;
}

}  // namespace rtire
