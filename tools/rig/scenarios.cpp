// The scenario matrix and its checks. Numbers in the setups are the rig's choices (documented in
// docs/rig.md); the checks are the seed's sentences made testable.
#include "rig/scenarios.h"

#include "rig/law_reference.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rtire::rig {
namespace {

constexpr Real kDeg = Real(0.017453292519943295);
constexpr Real kSlipDeadband_rad = Real(1) * kDeg;  // below this a (relaxing) slip angle has no sign
constexpr Real kCamberDeadband_rad = Real(0.5) * kDeg;
constexpr Real kMirrorRelTol = Real(1e-6);   // of the channel's peak magnitude
constexpr Real kMirrorSlipFloor = Real(1e-2);  // floor of the slip scale (free rolling slips are ~1e-4)
constexpr Real kMirrorLoadFraction = Real(0.1);  // floor of the wrench scale, of the dead load
constexpr Real kSteadyFraction = Real(0.1);  // last 10 % of a run is the steady window
constexpr Real kSteadyTolLoad = Real(0.01);  // steady: variation below 1 % of the dead load
constexpr Real kAnti_rad = Real(45) * kDeg;  // the rig's "positive anti" guide inclination
constexpr Real kGravity = Real(9.80665);
constexpr Real kLawAgreementTol = Real(5e-3);  // of the dead load (moments: times the loaded radius)
constexpr Real kMaterialFraction = Real(0.01);  // a camber thrust below 1 % of the dead load has no sign to judge
constexpr Real kBoundTolFraction = Real(1e-3);  // a weighting-function breach below 0.1 % of the load is rounding

std::string Fmt(const char* f, double a) {
  char b[96];
  std::snprintf(b, sizeof b, f, a);
  return b;
}
std::string Fmt2(const char* f, double a, double c) {
  char b[128];
  std::snprintf(b, sizeof b, f, a, c);
  return b;
}
std::string Fmt3(const char* f, double a, double c, double d) {
  char b[160];
  std::snprintf(b, sizeof b, f, a, c, d);
  return b;
}

Real Dir(const RunResult& r) { return !r.samples.empty() && r.samples[0].speed_mps < 0 ? -1 : 1; }

bool AllFinite(const RunResult& r) {
  for (const Sample& s : r.samples) {
    const Real v[] = {s.kappa, s.alpha_rad, s.gamma_rad, s.Fx_N, s.Fy_N, s.Fz_N, s.Mx_Nm,
                      s.My_Nm, s.Mz_Nm, s.Mx_centre_Nm, s.spin_torque_Nm, s.omega_radps, s.z_m};
    for (const Real x : v)
      if (!std::isfinite(x)) return false;
  }
  return true;
}

// Mean of a channel over the steady window.
template <typename F>
Real SteadyMean(const RunResult& r, F f) {
  const std::size_t n = r.samples.size();
  if (n == 0) return 0;
  const std::size_t k0 = n - std::max<std::size_t>(1, static_cast<std::size_t>(static_cast<Real>(n) * kSteadyFraction));
  Real sum = 0;
  for (std::size_t i = k0; i < n; ++i) sum += f(r.samples[i]);
  return sum / static_cast<Real>(n - k0);
}

template <typename F>
Real SteadySpread(const RunResult& r, F f) {
  const std::size_t n = r.samples.size();
  if (n == 0) return 0;
  const std::size_t k0 = n - std::max<std::size_t>(1, static_cast<std::size_t>(static_cast<Real>(n) * kSteadyFraction));
  Real lo = f(r.samples[k0]), hi = lo;
  for (std::size_t i = k0; i < n; ++i) {
    lo = std::min(lo, f(r.samples[i]));
    hi = std::max(hi, f(r.samples[i]));
  }
  return hi - lo;
}

// Landing window: from first contact until the wheel has spun up to half the rolling speed.
void LandingWindow(const RunResult& r, std::size_t& i0, std::size_t& i1) {
  i0 = r.samples.size();
  i1 = r.samples.size();
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const Sample& s = r.samples[i];
    if (i0 == r.samples.size() && s.Fz_N > 0) i0 = i;
    if (i0 < r.samples.size() && std::abs(s.omega_radps * s.Re_m) > Real(0.5) * std::abs(s.speed_mps)) {
      i1 = i;
      break;
    }
  }
}

struct Verdict {
  bool pass = true;
  std::string detail;
  bool defect = false;   // !pass: the law itself (the tyre file) lacks the property, not the runtime
  bool finding = false;  // a prediction of the rig's own criterion that the run did not bear out
  bool judged = true;    // false: no sample the property applies to (the detail says why)
};

// The forces and moments a check reads, from the runtime's sample or the law's steady state.
struct Forces {
  Real Fx_N = 0, Fy_N = 0, Mx_Nm = 0, My_Nm = 0, Mz_Nm = 0;
};
Forces ForcesOf(const Sample& s) { return {s.Fx_N, s.Fy_N, s.Mx_Nm, s.My_Nm, s.Mz_Nm}; }
Forces ForcesOf(const ForceOutput& f) { return {f.Fx_N, f.Fy_N, f.Mx_Nm, f.My_Nm, f.Mz_Nm}; }

// A property judged sample by sample. Where the runtime's sample lacks it, the law's steady
// state at the same slips decides whose fault that is: the law has it too (the runtime is wrong:
// a failure) or the law lacks it as well (the tyre's own behaviour: a defect, named).
struct SampleJudgement {
  int n = 0;             // settled samples the property applies to
  int unsettled = 0;     // samples it applies to whose transient slips had not settled (not judged)
  int runtime_only = 0;  // the runtime lacks it where the law has it
  int law_too = 0;       // the law lacks it as well
  std::size_t first_runtime = 0, first_law = 0;
};
template <typename Applies, typename Ok>
SampleJudgement JudgeSamples(const Model& m, const RunResult& r, Applies applies, Ok ok) {
  SampleJudgement j;
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const Sample& s = r.samples[i];
    if (!applies(s)) continue;
    if (!Settled(s)) {
      ++j.unsettled;
      continue;
    }
    ++j.n;
    if (ok(s, ForcesOf(s))) continue;
    if (ok(s, ForcesOf(LawSteadyState(m, s)))) {
      if (j.runtime_only++ == 0) j.first_runtime = i;
    } else if (j.law_too++ == 0) {
      j.first_law = i;
    }
  }
  return j;
}

// "at t = 1.23 s (alpha 4.0 deg, gamma 6.0 deg, kappa 0.100, F_z 4000 N): runtime F_y = .., law F_y = .."
std::string Where(const Model& m, const Sample& s, const char* channel, Real Forces::*f) {
  char b[256];
  const Forces law = ForcesOf(LawSteadyState(m, s));
  std::snprintf(b, sizeof b,
                "at t = %.3f s (alpha %.2f deg, gamma %.2f deg, kappa %.3f, F_z %.0f N): runtime %s = %.1f, law %s = %.1f",
                static_cast<double>(s.t_s), static_cast<double>(s.alpha_rad / kDeg),
                static_cast<double>(s.gamma_rad / kDeg), static_cast<double>(s.kappa), static_cast<double>(s.Fz_N),
                channel, static_cast<double>(ForcesOf(s).*f), channel, static_cast<double>(law.*f));
  return b;
}

