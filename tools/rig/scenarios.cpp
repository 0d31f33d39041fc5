// The scenario matrix and its checks. Numbers in the setups are the rig's choices (documented in
// docs/rig.md); the checks are the seed's sentences made testable.
#include "rig/scenarios.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rtire::rig {
namespace {

constexpr Real kDeg = Real(0.017453292519943295);
constexpr Real kSlipDeadband_rad = Real(1) * kDeg;  // below this a (relaxing) slip angle has no sign
constexpr Real kCamberDeadband_rad = Real(0.5) * kDeg;
constexpr Real kMirrorRelTol = Real(1e-6);   // of the channel's peak magnitude
constexpr Real kMirrorLoadFraction = Real(0.1);  // floor of the wrench scale, of the dead load
constexpr Real kSteadyFraction = Real(0.1);  // last 10 % of a run is the steady window
constexpr Real kSteadyTolLoad = Real(0.01);  // steady: variation below 1 % of the dead load
constexpr Real kAnti_rad = Real(45) * kDeg;  // the rig's "positive anti" guide inclination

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
};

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

Verdict SideForceOpposesSlip(const RunResult& r) {
  int bad = 0, n = 0;
  Real peak = 0;
  for (const Sample& s : r.samples) {
    if (std::abs(s.alpha_rad) < kSlipDeadband_rad || !(s.Fz_N > 0)) continue;
    ++n;
    if (s.Fy_N * s.alpha_rad >= 0) ++bad;
    if (std::abs(s.Fy_N) > std::abs(peak)) peak = s.Fy_N;
  }
  return {n > 0 && bad == 0, Fmt3("%g of %g samples with F_y against alpha; peak F_y %.1f N", n - bad, n, peak)};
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

Verdict CamberForceSign(const RunResult& r) {
  int bad = 0, strict = 0, n = 0;
  const Real tol = Real(1e-9) * r.dead_load_N;
  for (const Sample& s : r.samples) {
    if (std::abs(s.gamma_rad) < kCamberDeadband_rad || !(s.Fz_N > 0)) continue;
    ++n;
    // ISO: gamma > 0 (top to the right) pulls to the right (F_y < 0); the contact point moves to
    // the lean side, so M_x = -F_z e has the opposite sign of gamma.
    if (s.Fy_N * s.gamma_rad > tol * std::abs(s.gamma_rad) || s.Mx_Nm * s.gamma_rad > 0) ++bad;
    if (s.Fy_N * s.gamma_rad < 0) ++strict;
  }
  return {n > 0 && bad == 0 && strict > 0,
          Fmt3("%g of %g cambered samples with F_y towards the lean and M_x against gamma (%g strictly)",
               n - bad, n, strict)};
}

Verdict LongForce(const RunResult& r, bool drive) {
  const Real d = Dir(r);
  const Real fx = SteadyMean(r, [](const Sample& s) { return s.Fx_N; });
  const bool ok = drive ? d * fx > Real(0.1) * r.dead_load_N : d * fx < -Real(0.1) * r.dead_load_N;
  return {ok, Fmt2("steady F_x = %.1f N (V %+.0f m/s)", fx, r.samples.empty() ? 0 : r.samples[0].speed_mps)};
}

Verdict LateralFollowsCamber(const RunResult& r) {
  const Real fy = SteadyMean(r, [](const Sample& s) { return s.Fy_N; });
  const Real g = SteadyMean(r, [](const Sample& s) { return s.gamma_rad; });
  return {fy * g < 0 && std::abs(fy) > Real(0.05) * r.dead_load_N,
          Fmt2("steady F_y = %.1f N at gamma %.1f deg", fy, g / kDeg)};
}

// The combined-slip bound in the law's own form (law_traits.h). Truncation "reached": the law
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
// M_z's sign is the law's (law_traits.h): Harty and the simple laws keep their trail in the
// wheel's frame (M_z changes sign), the MF's trail follows the running direction (M_z kept).
Verdict Mirror(const RunResult& f, const RunResult& r, const LawTraits& law) {
  if (f.samples.size() != r.samples.size()) return {false, "forward and reverse runs differ in length"};
  struct Ch {
    const char* name;
    Real sign;
    Real Sample::*field;
  };
  const Ch ch[] = {{"F_x", -1, &Sample::Fx_N},   {"F_y", -1, &Sample::Fy_N},
                   {"F_z", 1, &Sample::Fz_N},    {"M_x", -1, &Sample::Mx_Nm},
                   {"M_y", -1, &Sample::My_Nm},  {"M_z", law.mz_mirror_sign, &Sample::Mz_Nm},
                   {"omega", -1, &Sample::omega_radps}, {"z", 1, &Sample::z_m}};
  // A law whose F_y (and so M_x, M_z) is asymmetric in the slip angle's sign: those three are not
  // compared (the detail says so); every other channel stays strict.
  const bool skip_lat = !law.lateral_mirrors;
  bool ok = true;
  std::string worst_name = "-";
  Real worst_rel = 0;
  for (const Ch& c : ch) {
    if (skip_lat && (c.field == &Sample::Fy_N || c.field == &Sample::Mx_Nm || c.field == &Sample::Mz_Nm)) continue;
    if (!law.mz_mirrors && c.field == &Sample::Mz_Nm) continue;
    Real peak = 0, dev = 0;
    for (std::size_t i = 0; i < f.samples.size(); ++i) {
      const Real a = f.samples[i].*c.field, b = r.samples[i].*c.field;
      peak = std::max(peak, std::abs(a));
      dev = std::max(dev, std::abs(a - c.sign * b));
    }
    const Real rel = dev / std::max(peak, Real(1e-9));
    // Forces and moments are judged against the load scale too: a channel that is nearly zero
    // (rolling resistance drag) must not demand a tighter mirror than rounding allows.
    const bool wrench = c.field != &Sample::omega_radps && c.field != &Sample::z_m;
    const Real scale = wrench ? std::max(peak, kMirrorLoadFraction * f.dead_load_N) : peak;
    if (dev > kMirrorRelTol * scale + Real(1e-9)) ok = false;
    if (rel > worst_rel) {
      worst_rel = rel;
      worst_name = c.name;
    }
  }
  std::string d = "largest mirror deviation " + Fmt("%.2e", worst_rel) + " of the peak (" + worst_name + ")";
  if (skip_lat) d += "; compared F_x, F_z, M_y, omega, z (F_y, M_x, M_z: see the n/a line)";
  else if (!law.mz_mirrors) d += "; compared every channel but M_z (see the n/a line)";
  return {ok, d};
}

// "n/a (F_y, M_x, M_z: why)" or "n/a (M_z: why)": the channels the law exempts from the mirror.
std::string MirrorExemptDetail(const LawTraits& law) {
  if (!law.lateral_mirrors) return std::string("n/a (F_y, M_x, M_z: ") + law.no_lateral_mirror_why + ")";
  return std::string("n/a (M_z: ") + law.no_mz_mirror_why + ")";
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
        {C::kRanToEnd, C::kLandingPullsBack, C::kSpinUp, C::kSteadyRolling, C::kSteadyConverged, C::kMirror});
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
        {C::kRanToEnd, C::kDriveForce, C::kSteadyConverged, C::kMirror});
    s = Base();
    s.spin = SpinMode::kStationary;
    add("brake_stationary", "longitudinal", "wheel stationary (locked, omega = 0)",
        "pure braking: F_x pulls back on the rig; symmetric with driving", Real(1.5), s,
        {C::kRanToEnd, C::kBrakeForce, C::kSteadyConverged, C::kMirror});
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
        {C::kRanToEnd, C::kDriveForce, C::kLateralFollowsCamber, C::kSteadyConverged, C::kMirror});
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
        {C::kRanToEnd, C::kBrakeForce, C::kLateralFollowsCamber, C::kSteadyConverged, C::kMirror});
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
        {C::kRanToEnd, C::kSteadyConverged, C::kMirror});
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
        {C::kRanToEnd, C::kSteadyConverged, C::kAsymmetry});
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
        Real(2), s, {C::kRanToEnd, C::kSteadyConverged, C::kMirror});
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
    case CheckKind::kMirrorExempt: return "forward/reverse mirrored, exempt channels";
    case CheckKind::kReverseUnstable: return "reverse instability detected";
    case CheckKind::kAsymmetry: return "anti-geometry asymmetry";
    case CheckKind::kSteadyConverged: return "steady state reached";
  }
  return "?";
}

