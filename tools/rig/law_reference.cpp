// The law's own steady state and declared ranges, for the rig's verdicts (law_reference.h).
#include "rig/law_reference.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rtire::rig {
namespace {

constexpr Real kRad2Deg = Real(57.29577951308232);

// Clamps a ramp's ends into [-lim, lim]; notes "<what> A deg -> B deg: KEY" when it changes.
Ramp ClipSymmetric(const Ramp& r, Real lim, const char* what, const char* key, std::vector<std::string>& notes) {
  Ramp c = r;
  c.v0 = std::clamp(r.v0, -lim, lim);
  c.v1 = std::clamp(r.v1, -lim, lim);
  const Real before = std::max(std::abs(r.v0), std::abs(r.v1));
  if (before > lim) {
    char b[160];
    std::snprintf(b, sizeof b, "%s %.3g deg -> %.3g deg: %s", what, static_cast<double>(before * kRad2Deg),
                  static_cast<double>(lim * kRad2Deg), key);
    notes.push_back(b);
  }
  return c;
}

// The smaller side of a range [lo, hi] around zero and the key that sets it.
void SymmetricLimit(Real lo, Real hi, const char* lo_key, const char* hi_key, Real& lim, const char*& key) {
  if (-lo < hi) {
    lim = -lo;
    key = lo_key;
  } else {
    lim = hi;
    key = hi_key;
  }
}

}  // namespace

namespace {

// The law's input as the runtime gave it at the sample (transient slips, turn slip, penetration rate).
SlipInput RuntimeInput(const Sample& s) noexcept {
  SlipInput in;
  in.Fz_N = s.Fz_N;
  in.kappa = s.kappa;
  in.alpha_rad = s.alpha_rad;
  in.gamma_rad = s.gamma_rad;
  in.phit_1pm = s.phit_1pm;
  in.vx_mps = s.vx_mps;
  in.omega_radps = s.omega_radps;
  in.omega_given = true;
  in.kappa_t = s.kappa_t;
  in.alpha_t_rad = s.alpha_t_rad;
  in.pen_rate_mps = s.pen_rate_mps;
  return in;
}

}  // namespace

ForceOutput LawSteadyStateAt(const Model& m, const Sample& s, Real kappa, Real alpha_rad, Real gamma_rad) noexcept {
  // The steady state: the kinematic slips as the transient ones, no turn slip or penetration rate.
  SlipInput in = RuntimeInput(s);
  in.kappa = kappa;
  in.alpha_rad = alpha_rad;
  in.gamma_rad = gamma_rad;
  in.phit_1pm = 0;
  in.pen_rate_mps = 0;
  return Evaluate(m, MakeSteadyState(in));
}

ForceOutput LawAtRuntimeInputs(const Model& m, const Sample& s) noexcept { return Evaluate(m, RuntimeInput(s)); }

bool Settled(const Sample& s) noexcept {
  constexpr Real kAlphaTol_rad = Real(0.1) * Real(0.017453292519943295);
  constexpr Real kKappaTol = Real(0.005);
  return std::abs(s.alpha_t_rad - s.alpha_rad) <= kAlphaTol_rad && std::abs(s.kappa_t - s.kappa) <= kKappaTol;
}

ForceOutput LawSteadyState(const Model& m, const Sample& s) noexcept {
  return LawSteadyStateAt(m, s, s.kappa, s.alpha_rad, s.gamma_rad);
}

DeclaredRanges RangesOf(const Model& m) noexcept {
  DeclaredRanges r;
  if (m.kind != KindOf<mf::Params>()) return r;
  const mf::Params& p = m.mf;
  r.declared = true;
  r.kappa_min = p.KPUMIN;
  r.kappa_max = p.KPUMAX;
  SymmetricLimit(p.ALPMIN, p.ALPMAX, "ALPMIN", "ALPMAX", r.alpha_max_rad, r.alpha_key);
  SymmetricLimit(p.CAMMIN, p.CAMMAX, "CAMMIN", "CAMMAX", r.gamma_max_rad, r.gamma_key);
  r.Fz_min_N = p.FZMIN;
  r.Fz_max_N = p.FZMAX;
  return r;
}

RigSetup ClipToRanges(const RigSetup& setup, const DeclaredRanges& r, std::vector<std::string>& notes) {
  if (!r.declared) return setup;
  RigSetup c = setup;
  c.slip_angle_rad = ClipSymmetric(setup.slip_angle_rad, r.alpha_max_rad, "slip angle", r.alpha_key, notes);
  c.camber_rad = ClipSymmetric(setup.camber_rad, r.gamma_max_rad, "camber", r.gamma_key, notes);
  char b[160];
  if (setup.spin == SpinMode::kOverspeed) {
    // The prescribed overspeed s is the running-direction slip (kappa = s in both directions).
    c.overspeed.v0 = std::clamp(setup.overspeed.v0, r.kappa_min, r.kappa_max);
    c.overspeed.v1 = std::clamp(setup.overspeed.v1, r.kappa_min, r.kappa_max);
    for (const Real s : {setup.overspeed.v0, setup.overspeed.v1}) {
      if (s > r.kappa_max || s < r.kappa_min) {
        const bool high = s > r.kappa_max;
        std::snprintf(b, sizeof b, "slip %.3g -> %.3g: %s", static_cast<double>(s),
                      static_cast<double>(high ? r.kappa_max : r.kappa_min), high ? "KPUMAX" : "KPUMIN");
        notes.push_back(b);
        break;
      }
    }
  } else if (setup.spin == SpinMode::kStationary && r.kappa_min > -1) {
    c.spin = SpinMode::kOverspeed;
    c.overspeed = Const(r.kappa_min);
    std::snprintf(b, sizeof b, "locked wheel (slip -1) -> slip %.3g: KPUMIN", static_cast<double>(r.kappa_min));
    notes.push_back(b);
  }
  return c;
}

}  // namespace rtire::rig