// The verdict of a per-sample property: `what` names it, `channel` the quantity.
Verdict FromJudgement(const Model& m, const RunResult& r, const SampleJudgement& j, const char* what,
                      const char* channel, Real Forces::*f, const std::string& counts) {
  if (j.runtime_only > 0)
    return {false, Fmt2("%g of %g samples: the runtime's ", j.runtime_only, j.n) + what +
                       " fails where the law's steady state has it, first " +
                       Where(m, r.samples[j.first_runtime], channel, f)};
  if (j.law_too > 0)
    return {false, Fmt2("DEFECT of the tyre: %g of %g samples, the law's own ", j.law_too, j.n) + what +
                       " fails, first " + Where(m, r.samples[j.first_law], channel, f),
            true};
  if (j.n == 0 && j.unsettled == 0) return {true, "no sample it applies to", false, false, false};
  if (j.n == 0) return {false, Fmt("no settled sample to judge (%g with transient slips not yet settled)", j.unsettled)};
  return {true, counts + (j.unsettled > 0 ? Fmt(" (%g unsettled samples not judged)", j.unsettled) : std::string())};
}

Verdict LandingPullsBack(const RunResult& r) {
  std::size_t i0, i1;
  LandingWindow(r, i0, i1);
  const Real d = Dir(r);
  if (i0 >= i1) return {false, "no landing window (never touched down or never spun up)"};
  Real worst = -1e300, peak = 0;
  for (std::size_t i = i0; i < i1; ++i) {
    worst = std::max(worst, d * r.samples[i].Fx_N);
    peak = std::min(peak, d * r.samples[i].Fx_N);
  }
  const bool ok = worst <= 0 && peak < Real(-0.05) * r.dead_load_N;
  return {ok, Fmt3("landing %.3f s: F_x*sign(V) in [%.1f, %.3g] N", r.samples[i1].t_s - r.samples[i0].t_s, peak, worst)};
}

Verdict SpinUp(const RunResult& r) {
  std::size_t i0, i1;
  LandingWindow(r, i0, i1);
  const Real d = Dir(r);
  if (i0 >= i1) return {false, "the wheel never spun up"};
  Real worst = 1e300;
  for (std::size_t i = i0; i < i1; ++i) worst = std::min(worst, d * r.samples[i].spin_torque_Nm);
  const Sample& e = r.samples.back();
  const bool ok = worst >= 0 && d * e.omega_radps > 0;
  return {ok, Fmt2("spin moment*sign(V) >= %.3g N m during landing; final omega %.2f rad/s", worst,
                   e.omega_radps)};
}

Verdict SteadyRolling(const RunResult& r) {
  const Real d = Dir(r);
  const Sample& e = r.samples.back();
  const Real ratio = e.omega_radps * e.Re_m / e.speed_mps;
  const bool ok = d * e.omega_radps > 0 && std::abs(ratio - 1) < Real(0.05) && d * e.Fx_N < 0 &&
                  e.My_Nm * e.omega_radps < 0;
  return {ok, Fmt3("omega R_e/V = %.4f, F_x = %.2f N, M_y = %.2f N m", ratio, e.Fx_N, e.My_Nm)};
}

Verdict SideForceOpposesSlip(const Model& m, const RunResult& r) {
  auto applies = [](const Sample& s) { return std::abs(s.alpha_rad) >= kSlipDeadband_rad && s.Fz_N > 0; };
  auto ok = [](const Sample& s, const Forces& f) { return f.Fy_N * s.alpha_rad < 0; };
  const SampleJudgement j = JudgeSamples(m, r, applies, ok);
  Real peak = 0;
  for (const Sample& s : r.samples)
    if (applies(s) && std::abs(s.Fy_N) > std::abs(peak)) peak = s.Fy_N;
  return FromJudgement(m, r, j, "F_y against the slip angle", "F_y", &Forces::Fy_N,
                       Fmt3("%g of %g samples with F_y against alpha; peak F_y %.1f N", j.n, j.n, peak));
}

Verdict OverturningMoment(const RunResult& r, bool contact_mx_zero_without_camber) {
  Real worst_contact = 0, worst_hub = 0;
  for (const Sample& s : r.samples) {
    // Harty's contact point moves only with camber: no contact M_x without it. Other laws
    // (MF's Q_SX terms) have one; for them only the wrench transfer is checked.
    if (contact_mx_zero_without_camber && std::abs(s.gamma_rad) < Real(1e-12))
      worst_contact = std::max(worst_contact, std::abs(s.Mx_Nm));
    worst_hub = std::max(worst_hub, std::abs(s.Mx_centre_Nm - (s.Rl_m * s.Fy_N + s.Mx_Nm)));
  }
  const Real tol = Real(1e-6) * r.dead_load_N;
  return {worst_contact <= tol && worst_hub <= tol,
          Fmt2("|M_x| at zero camber <= %.3g N m; hub M_x - (R_l F_y + M_x) <= %.3g N m", worst_contact,
               worst_hub)};
}

// ISO: gamma > 0 (top to the right) pulls to the right: the camber thrust, F_y less the law's
// F_y at the same slips without camber (a file's ply-steer and conicity shifts are not camber
// thrust), is opposite in sign to gamma. Where the law moves the contact point to the lean side
// (Harty), M_x = -F_z e has the opposite sign of gamma as well.
Real CamberThrust(const Model& m, const Sample& s, const Forces& f) {
  return f.Fy_N - LawSteadyStateAt(m, s, s.kappa, s.alpha_rad, 0).Fy_N;
}

// For a Magic Formula camber defect: whether the kappa-induced side force S_Vyk (RVY1..RVY6)
// is what reverses the thrust (the law with LVYKA = 0 has it towards the lean), else "".
std::string MfCamberCause(const Model& m, const Sample& s) {
  if (m.kind != KindOf<mf::Params>()) return "";
  Model no_sv = m;
  no_sv.mf.LVYKA = 0;
  const Real thrust = LawSteadyState(no_sv, s).Fy_N - LawSteadyStateAt(no_sv, s, s.kappa, s.alpha_rad, 0).Fy_N;
  if (!(thrust * s.gamma_rad < 0)) return "";
  return "; cause: the kappa-induced side force S_Vyk (RVY1..RVY6; its camber term RVY3 = " + Fmt("%.4g", m.mf.RVY3) +
         ") reverses the camber thrust: with S_Vyk removed (LVYKA = 0) it points towards the lean";
}