const char* VerdictName(const CheckResult& c) noexcept {
  return !c.applicable ? "n/a" : c.pass ? "pass" : "FAIL";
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
  if (m.kind == ModelKind::kHarty && m.harty.Fr_N > 0) return m.harty.Fr_N / Real(9.80665);
  return Real(300);
}

ScenarioResult RunScenario(const TyreSetup& tyre, const ScenarioDef& def, const RunOptions& opt) {
  ScenarioResult res;
  res.def = &def;
  RigSetup f = def.setup;
  f.speed_mps = std::abs(opt.speed_mps);
  f.mass_kg = opt.mass_kg > 0 ? opt.mass_kg : DefaultMassKg(tyre.model);
  const Real dur = def.duration_s * opt.duration_scale;
  res.fwd = Run(tyre, f, opt.dt, dur);
  res.rev = Run(tyre, ReverseOf(f), opt.dt, dur);
  res.pass = true;
  const LawTraits law = TraitsOf(tyre.model);
  for (const CheckKind k : def.checks) {
    CheckResult c;
    c.kind = k;
    auto not_applicable = [&](const char* why) {
      c.applicable = false;
      c.pass = false;
      c.detail = std::string("n/a (") + why + ")";
    };
    Verdict vf, vr;
    auto both = [&](Verdict (*fn)(const RunResult&)) {
      vf = fn(res.fwd);
      vr = fn(res.rev);
      c.pass = vf.pass && vr.pass;
      c.detail = "fwd: " + vf.detail + "; rev: " + vr.detail;
    };
    const bool cfg_ok = res.fwd.status != RunStatus::kConfigError && res.rev.status != RunStatus::kConfigError;
    switch (k) {
      case CheckKind::kFinite:
        c.pass = cfg_ok && AllFinite(res.fwd) && AllFinite(res.rev);
        c.detail = cfg_ok ? (c.pass ? "every number finite" : "NON-FINITE output") : res.fwd.message;
        break;
      case CheckKind::kRanToEnd:
        c.pass = res.fwd.status == RunStatus::kOk && res.rev.status == RunStatus::kOk;
        c.detail = std::string("fwd ") + RunStatusName(res.fwd.status) + ", rev " + RunStatusName(res.rev.status);
        break;
      case CheckKind::kForwardRanToEnd:
        c.pass = res.fwd.status == RunStatus::kOk;
        c.detail = std::string("fwd ") + RunStatusName(res.fwd.status);
        break;
      case CheckKind::kLandingPullsBack: both(LandingPullsBack); break;
      case CheckKind::kSpinUp: both(SpinUp); break;
      case CheckKind::kSteadyRolling: both(SteadyRolling); break;
      case CheckKind::kSideForceOpposesSlip: both(SideForceOpposesSlip); break;
      case CheckKind::kOverturningMoment: {
        vf = OverturningMoment(res.fwd, law.contact_mx_zero_without_camber);
        vr = OverturningMoment(res.rev, law.contact_mx_zero_without_camber);
        c.pass = vf.pass && vr.pass;
        c.detail = "fwd: " + vf.detail + "; rev: " + vr.detail;
        break;
      }
      case CheckKind::kCamberForceSign:
        if (!law.camber_force) not_applicable(law.no_camber_why);
        else both(CamberForceSign);
        break;
      case CheckKind::kDriveForce: both([](const RunResult& r) { return LongForce(r, true); }); break;
      case CheckKind::kBrakeForce: both([](const RunResult& r) { return LongForce(r, false); }); break;
      case CheckKind::kLateralFollowsCamber:
        if (!law.camber_force) not_applicable(law.no_camber_why);
        else both(LateralFollowsCamber);
        break;
      case CheckKind::kEllipse:
        if (law.bound == FrictionBound::kNone) {
          not_applicable(law.no_bound_why);
        } else {
          vf = Ellipse(res.fwd, law);
          vr = Ellipse(res.rev, law);
          c.pass = vf.pass && vr.pass;
          c.detail = "fwd: " + vf.detail + "; rev: " + vr.detail;
        }
        break;
      case CheckKind::kSteadyConverged: both(SteadyConverged); break;
      case CheckKind::kMirrorExempt:  // added after kMirror below, not listed by scenarios
        c.applicable = false;
        c.detail = MirrorExemptDetail(law);
        break;
      case CheckKind::kMirror: {
        const Verdict v = Mirror(res.fwd, res.rev, law);
        c.pass = v.pass;
        c.detail = v.detail;
        break;
      }
      case CheckKind::kReverseUnstable: {
        // The guide springs when |F_x/F_z| tan(theta) > 1 with F_x pushing the wheel forward
        // along x_C, which a braking force does in reverse. The forward run measures the
        // tyre's |F_x/F_z| at this slip; the check expects the divergence exactly when the
        // prediction says so (a law with less locked-wheel friction converges, correctly).
        const Real fx = SteadyMean(res.fwd, [](const Sample& s) { return s.Fx_N; });
        const Real fz = SteadyMean(res.fwd, [](const Sample& s) { return s.Fz_N; });
        const Real margin = std::abs(fx) / std::max(fz, Real(1e-9)) * std::tan(def.setup.anti_rad);
        // Below 1 the load settles at W / (1 - margin), which can still exceed the rig's limit.
        const bool predicted = margin >= 1 || 1 / (1 - margin) > def.setup.unstable_load_factor;
        const bool flagged = res.rev.status == RunStatus::kUnstable && !res.rev.samples.empty() &&
                             (res.rev.samples.back().health & Health::kUnstable) != 0u;
        c.pass = AllFinite(res.rev) && res.fwd.status == RunStatus::kOk &&
                 (predicted ? flagged : res.rev.status == RunStatus::kOk);
        const std::string why =
            Fmt("|F_x/F_z| tan(theta) = %.3f", margin) +
            (margin >= 1 ? " >= 1: divergence expected"
                         : Fmt(", static load gain 1/(1 - that) = %.2f", 1 / (1 - margin)) +
                               (predicted ? " above the rig's limit: runaway expected" : ": convergence expected"));
        c.detail = why + "; " +
                   (flagged ? Fmt("reverse stopped at t = %.3f s: ", res.rev.t_stop_s) + res.rev.message
                            : std::string("reverse ") + RunStatusName(res.rev.status)) +
                   "; forward " + RunStatusName(res.fwd.status);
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
        c.pass = res.fwd.status == RunStatus::kOk && res.rev.status == RunStatus::kOk &&
                 std::abs(zf - zr) > Real(0.01) * W && ef < Real(0.01) * W && er < Real(0.01) * W;
        c.detail = Fmt3("steady F_z fwd %.1f N, rev %.1f N (dead load %.1f N)", zf, zr, W) +
                   Fmt2("; guide equilibrium W + F_x tan(theta) met within %.2f N fwd, %.2f N rev", ef, er);
        break;
      }
    }
    if (c.applicable && !c.pass) res.pass = false;
    res.checks.push_back(std::move(c));
    // Channels the law exempts from the mirror are a check of their own that does not apply:
    // reported as n/a with the reason, never counted with the mirror's pass.
    if (k == CheckKind::kMirror && (!law.lateral_mirrors || !law.mz_mirrors)) {
      CheckResult e;
      e.kind = CheckKind::kMirrorExempt;
      e.applicable = false;
      e.pass = false;
      e.detail = MirrorExemptDetail(law);
      res.checks.push_back(std::move(e));
    }
  }
  return res;
}

std::vector<CheckResult> CrossChecks(const std::vector<ScenarioResult>& results) {
  std::vector<CheckResult> out;
  const ScenarioResult* drive = nullptr;
  const ScenarioResult* brake = nullptr;
  for (const ScenarioResult& r : results) {
    if (r.def->name == "drive_overspeed") drive = &r;
    if (r.def->name == "brake_stationary") brake = &r;
  }
  if (drive != nullptr && brake != nullptr && !drive->fwd.samples.empty() && !brake->fwd.samples.empty()) {
    CheckResult c;
    c.kind = CheckKind::kMirror;
    const Real fd = SteadyMean(drive->fwd, [](const Sample& s) { return s.Fx_N; });
    const Real fb = SteadyMean(brake->fwd, [](const Sample& s) { return s.Fx_N; });
    const Real rel = std::abs(std::abs(fd) - std::abs(fb)) / std::max(std::abs(fd), Real(1e-9));
    c.pass = fd > 0 && fb < 0 && rel < Real(0.01);
    c.detail = "drive and brake symmetric: |F_x| " + Fmt2("%.2f N (drive, kappa = +1) vs %.2f N", fd, -fb) +
               " (brake, kappa = -1), " + Fmt("difference %.2e", rel);
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace rtire::rig