Verdict CamberForceSign(const Model& m, const RunResult& r, bool mx_from_contact_shift) {
  const Real tol = Real(1e-9) * r.dead_load_N;
  // Where full sliding leaves almost no camber thrust (the law's own below 1 % of the load), its
  // sign is decided by second-order terms: not judged.
  auto applies = [&](const Sample& s) {
    return std::abs(s.gamma_rad) >= kCamberDeadband_rad && s.Fz_N > 0 &&
           std::abs(CamberThrust(m, s, ForcesOf(LawSteadyState(m, s)))) >= kMaterialFraction * r.dead_load_N;
  };
  auto ok = [&](const Sample& s, const Forces& f) {
    return CamberThrust(m, s, f) * s.gamma_rad <= tol * std::abs(s.gamma_rad) &&
           (!mx_from_contact_shift || f.Mx_Nm * s.gamma_rad <= 0);
  };
  const SampleJudgement j = JudgeSamples(m, r, applies, ok);
  int strict = 0;
  for (const Sample& s : r.samples)
    if (applies(s) && CamberThrust(m, s, ForcesOf(s)) * s.gamma_rad < 0) ++strict;
  Verdict v = FromJudgement(m, r, j,
                            mx_from_contact_shift ? "camber thrust towards the lean (and M_x against gamma)"
                                                  : "camber thrust towards the lean",
                            "F_y", &Forces::Fy_N,
                            Fmt2("%g of %g settled cambered samples with the camber thrust towards the lean", j.n, j.n) +
                                (mx_from_contact_shift ? " and M_x against gamma" : "") + Fmt(" (%g strictly)", strict));
  if (v.judged && v.pass && strict == 0) return {false, v.detail + ": no camber thrust at all"};
  if (v.defect) v.detail += MfCamberCause(m, r.samples[j.first_law]);
  return v;
}

// A steady mean of the runtime and of the law's steady state at the same samples' slips.
template <typename F>
void SteadyMeans(const Model& m, const RunResult& r, F f, Real& runtime, Real& law) {
  runtime = SteadyMean(r, [&](const Sample& s) { return f(ForcesOf(s)); });
  law = SteadyMean(r, [&](const Sample& s) { return f(ForcesOf(LawSteadyState(m, s))); });
}

Verdict LongForce(const Model& m, const RunResult& r, bool drive) {
  const Real d = Dir(r);
  Real fx = 0, fx_law = 0;
  SteadyMeans(m, r, [](const Forces& f) { return f.Fx_N; }, fx, fx_law);
  auto ok = [&](Real v) { return drive ? d * v > Real(0.1) * r.dead_load_N : d * v < -Real(0.1) * r.dead_load_N; };
  const std::string nums = Fmt3("steady F_x = %.1f N (law %.1f N; V %+.0f m/s)", fx, fx_law,
                                r.samples.empty() ? 0 : r.samples[0].speed_mps);
  if (ok(fx)) return {true, nums};
  if (ok(fx_law)) return {false, nums + ": the runtime disagrees with the law"};
  return {false, std::string("DEFECT of the tyre: the law's own steady F_x does not ") +
                     (drive ? "drive" : "brake") + " by 10 % of the load; " + nums,
          true};
}

// At partial slip the camber force must still win: the steady camber thrust (F_y less the law's
// F_y without camber at the same slips) opposite to gamma, above 1 % of the load.
Verdict LateralFollowsCamber(const Model& m, const RunResult& r) {
  Real fy = 0, fy_law = 0;
  SteadyMeans(m, r, [](const Forces& f) { return f.Fy_N; }, fy, fy_law);
  const Real fy0 = SteadyMean(r, [&](const Sample& s) { return LawSteadyStateAt(m, s, s.kappa, s.alpha_rad, 0).Fy_N; });
  const Real g = SteadyMean(r, [](const Sample& s) { return s.gamma_rad; });
  auto ok = [&](Real v) { return (v - fy0) * g < 0 && std::abs(v - fy0) > kMaterialFraction * r.dead_load_N; };
  const std::string nums = Fmt3("steady F_y = %.1f N (law %.1f N; without camber %.1f N)", fy, fy_law, fy0) +
                           Fmt(" at gamma %.2f deg", g / kDeg);
  if (ok(fy)) return {true, nums};
  if (ok(fy_law)) return {false, nums + ": the runtime disagrees with the law"};
  return {false,
          "DEFECT of the tyre: the law's own camber thrust does not follow the camber; " + nums +
              (r.samples.empty() ? std::string() : MfCamberCause(m, r.samples.back())),
          true};
}

// The Magic Formula's combined-slip bound: its weighting functions are at most 1, so the
// combined force never exceeds the pure-slip force of the same slip: F_x = G_xa F_x0(kappa),
// F_y = G_yk F_y0(alpha) + S_Vyk (the kappa-induced side force, kept apart by evaluating a copy
// of the law with LVYKA = 0). The bound is the law's: judged on its steady state at each settled
// sample's slips (a breach is the file's DEFECT). The runtime's part is to give the law's wrench
// at the inputs it formed, adding nothing (a FAIL otherwise). "Reached": the combined slip takes
// 10 % or more off a force somewhere.
Verdict WeightingBound(const Model& m, const RunResult& r) {
  Model no_sv = m;
  no_sv.mf.LVYKA = 0;
  const Real tol = Real(1e-6) * r.dead_load_N;
  Real worst = 0, least = 1, runtime_dev = 0;
  int n = 0, breaches = 0;
  const Sample* first_breach = nullptr;
  auto ratio = [](Real f, Real f0) { return std::abs(f) / std::max(std::abs(f0), Real(1e-9)); };
  for (const Sample& s : r.samples) {
    if (!(s.Fz_N > 0)) continue;
    const Forces law_in = ForcesOf(LawAtRuntimeInputs(m, s));
    runtime_dev = std::max({runtime_dev, std::abs(s.Fx_N - law_in.Fx_N), std::abs(s.Fy_N - law_in.Fy_N)});
    if (!Settled(s)) continue;
    ++n;
    const Forces law = ForcesOf(LawSteadyState(m, s));
    const Real fx0 = LawSteadyStateAt(m, s, s.kappa, 0, s.gamma_rad).Fx_N;
    const Real fy0 = LawSteadyStateAt(m, s, 0, s.alpha_rad, s.gamma_rad).Fy_N;
    const Real fy_g = LawSteadyState(no_sv, s).Fy_N;  // G_yk F_y0
    if (std::abs(fx0) > tol) {
      worst = std::max(worst, ratio(law.Fx_N, fx0));
      least = std::min(least, ratio(law.Fx_N, fx0));
    }
    if (std::abs(fy0) > tol) {
      worst = std::max(worst, ratio(fy_g, fy0));
      least = std::min(least, ratio(fy_g, fy0));
    }
    const Real tol_bound = kBoundTolFraction * r.dead_load_N;
    if (std::abs(law.Fx_N) > std::abs(fx0) + tol_bound || std::abs(fy_g) > std::abs(fy0) + tol_bound) {
      if (breaches++ == 0) first_breach = &s;
    }
  }
  const std::string nums = Fmt2("law: |F_x|/|F_x0|, |F_y - S_Vyk|/|F_y0| in [%.4f, %.6f] (G_xa, G_yk <= 1)", least, worst) +
                           Fmt(" over %g settled samples; ", n) +
                           Fmt("runtime - law at the runtime's inputs <= %.3g N", runtime_dev);
  if (runtime_dev > tol) return {false, nums + ": the runtime adds to the law's combined force"};
  if (n == 0) return {false, "no settled sample to judge"};
  if (breaches > 0)
    return {false,
            Fmt("DEFECT of the tyre: a weighting function exceeds 1 at %g samples, first ", breaches) +
                Where(m, *first_breach, "F_y", &Forces::Fy_N) + "; " + nums,
            true};
  if (least > Real(0.9)) return {true, nums + "; the combined slip takes at most " + Fmt("%.1f %%", 100 * (1 - least)) + " off a force in this file's range"};
  return {true, nums};
}

// The combined-slip bound in the law's own form (the law's Traits, rtire/law.h). Truncation "reached": the law
// flagged Health::kSaturated, or, for a law that only approaches its bound asymptotically and
// does not flag, the combined force came within 10 % of it.
Verdict Ellipse(const RunResult& r, const LawTraits& law) {
  Real worst = 0;
  int saturated = 0;
  for (const Sample& s : r.samples) {
    if (!(s.Fz_N > 0) || !(s.mu_x > 0)) continue;
    if (law.bound == FrictionBound::kPerAxis) {
      const Real bx = std::abs(s.Fx_N) / (s.mu_x * s.Fz_N), by = std::abs(s.Fy_N) / (std::max(s.mu_y, s.mu_x) * s.Fz_N);
      worst = std::max(worst, std::max(bx, by));
    } else {
      const Real ax = s.mu_x * s.Fz_N, ay = std::max(s.mu_x, s.mu_y) * s.Fz_N;
      worst = std::max(worst, (s.Fx_N / ax) * (s.Fx_N / ax) + (s.Fy_N / ay) * (s.Fy_N / ay));
    }
    if ((s.health & Health::kSaturated) != 0u) ++saturated;
  }
  const bool reached = law.flags_saturation ? saturated > 0 : worst >= Real(0.81);  // 0.9^2
  const char* form = law.bound == FrictionBound::kPerAxis
                         ? "max(|F_x|/muF_z, |F_y|/mu_yF_z) = %.6f; %g samples truncated"
                         : "max (F_x/muF_z)^2 + (F_y/mu_yF_z)^2 = %.6f; %g samples truncated";
  std::string d = Fmt2(form, worst, saturated);
  if (!law.flags_saturation) d += " (the law does not flag; bound approached: >= 0.81 needed)";
  return {worst <= Real(1) + Real(1e-9) && reached, d};
}

// Mirror map for the antiphase reverse: F_x, F_y, M_x, M_y, omega change sign; F_z, z do not.
// M_z's sign is the law's (the law's Traits, rtire/law.h): Harty and the simple laws keep their trail in the
// wheel's frame (M_z changes sign), the MF's trail follows the running direction (M_z kept).
// The runtime must mirror exactly what the law mirrors, in two parts:
// - its inputs to the law mirror: slip angles, inclination, speed, and the slip and spin when
//   the rig prescribes the spin. F_z, z, and a free wheel's slip and spin mirror too wherever the
//   law's wrench mirrors; where it does not, they follow the law's asymmetry (through the spin
//   balance and the guide) and are reported, not compared;
// - its wrench's forward/reverse difference is the law's own difference at those inputs, to
//   kMirrorRelTol: the law may be asymmetric (a file's shifts SHx, SVx, PEY3, QEZ4, the MF's
//   camber residual torque), the runtime may add no asymmetry of its own.
Verdict Mirror(const Model& m, const RunResult& f, const RunResult& r, const LawTraits& law, bool spin_prescribed) {
  if (f.samples.size() != r.samples.size()) return {false, "forward and reverse runs differ in length"};
  struct Ch {
    const char* name;
    Real sign;
    Real Sample::*field;
    Real Forces::*law_field;  // a wrench channel, compared with the law's difference
    bool imposed;             // an input the rig imposes (mirrors exactly whatever the law does)
  };
  const Ch ch[] = {{"F_x", -1, &Sample::Fx_N, &Forces::Fx_N, false},
                   {"F_y", -1, &Sample::Fy_N, &Forces::Fy_N, false},
                   {"M_x", -1, &Sample::Mx_Nm, &Forces::Mx_Nm, false},
                   {"M_y", -1, &Sample::My_Nm, &Forces::My_Nm, false},
                   {"M_z", law.mz_mirror_sign, &Sample::Mz_Nm, &Forces::Mz_Nm, false},
                   {"alpha", -1, &Sample::alpha_rad, nullptr, true},
                   {"alpha_t", -1, &Sample::alpha_t_rad, nullptr, true},
                   {"gamma", -1, &Sample::gamma_rad, nullptr, true},
                   {"V_x", -1, &Sample::vx_mps, nullptr, true},
                   {"F_z", 1, &Sample::Fz_N, nullptr, false},
                   {"kappa", -1, &Sample::kappa, nullptr, spin_prescribed},
                   {"kappa_t", -1, &Sample::kappa_t, nullptr, spin_prescribed},
                   {"omega", -1, &Sample::omega_radps, nullptr, spin_prescribed},
                   {"z", 1, &Sample::z_m, nullptr, false}};
  const std::size_t n = f.samples.size();
  std::vector<Forces> law_f(n), law_r(n);
  for (std::size_t i = 0; i < n; ++i) {
    law_f[i] = ForcesOf(LawAtRuntimeInputs(m, f.samples[i]));
    law_r[i] = ForcesOf(LawAtRuntimeInputs(m, r.samples[i]));
  }
  bool ok = true, law_mirrors_all = true;
  std::string worst_name = "-", law_asym = "-", follows;
  Real worst_rel = 0, law_worst_rel = 0;
  for (const Ch& c : ch) {
    Real peak = 0, dev = 0, law_dev = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Real a = f.samples[i].*c.field, b = r.samples[i].*c.field;
      peak = std::max(peak, std::abs(a));
      const Real runtime_diff = a - c.sign * b;
      Real law_diff = 0;
      if (c.law_field != nullptr) {
        law_diff = law_f[i].*c.law_field - c.sign * (law_r[i].*c.law_field);
        law_dev = std::max(law_dev, std::abs(law_diff));
      }
      dev = std::max(dev, std::abs(runtime_diff - law_diff));
    }
    // Forces and moments are judged against the load scale too: a channel that is nearly zero
    // (rolling resistance drag) must not demand a tighter mirror than rounding allows.
    const bool force = c.law_field != nullptr || c.field == &Sample::Fz_N;
    const bool slip = c.field == &Sample::kappa || c.field == &Sample::kappa_t;
    const Real scale = force ? std::max(peak, kMirrorLoadFraction * f.dead_load_N)
                             : slip ? std::max(peak, kMirrorSlipFloor) : peak;
    if (c.law_field != nullptr && law_dev > kMirrorRelTol * scale + Real(1e-9)) {
      law_mirrors_all = false;
      const Real law_rel = law_dev / std::max(scale, Real(1e-9));
      if (law_rel > law_worst_rel) {
        law_worst_rel = law_rel;
        law_asym = c.name;
      }
    }
    if (c.law_field == nullptr && !c.imposed && !law_mirrors_all) {
      follows += (follows.empty() ? "" : ", ") + std::string(c.name) + Fmt(" %.2e", dev / std::max(scale, Real(1e-9)));
      continue;
    }
    if (dev > kMirrorRelTol * scale + Real(1e-9)) ok = false;
    const Real rel = dev / std::max(scale, Real(1e-9));
    if (rel > worst_rel) {
      worst_rel = rel;
      worst_name = c.name;
    }
  }
  std::string d = "largest deviation from the law's mirror " + Fmt("%.2e", worst_rel) + " of the scale (" + worst_name + ")";
  d += law_mirrors_all ? "; the law mirrors every channel"
                       : "; the law itself is asymmetric by up to " + Fmt("%.2e", law_worst_rel) + " of the scale (" +
                             law_asym + "), which the runtime reproduces; following it, not compared: " + follows;
  return {ok, d};
}

// Settled, the runtime gives the law's steady state at the same slips: forces to
// kLawAgreementTol of the dead load, moments to that times the loaded radius.
Verdict LawAgreement(const Model& m, const RunResult& r) {
  if (r.status != RunStatus::kOk || r.samples.empty()) return {false, "did not run to the end"};
  const std::size_t n = r.samples.size();
  const std::size_t k0 = n - std::max<std::size_t>(1, static_cast<std::size_t>(static_cast<Real>(n) * kSteadyFraction));
  Real force = 0, moment = 0;
  for (std::size_t i = k0; i < n; ++i) {
    const Sample& s = r.samples[i];
    const Forces a = ForcesOf(s), b = ForcesOf(LawSteadyState(m, s));
    force = std::max({force, std::abs(a.Fx_N - b.Fx_N), std::abs(a.Fy_N - b.Fy_N)});
    const Real lever = std::max(s.Rl_m, Real(1e-3));
    moment = std::max({moment, std::abs(a.Mx_Nm - b.Mx_Nm) / lever, std::abs(a.My_Nm - b.My_Nm) / lever,
                       std::abs(a.Mz_Nm - b.Mz_Nm) / lever});
  }
  const Real tol = kLawAgreementTol * r.dead_load_N;
  return {force <= tol && moment <= tol,
          Fmt3("steady window: |F - F_law| <= %.3g N, |M - M_law|/R_l <= %.3g N (limit %.3g N)", force, moment, tol)};
}

Verdict SteadyConverged(const RunResult& r) {
  if (r.status != RunStatus::kOk) return {false, "did not run to the end"};
  const Real sz = SteadySpread(r, [](const Sample& s) { return s.Fz_N; });
  const Real sx = SteadySpread(r, [](const Sample& s) { return s.Fx_N; });
  const Real sy = SteadySpread(r, [](const Sample& s) { return s.Fy_N; });
  const Real m = std::max(sz, std::max(sx, sy));
  return {m <= kSteadyTolLoad * r.dead_load_N,
          Fmt2("steady-window spread %.3g N (limit %.3g N)", m, kSteadyTolLoad * r.dead_load_N)};
}

RigSetup Base() {
  RigSetup s;
  s.drop_m = 0;
  return s;
}

std::vector<ScenarioDef> BuildScenarios() {
  using C = CheckKind;
  std::vector<ScenarioDef> v;
  const Real slip_max = Real(12) * kDeg;
  const Real camber_max = Real(45) * kDeg;
  auto add = [&](const char* name, const char* group, const char* title, const char* seed, Real dur,
                 RigSetup s, std::vector<CheckKind> checks) {
    ScenarioDef d;
    d.name = name;
    d.group = group;
    d.title = title;
    d.seed = seed;
    d.duration_s = dur;
    d.setup = s;
    d.checks = std::move(checks);
    d.checks.insert(d.checks.begin(), C::kFinite);
    v.push_back(std::move(d));
  };

  {  // Free running: landing with the wheel stationary, then free rolling.
    RigSetup s = Base();
    s.drop_m = Real(0.01);
    s.spin = SpinMode::kFree;
    s.start_rolling = false;  // omega0 = 0: the wheel is stationary at touch-down
    add("free_landing", "free running", "drop 10 mm onto the road with the wheel stationary, then roll free",
        "force during the landing pulls back on the rig; the spin moment spins the wheel up; in "
        "steady state the wheel spins the right way and rolling resistance pulls back",
        Real(1.5), s,
        {C::kRanToEnd, C::kLandingPullsBack, C::kSpinUp, C::kSteadyRolling, C::kSteadyConverged, C::kLawSteadyState, C::kMirror});
  }
  {  // Side force with slip angle.
    RigSetup s = Base();
    s.slip_angle_rad = Ramp{-slip_max, slip_max, Real(0.3), Real(3.3)};
    add("slip_sweep", "side force", "free rolling, slip angle swept -12 to +12 deg",
        "side force in pure slip forward and reverse; overturning moment correct", Real(3.5), s,
        {C::kRanToEnd, C::kSideForceOpposesSlip, C::kOverturningMoment, C::kMirror});
  }
  {  // Side force with camber.
    RigSetup s = Base();
    s.spin = SpinMode::kOverspeed;  // s = 0: rolling at V/R_e, so the camber is pure (kappa = 0)
    s.overspeed = Const(0);
    s.camber_rad = Ramp{-camber_max, camber_max, Real(0.3), Real(3.3)};
    add("camber_sweep", "camber", "wheel rolling at V/R_e, camber swept -45 to +45 deg",
        "side forces in pure camber forward and reverse", Real(3.5), s,
        {C::kRanToEnd, C::kCamberForceSign, C::kMirror});
  }
  {  // Longitudinal: pure driving at 100 % overspeed; pure braking with the wheel stationary.
    RigSetup s = Base();
    s.spin = SpinMode::kOverspeed;
    s.overspeed = Ramp{0, 1, Real(0.2), Real(0.7)};
    add("drive_overspeed", "longitudinal", "overspeed ramped to 100 % (omega = 2 V/R_e)",
        "pure driving: F_x drives the rig; symmetric with braking", Real(1.5), s,
        {C::kRanToEnd, C::kDriveForce, C::kSteadyConverged, C::kLawSteadyState, C::kMirror});
    s = Base();
    s.spin = SpinMode::kStationary;
    add("brake_stationary", "longitudinal", "wheel stationary (locked, omega = 0)",
        "pure braking: F_x pulls back on the rig; symmetric with driving", Real(1.5), s,
        {C::kRanToEnd, C::kBrakeForce, C::kSteadyConverged, C::kLawSteadyState, C::kMirror});
  }
  {  // Tractive slip and slip angle.
    RigSetup s = Base();
    s.spin = SpinMode::kOverspeed;
    s.overspeed = Const(1);
    s.slip_angle_rad = Ramp{0, slip_max, Real(0.3), Real(2.8)};
    add("drive_slip", "slip + slip angle", "100 % overspeed, slip angle swept 0 to 12 deg",
        "comprehensive slip, drive and slip angle: the combined force is truncated", Real(3), s,
        {C::kRanToEnd, C::kDriveForce, C::kSideForceOpposesSlip, C::kEllipse, C::kMirror});
    s = Base();
    s.spin = SpinMode::kStationary;
    s.slip_angle_rad = Ramp{0, slip_max, Real(0.3), Real(2.8)};
    add("brake_slip", "slip + slip angle", "wheel stationary, slip angle swept 0 to 12 deg",
        "comprehensive slip, braking and slip angle", Real(3), s,
        {C::kRanToEnd, C::kBrakeForce, C::kSideForceOpposesSlip, C::kEllipse, C::kMirror});
  }
  {  // Tractive slip and camber.
    RigSetup s = Base();
    s.spin = SpinMode::kOverspeed;
    s.overspeed = Const(1);
    s.camber_rad = Ramp{0, camber_max, Real(0.3), Real(2.8)};
    add("drive_camber", "slip + camber", "100 % overspeed, camber swept 0 to 45 deg",
        "comprehensive slip, drive and camber (100 % overspeed)", Real(3), s,
        {C::kRanToEnd, C::kDriveForce, C::kCamberForceSign, C::kEllipse, C::kMirror});
    s = Base();
    s.spin = SpinMode::kOverspeed;
    s.overspeed = Const(Real(0.1));
    s.camber_rad = Ramp{0, Real(30) * kDeg, Real(0.3), Real(1.3)};
    add("drive_camber_partial", "slip + camber", "10 % overspeed, camber ramped to 30 deg",
        "drive and camber at partial overspeed: check the sign of the lateral force", Real(2), s,
        {C::kRanToEnd, C::kDriveForce, C::kLateralFollowsCamber, C::kSteadyConverged, C::kLawSteadyState, C::kMirror});
    s = Base();
    s.spin = SpinMode::kStationary;
    s.camber_rad = Ramp{0, camber_max, Real(0.3), Real(2.8)};
    add("brake_camber", "slip + camber", "wheel stationary, camber swept 0 to 45 deg",
        "comprehensive slip, braking and camber (wheel stationary)", Real(3), s,
        {C::kRanToEnd, C::kBrakeForce, C::kCamberForceSign, C::kEllipse, C::kMirror});
    s = Base();
    s.spin = SpinMode::kOverspeed;
    s.overspeed = Const(Real(-0.1));
    s.camber_rad = Ramp{0, Real(30) * kDeg, Real(0.3), Real(1.3)};
    add("brake_camber_partial", "slip + camber", "10 % underspeed, camber ramped to 30 deg",
        "braking and camber at partial underspeed: check the sign of the lateral force", Real(2), s,
        {C::kRanToEnd, C::kBrakeForce, C::kLateralFollowsCamber, C::kSteadyConverged, C::kLawSteadyState, C::kMirror});
  }
  {  // Camber and slip angle.
    RigSetup s = Base();
    s.camber_rad = Ramp{0, Real(30) * kDeg, Real(0.3), Real(1.3)};
    s.slip_angle_rad = Ramp{0, Real(-6) * kDeg, Real(0.3), Real(1.3)};
    s.anti_rad = kAnti_rad;
    add("camber_slip_anti", "camber + slip angle",
        "free rolling, camber to 30 deg and slip angle to -6 deg, 45 deg anti guide",
        "reverse has positive anti geometry and the vertical load rises (in ADAMS it went unstable; "
        "a free-rolling wheel's drag cannot spring this guide, see all_stationary_anti)",
        Real(2), s, {C::kRanToEnd, C::kAsymmetry});
    s.anti_rad = 0;
    s.spin = SpinMode::kOverspeed;  // rolling at V/R_e: camber and slip angle without kappa
    s.overspeed = Const(0);
    add("camber_slip", "camber + slip angle",
        "wheel rolling at V/R_e, camber to 30 deg and slip angle to -6 deg, vertical guide",
        "mirrored (antiphase) solutions: the model works in both running directions", Real(2), s,
        {C::kRanToEnd, C::kSteadyConverged, C::kLawSteadyState, C::kMirror});
  }
  {  // Tractive slip, camber and slip angle.
    RigSetup s = Base();
    s.spin = SpinMode::kOverspeed;
    s.overspeed = Const(Real(0.02));
    s.camber_rad = Ramp{0, Real(30) * kDeg, Real(0.3), Real(1.3)};
    s.slip_angle_rad = Ramp{0, Real(-4) * kDeg, Real(0.3), Real(1.3)};
    s.anti_rad = kAnti_rad;
    add("all_partial_anti", "drive + camber + slip",
        "2 % overspeed, camber 30 deg, slip angle -4 deg, 45 deg anti guide",
        "forward/reverse asymmetry caused by the anti geometry", Real(3), s,
        {C::kRanToEnd, C::kSteadyConverged, C::kLawSteadyState, C::kAsymmetry});
    s.spin = SpinMode::kStationary;
    add("all_stationary_anti", "drive + camber + slip",
        "wheel stationary, camber 30 deg, slip angle -4 deg, 45 deg anti guide",
        "the reverse solution fails to converge because of the anti geometry (expected, reported)",
        Real(2), s, {C::kForwardRanToEnd, C::kReverseUnstable});
    s.spin = SpinMode::kOverspeed;
    s.overspeed = Const(Real(-0.95));
    s.anti_rad = 0;
    add("all_almost_stationary", "drive + camber + slip",
        "wheel almost stationary (omega = 0.05 V/R_e), camber 30 deg, slip angle -4 deg",
        "mirrored (antiphase) solutions verify comprehensive slip in both running directions",
        Real(2), s, {C::kRanToEnd, C::kSteadyConverged, C::kLawSteadyState, C::kMirror});
  }
  return v;
}

}  // namespace

const char* CheckName(CheckKind k) noexcept {
  switch (k) {
    case CheckKind::kFinite: return "finite";
    case CheckKind::kRanToEnd: return "ran to the end";
    case CheckKind::kForwardRanToEnd: return "forward ran to the end";
    case CheckKind::kLandingPullsBack: return "landing force pulls back on the rig";
    case CheckKind::kSpinUp: return "spin moment spins the wheel up";
    case CheckKind::kSteadyRolling: return "steady rolling, rolling resistance pulls back";
    case CheckKind::kSideForceOpposesSlip: return "side force opposes slip angle";
    case CheckKind::kOverturningMoment: return "overturning moment";
    case CheckKind::kCamberForceSign: return "camber force towards the lean";
    case CheckKind::kDriveForce: return "F_x drives";
    case CheckKind::kBrakeForce: return "F_x brakes";
    case CheckKind::kLateralFollowsCamber: return "lateral force sign at partial slip";
    case CheckKind::kEllipse: return "combined-slip truncation";
    case CheckKind::kMirror: return "forward/reverse mirrored";
    case CheckKind::kLawSteadyState: return "steady state as the law predicts";
    case CheckKind::kDriveBrakeSymmetry: return "drive and brake as the law has them";
    case CheckKind::kReverseUnstable: return "reverse instability detected";
    case CheckKind::kAsymmetry: return "anti-geometry asymmetry";
    case CheckKind::kSteadyConverged: return "steady state reached";
  }
  return "?";
}

const char* VerdictName(const CheckResult& c) noexcept {
  if (!c.applicable) return "n/a";
  if (c.pass) return c.finding ? "finding" : "pass";
  return c.defect ? "DEFECT" : "FAIL";
}

const std::vector<ScenarioDef>& Scenarios() {
  static const std::vector<ScenarioDef> v = BuildScenarios();
  return v;
}

RigSetup ReverseOf(const RigSetup& fwd) {
  RigSetup r = fwd;
  r.speed_mps = -fwd.speed_mps;
  // Same rig yaw: the tyre's slip angle changes sign (the rig converts alpha to yaw with sign(V)).
  r.slip_angle_rad = Ramp{-fwd.slip_angle_rad.v0, -fwd.slip_angle_rad.v1, fwd.slip_angle_rad.t0_s,
                          fwd.slip_angle_rad.t1_s};
  r.camber_rad = Ramp{-fwd.camber_rad.v0, -fwd.camber_rad.v1, fwd.camber_rad.t0_s, fwd.camber_rad.t1_s};
  r.omega0_radps = -fwd.omega0_radps;
  // Overspeed s and torque are relative to the running direction already.
  return r;
}

Real DefaultMassKg(const Model& m) {
  const ModelGeometry g = Geometry(m);
  Real load_N = g.Fz_rated_N > 0 ? g.Fz_rated_N : Real(300) * kGravity;
  const DeclaredRanges r = RangesOf(m);
  if (r.declared && r.Fz_max_N > r.Fz_min_N) load_N = std::clamp(load_N, std::max(r.Fz_min_N, Real(1)), r.Fz_max_N);
  return load_N / kGravity;
}

ScenarioResult RunScenario(const TyreSetup& tyre, const ScenarioDef& def, const RunOptions& opt) {
  ScenarioResult res;
  res.def = &def;
  const DeclaredRanges ranges = RangesOf(tyre.model);
  RigSetup f = ClipToRanges(def.setup, ranges, res.clipped);
  f.speed_mps = std::abs(opt.speed_mps);
  f.mass_kg = opt.mass_kg > 0 ? opt.mass_kg : DefaultMassKg(tyre.model);
  const Real dur = def.duration_s * opt.duration_scale;
  res.fwd = Run(tyre, f, opt.dt, dur);
  res.rev = Run(tyre, ReverseOf(f), opt.dt, dur);
  res.drive_declared = !ranges.declared || ranges.kappa_max > 0;
  JudgeScenario(tyre.model, res);
  return res;
}

void JudgeScenario(const Model& model, ScenarioResult& res) {
  const ScenarioDef& def = *res.def;
  res.checks.clear();
  res.pass = true;
  const LawTraits law = Traits(model);
  for (const CheckKind k : def.checks) {
    CheckResult c;
    c.kind = k;
    std::string not_judged_why = "no sample it applies to";
    auto not_applicable = [&](const std::string& why) {
      c.applicable = false;
      c.pass = false;
      c.detail = "n/a (" + why + ")";
    };
    auto take = [&](const Verdict& vf, const Verdict& vr) {
      if (!vf.judged && !vr.judged) {
        not_applicable(not_judged_why);
        return;
      }
      c.pass = vf.pass && vr.pass;
      // The tyre's defect only when neither direction failed through the runtime.
      const bool runtime_failure = (!vf.pass && !vf.defect) || (!vr.pass && !vr.defect);
      c.defect = !c.pass && !runtime_failure;
      c.detail = "fwd: " + vf.detail + "; rev: " + vr.detail;
    };
    auto both = [&](auto fn) { take(fn(res.fwd), fn(res.rev)); };
    const bool cfg_ok = res.fwd.status != RunStatus::kConfigError && res.rev.status != RunStatus::kConfigError;
    const bool ran = res.fwd.status == RunStatus::kOk && res.rev.status == RunStatus::kOk;
    switch (k) {
      case CheckKind::kFinite:
        c.pass = cfg_ok && AllFinite(res.fwd) && AllFinite(res.rev);
        c.detail = cfg_ok ? (c.pass ? "every number finite" : "NON-FINITE output") : res.fwd.message;
        break;
      case CheckKind::kRanToEnd:
        c.pass = ran;
        c.detail = std::string("fwd ") + RunStatusName(res.fwd.status) + ", rev " + RunStatusName(res.rev.status);
        break;
      case CheckKind::kForwardRanToEnd:
        c.pass = res.fwd.status == RunStatus::kOk;
        c.detail = std::string("fwd ") + RunStatusName(res.fwd.status);
        break;
      case CheckKind::kLandingPullsBack: both(LandingPullsBack); break;
      case CheckKind::kSpinUp: both(SpinUp); break;
      case CheckKind::kSteadyRolling: both(SteadyRolling); break;
      case CheckKind::kSideForceOpposesSlip:
        both([&](const RunResult& r) { return SideForceOpposesSlip(model, r); });
        break;
      case CheckKind::kOverturningMoment:
        both([&](const RunResult& r) { return OverturningMoment(r, law.contact_mx_zero_without_camber); });
        break;
      case CheckKind::kCamberForceSign:
        if (!law.camber_force) not_applicable(law.no_camber_why);
        else {
          not_judged_why = "the law's camber thrust is below 1 % of the load throughout (full sliding)";
          both([&](const RunResult& r) { return CamberForceSign(model, r, law.contact_mx_zero_without_camber); });
        }
        break;
      case CheckKind::kDriveForce:
        if (!res.drive_declared) not_applicable("the file declares no driving slip: KPUMAX <= 0");
        else both([&](const RunResult& r) { return LongForce(model, r, true); });
        break;
      case CheckKind::kBrakeForce: both([&](const RunResult& r) { return LongForce(model, r, false); }); break;
      case CheckKind::kLateralFollowsCamber:
        if (!law.camber_force) not_applicable(law.no_camber_why);
        else both([&](const RunResult& r) { return LateralFollowsCamber(model, r); });
        break;
      case CheckKind::kEllipse:
        if (law.bound == FrictionBound::kNone) not_applicable(law.no_bound_why);
        else if (!res.drive_declared && def.setup.spin == SpinMode::kOverspeed && def.setup.overspeed.v1 > 0)
          not_applicable("no combined slip in the file's range: it declares no driving slip (KPUMAX <= 0)");
        else if (law.bound == FrictionBound::kWeighting) both([&](const RunResult& r) { return WeightingBound(model, r); });
        else both([&](const RunResult& r) { return Ellipse(r, law); });
        break;
      case CheckKind::kSteadyConverged: both(SteadyConverged); break;
      case CheckKind::kLawSteadyState: both([&](const RunResult& r) { return LawAgreement(model, r); }); break;
      case CheckKind::kDriveBrakeSymmetry:  // across scenarios: CrossChecks
        not_applicable("judged across scenarios");
        break;
      case CheckKind::kMirror: {
        const bool prescribed = def.setup.spin == SpinMode::kOverspeed || def.setup.spin == SpinMode::kStationary;
        const Verdict v = Mirror(model, res.fwd, res.rev, law, prescribed);
        c.pass = v.pass;
        c.detail = v.detail;
        break;
      }
      case CheckKind::kReverseUnstable: {
        // The guide springs when |F_x/F_z| tan(theta) > 1 with F_x pushing the wheel forward
        // along x_C, which a braking force does in reverse. The forward run measures the
        // tyre's |F_x/F_z| at this slip. The criterion is the rig's own prediction: where the
        // run does not bear it out, that is a finding about the criterion (both numbers are
        // given), not a failure of the tyre. What must hold is that a divergence, when it
        // happens, is flagged and finite.
        const Real fx = SteadyMean(res.fwd, [](const Sample& s) { return s.Fx_N; });
        const Real fz = SteadyMean(res.fwd, [](const Sample& s) { return s.Fz_N; });
        const Real margin = std::abs(fx) / std::max(fz, Real(1e-9)) * std::tan(def.setup.anti_rad);
        // Below 1 the load settles at W / (1 - margin), which can still exceed the rig's limit.
        const bool predicted = margin >= 1 || 1 / (1 - margin) > def.setup.unstable_load_factor;
        const bool diverged = res.rev.status == RunStatus::kUnstable;
        const bool flagged = diverged && !res.rev.samples.empty() &&
                             (res.rev.samples.back().health & Health::kUnstable) != 0u;
        c.pass = AllFinite(res.rev) && res.fwd.status == RunStatus::kOk && (!diverged || flagged);
        c.finding = c.pass && predicted != diverged;
        const std::string why =
            Fmt("|F_x/F_z| tan(theta) = %.3f", margin) +
            (margin >= 1 ? " >= 1: divergence predicted"
                         : Fmt(", static load gain 1/(1 - that) = %.2f", 1 / (1 - margin)) +
                               (predicted ? " above the rig's limit: runaway predicted" : ": convergence predicted"));
        c.detail = why + "; " +
                   (flagged ? Fmt("reverse stopped at t = %.3f s: ", res.rev.t_stop_s) + res.rev.message
                            : std::string("reverse ") + RunStatusName(res.rev.status)) +
                   "; forward " + RunStatusName(res.fwd.status);
        if (c.finding)
          c.detail += predicted ? "; finding: the criterion predicted a divergence the run did not show"
                                : "; finding: the run diverged where the criterion predicted none";
        break;
      }
      case CheckKind::kAsymmetry: {
        const Real zf = SteadyMean(res.fwd, [](const Sample& s) { return s.Fz_N; });
        const Real zr = SteadyMean(res.rev, [](const Sample& s) { return s.Fz_N; });
        // The guide's equilibrium: F_z cos(theta) - F_x sin(theta) = m g cos(theta), i.e.
        // F_z = W + F_x tan(theta): the longitudinal force moves the load, by its sign.
        const Real W = res.fwd.dead_load_N, tth = std::tan(def.setup.anti_rad);
        const Real xf = SteadyMean(res.fwd, [](const Sample& s) { return s.Fx_N; });
        const Real xr = SteadyMean(res.rev, [](const Sample& s) { return s.Fx_N; });
        const Real ef = std::abs(zf - (W + xf * tth)), er = std::abs(zr - (W + xr * tth));
        // The asymmetry the tyre's F_x predicts must show; a tyre whose drag is too small to move
        // the load by 1 % is judged on the equilibrium alone.
        const Real predicted = std::abs(xf - xr) * tth;
        const bool visible = predicted > Real(0.01) * W;
        c.pass = ran && (!visible || std::abs(zf - zr) > Real(0.01) * W) && ef < Real(0.01) * W && er < Real(0.01) * W;
        c.detail = Fmt3("steady F_z fwd %.1f N, rev %.1f N (dead load %.1f N)", zf, zr, W) +
                   Fmt2("; guide equilibrium W + F_x tan(theta) met within %.2f N fwd, %.2f N rev", ef, er) +
                   Fmt(visible ? "; predicted asymmetry %.1f N" : "; predicted asymmetry %.1f N: below 1 %% of the load, not required to show", predicted);
        break;
      }
    }
    if (c.applicable && !c.pass) res.pass = false;
    res.checks.push_back(std::move(c));
  }
}

std::vector<CheckResult> CrossChecks(const TyreSetup& tyre, const std::vector<ScenarioResult>& results) {
  std::vector<CheckResult> out;
  const ScenarioResult* drive = nullptr;
  const ScenarioResult* brake = nullptr;
  for (const ScenarioResult& r : results) {
    if (r.def->name == "drive_overspeed") drive = &r;
    if (r.def->name == "brake_stationary") brake = &r;
  }
  if (drive == nullptr || brake == nullptr || drive->fwd.samples.empty() || brake->fwd.samples.empty()) return out;
  CheckResult c;
  c.kind = CheckKind::kDriveBrakeSymmetry;
  if (!drive->drive_declared) {
    c.applicable = false;
    c.detail = "n/a (the file declares no driving slip: KPUMAX <= 0)";
    out.push_back(std::move(c));
    return out;
  }
  // Drive at kappa = +1 against brake at kappa = -1: the runtime's difference of |F_x| must be the
  // law's own at the same steady slips (a law may be asymmetric by design: SHx, SVx, PKX3...).
  Real fd = 0, fd_law = 0, fb = 0, fb_law = 0;
  SteadyMeans(tyre.model, drive->fwd, [](const Forces& f) { return f.Fx_N; }, fd, fd_law);
  SteadyMeans(tyre.model, brake->fwd, [](const Forces& f) { return f.Fx_N; }, fb, fb_law);
  const Real scale = std::max(std::abs(fd_law), std::abs(fb_law));
  const Real diff = std::abs(fd) - std::abs(fb), diff_law = std::abs(fd_law) - std::abs(fb_law);
  const Real dev = std::abs(diff - diff_law) / std::max(scale, Real(1e-9));
  c.pass = fd > 0 && fb < 0 && dev < Real(1e-3);
  c.detail = "|F_x| " + Fmt2("%.2f N (drive) vs %.2f N (brake)", fd, -fb) +
             ", the law " + Fmt2("%.2f N vs %.2f N", fd_law, -fb_law) +
             Fmt2(" (the law's own asymmetry %.2e; the runtime's differs from it by %.2e)", diff_law / std::max(scale, Real(1e-9)), dev);
  out.push_back(std::move(c));
  return out;
}

}  // namespace rtire::rig
