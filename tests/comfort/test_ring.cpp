// The rigid-ring comfort tyre (issue 29, docs/comfort.md): the parameter mapping of the spec,
// the loader's checks, the free and loaded modes against their closed forms at 1 ms and 0.5 ms,
// the steady state against the law's, the low-frequency agreement with the relaxation tyre,
// energy, bad input and replay.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rtire/corner.h"
#include "rtire/laws/mf.h"
#include "rtire/ring.h"
#include "rtire/tire.h"
#include "support/tyres.h"

namespace rtire::test {
namespace {

constexpr double kTwoPi = 6.283185307179586;

std::string SwiftText() {
  const std::string path = std::string(RTIRE_SOURCE_DIR) + "/data/tyres/swift_car.tir";
  std::FILE* f = std::fopen(path.c_str(), "rb");
  std::string s;
  if (f == nullptr) return s;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  std::fclose(f);
  return s;
}

Model SwiftCar() {
  static const std::unique_ptr<LoadedTyre> t = LoadTyreText(SwiftText());
  EXPECT_EQ(t->status, Status::kOk) << "swift_car: " << t->load.key;
  return t->model;
}

std::string Replace(const std::string& text, const std::string& key, const std::string& line) {
  const std::size_t k = text.find("\n" + key + " ");
  EXPECT_NE(k, std::string::npos) << key;
  const std::size_t end = text.find('\n', k + 1);
  return text.substr(0, k + 1) + line + text.substr(end);
}

// The rim at height h_m over the flat road z = 0, moving at (vx, vy), spinning at omega.
WheelInput Rim(double h_m, double vx = 0, double vy = 0, double omega = 0) {
  WheelInput in;
  in.carrier.centre_pos_E_m = Vec3(0, 0, h_m);
  in.carrier.centre_vel_E_mps = Vec3(vx, vy, 0);
  in.omega_radps = omega;
  return in;
}

Tire Configured(const Model& m, std::int64_t dt_ns, RingMode mode = RingMode::kAsModel) {
  TireConfig cfg;
  cfg.ring = mode;
  cfg.diagnostics = kDiagContact | kDiagSlips;
  Tire t;
  EXPECT_EQ(t.Configure(m, cfg, Dt{dt_ns}), Status::kOk);
  return t;
}

// Frequency of a decaying oscillation about its mean from its zero crossings (interpolated), Hz.
double CrossingFrequency(const std::vector<double>& x, double dt) {
  double mean = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double first = -1, last = -1;
  int crossings = 0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double a = x[i - 1] - mean, b = x[i] - mean;
    if ((a < 0) != (b < 0)) {
      const double t = (static_cast<double>(i - 1) + a / (a - b)) * dt;
      if (first < 0) first = t;
      last = t;
      ++crossings;
    }
  }
  return crossings < 3 ? 0 : 0.5 * (crossings - 1) / (last - first);
}

// The MF vertical law's penetration for F_z (bisection on the law).
double LawPenetration(const Model& m, double Fz_N) {
  double lo = 0, hi = 0.2;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (VerticalForce(m, mid, 0, SlipInput{}) < Fz_N ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// The ring's static equilibrium under F_z on the flat: the rim's penetration and the belt's z.
struct Static {
  double rho_rim_m = 0, z_m = 0;
};
Static RingStatic(const Model& m, const RingPrepared& p, double Fz_N) {
  Static s;
  s.z_m = Fz_N / p.c_bz;
  s.rho_rim_m = LawPenetration(m, Fz_N) / p.s_z + s.z_m;
  return s;
}

double R0(const Model& m) { return Geometry(m).R0_m; }

TEST(RingParameters, TheSpecsExampleGivesItsSidewallAndResidualStiffnesses) {
  // GIVEN the spec's example (a public 245/60R16 file's values)
  RingStructure s;
  s.belt_mass_kg = 7.708;
  s.belt_Ixx_kgm2 = 0.362;
  s.belt_Iyy_kgm2 = 0.52;
  s.freq_long_Hz = 84.22;
  s.freq_lat_Hz = 38.12;
  s.freq_yaw_Hz = 42.23;
  s.freq_windup_Hz = 72.33;
  s.long_stiffness_Npm = 298000;
  s.lat_stiffness_Npm = 142000;
  s.yaw_stiffness_Nmprad = 3800;
  RingPrepared p;
  ASSERT_EQ(PrepareRing(s, 239450, 0, 0, 0.3, 1e-3, p), Status::kOk);
  // THEN c_bx = c_bz = 2.16 MN/m, c_rx = 346 kN/m, c_rz = 269 kN/m (spec §2, 3 figures)
  EXPECT_NEAR(p.c_bx / 1e6, 2.16, 0.005);
  EXPECT_NEAR(p.c_bz / 1e6, 2.16, 0.005);
  EXPECT_NEAR(p.c_rx / 1e3, 346, 0.5);
  EXPECT_NEAR(p.c_rz / 1e3, 269, 0.5);
  // and the loaded vertical mode is 89.3 Hz (spec §3)
  EXPECT_NEAR(LoadedStandstillModes(p, 0.3).vertical_Hz, 89.3, 0.05);
  // A sidewall softer than its total (a negative residual spring) is refused
  s.long_stiffness_Npm = 3e6;
  EXPECT_EQ(PrepareRing(s, 239450, 0, 0, 0.3, 1e-3, p), Status::kInvalidParameter);
  // and a mode above the step's Nyquist frequency
  s.long_stiffness_Npm = 298000;
  EXPECT_EQ(PrepareRing(s, 239450, 0, 0, 0.3, 1e-2, p), Status::kInvalidArgument);
}

TEST(RingParameters, SwiftCarCarriesTheRingAndUseModeSelectsIt) {
  const Model m = SwiftCar();
  ASSERT_EQ(m.kind, KindOf<mf::Params>());
  EXPECT_EQ(m.mf.use_mode_file, 434);
  EXPECT_TRUE(mf::RigidRingSelected(m.mf));
  EXPECT_DOUBLE_EQ(m.mf.BELT_MASS, 7.2);
  EXPECT_DOUBLE_EQ(m.mf.FREQ_WINDUP, 65);
  EXPECT_DOUBLE_EQ(m.mf.DAMP_VLOW, 0.001);
  // the ring is on by the file's USE_MODE, off on request, and on for a file without the digit
  EXPECT_TRUE(Configured(m, 1'000'000).ring().active);
  EXPECT_FALSE(Configured(m, 1'000'000, RingMode::kOff).ring().active);
  const auto plain = LoadTyreText(Replace(SwiftText(), "USE_MODE", "USE_MODE = 414"));
  ASSERT_EQ(plain->status, Status::kOk);
  EXPECT_FALSE(Configured(plain->model, 1'000'000).ring().active);
  EXPECT_TRUE(Configured(plain->model, 1'000'000, RingMode::kOn).ring().active);
}

TEST(RingParameters, BadValuesAreRejectedAtLoadWithKeyAndLine) {
  const std::string base = SwiftText();
  struct Case {
    const char* key;
    const char* line;
  };
  for (const Case& c : {Case{"BELT_MASS", "BELT_MASS = 0"}, Case{"BELT_IYY", "BELT_IYY = -0.5"},
                        Case{"FREQ_LAT", "FREQ_LAT = 0"}, Case{"DAMP_LONG", "DAMP_LONG = 1.5"},
                        Case{"DAMP_WINDUP", "DAMP_WINDUP = -0.1"}, Case{"YAW_STIFFNESS", "YAW_STIFFNESS = 0"},
                        Case{"LATERAL_STIFFNESS", "LATERAL_STIFFNESS = 0"}}) {
    const auto t = LoadTyreText(Replace(base, c.key, c.line));
    EXPECT_EQ(t->status, Status::kInvalidParameter) << c.line;
    EXPECT_EQ(std::string(t->load.key), c.key);
    EXPECT_GT(t->load.line, 0) << c.line;
  }
  // USE_MODE: a tens digit beyond 3 or a hundreds digit beyond 5 is not a mode
  for (const char* mode : {"444", "634"}) {
    const auto t = LoadTyreText(Replace(base, "USE_MODE", std::string("USE_MODE = ") + mode));
    EXPECT_EQ(t->status, Status::kUnsupported) << mode;
    EXPECT_EQ(std::string(t->load.key), "USE_MODE");
    EXPECT_GT(t->load.line, 0);
  }
}

// The rim held in the air: each degree of freedom displaced alone rings at its FREQ_*.
struct FreeMode {
  const char* name;
  double f_Hz;
  int dof;  // 0 x, 1 y, 2 theta, 3 psi, 4 phi
};

std::vector<double> RingInTheAir(const Model& m, std::int64_t dt_ns, int dof, double seconds) {
  Tire t = Configured(m, dt_ns);
  TireState s = t.state();
  switch (dof) {
    case 0: s.ring.x_m = 1e-3; break;
    case 1: s.ring.y_m = 1e-3; break;
    case 2: s.ring.theta_rad = 1e-3; break;
    case 3: s.ring.psi_rad = 1e-3; break;
    default: s.ring.phi_rad = 1e-3; break;
  }
  t.Restore(s);
  std::vector<double> f;
  const WheelInput in = Rim(1.0);
  StepOutput o;
  const double dt = static_cast<double>(dt_ns) * 1e-9;
  for (int i = 0; i < static_cast<int>(seconds / dt); ++i) {
    EXPECT_EQ(t.Step(in, o), StepStatus::kAccepted);
    EXPECT_TRUE(o.health.Has(Health::kAirborne));
    const Vec3& F = o.centre.F_E_N;
    const Vec3& M = o.centre.M_E_Nm;
    const double v[] = {F.x(), F.y(), M.y(), M.z(), M.x()};
    f.push_back(v[dof]);
  }
  return f;
}

TEST(RingModes, FreeModesEqualTheFileFrequenciesAtHalfAndOneMillisecond) {
  const Model m = SwiftCar();
  const FreeMode modes[] = {{"FREQ_LONG", m.mf.FREQ_LONG, 0},
                            {"FREQ_LAT", m.mf.FREQ_LAT, 1},
                            {"FREQ_WINDUP", m.mf.FREQ_WINDUP, 2},
                            {"FREQ_YAW", m.mf.FREQ_YAW, 3},
                            {"FREQ_YAW (camber)", m.mf.FREQ_YAW, 4}};
  for (const FreeMode& fm : modes) {
    for (const auto& [dt_ns, bound] : {std::pair<std::int64_t, double>{500'000, 0.01}, {1'000'000, 0.03}}) {
      const double dt = static_cast<double>(dt_ns) * 1e-9;
      const double f = CrossingFrequency(RingInTheAir(m, dt_ns, fm.dof, 0.5), dt);
      std::printf("free %-18s dt %.1f ms: expected %.2f Hz, measured %.2f Hz (%+.2f %%)\n", fm.name, dt * 1e3,
                  fm.f_Hz, f, 100 * (f / fm.f_Hz - 1));
      EXPECT_NEAR(f / fm.f_Hz, 1, bound) << fm.name << " dt " << dt;
    }
  }
}

// Loaded on the flat at standstill (rim fixed at the height of F_z = FNOMIN), the ring started
// in one eigenvector of the closed form.
std::vector<double> LoadedStandstill(const Model& m, std::int64_t dt_ns, int mode, double seconds,
                                     double& f_expected) {
  Tire t = Configured(m, dt_ns);
  const RingPrepared& p = t.ring();
  const Static st = RingStatic(m, p, m.mf.FNOMIN);
  const double r = R0(m) - st.rho_rim_m + st.z_m;  // the belt's loaded radius
  const RingLoadedModes cf = LoadedStandstillModes(p, r);
  // settled at rest first (the rolling-resistance moment and the vertical law's curvature move
  // the equilibrium a little), then displaced along the mode
  TireState s0 = t.state();
  s0.ring.z_m = st.z_m;
  t.Restore(s0);
  const WheelInput in = Rim(R0(m) - st.rho_rim_m);
  StepOutput o;
  for (int i = 0; i < 3000; ++i) EXPECT_EQ(t.Step(in, o), StepStatus::kAccepted);
  TireState s = t.state();
  if (mode == 0) {
    s.ring.z_m += 2e-4;
    f_expected = cf.vertical_Hz;
  } else {
    // K = [[c_bx + c_rx, -c_rx r], [-c_rx r, c_bth + c_rx r^2]] (theta > 0 forward rolling: the
    // spec's off-diagonal sign with theta the other way), M = diag(m, I).
    f_expected = mode == 1 ? cf.fore_aft_low_Hz : cf.fore_aft_high_Hz;
    const double w2 = std::pow(kTwoPi * f_expected, 2);
    const double a = p.c_bx + p.c_rx - w2 * p.m_kg, b = -p.c_rx * r;
    const double x = 2e-4, theta = -a * x / b;  // (K - w^2 M) e = 0, first row
    s.ring.x_m += x;
    s.ring.theta_rad += theta;
    s.ring.u_m += -(x - r * theta);  // the patch sticks: u follows the belt's contact point
  }
  t.Restore(s);
  std::vector<double> out;
  const double dt = static_cast<double>(dt_ns) * 1e-9;
  for (int i = 0; i < static_cast<int>(seconds / dt); ++i) {
    EXPECT_EQ(t.Step(in, o), StepStatus::kAccepted);
    out.push_back(mode == 0 ? o.centre.F_E_N.z() : o.centre.F_E_N.x());
  }
  return out;
}

TEST(RingModes, LoadedStandstillModesEqualTheClosedFormWithinTwoPercent) {
  const Model m = SwiftCar();
  const char* names[] = {"vertical", "fore-aft/wind-up low", "fore-aft/wind-up high"};
  for (int mode = 0; mode < 3; ++mode) {
    for (std::int64_t dt_ns : {500'000, 1'000'000}) {
      double f_cf = 0;
      const double dt = static_cast<double>(dt_ns) * 1e-9;
      // the first 50 ms: the patch's low-speed damping takes the high mode away within a few cycles
      const double f = CrossingFrequency(LoadedStandstill(m, dt_ns, mode, mode == 2 ? 0.05 : 0.25, f_cf), dt);
      std::printf("loaded %-22s dt %.1f ms: closed form %.2f Hz, measured %.2f Hz (%+.2f %%)\n", names[mode],
                  dt * 1e3, f_cf, f, 100 * (f / f_cf - 1));
      EXPECT_NEAR(f / f_cf, 1, dt_ns == 500'000 ? 0.02 : 0.04) << names[mode];
    }
  }
}

TEST(RingSteadyState, SettledForcesEqualTheLawsSteadyStateWithin1e6) {
  // GIVEN swift_car rolling at 10 m/s with kappa 0.03 and alpha 0.02 rad near FNOMIN
  const Model m = SwiftCar();
  Tire t = Configured(m, 1'000'000);
  const Static st = RingStatic(m, t.ring(), m.mf.FNOMIN);
  const double h = R0(m) - st.rho_rim_m;
  // Re from the law at the step (read back after a first step), omega for kappa = 0.03
  StepOutput o;
  WheelInput in = Rim(h, 10, 0.2, 10 / h);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(t.Step(in, o), StepStatus::kAccepted);
  in.omega_radps = (10 + 0.03 * 10) / o.Re_m;
  t.Reset();
  for (int i = 0; i < 6000; ++i) ASSERT_EQ(t.Step(in, o), StepStatus::kAccepted);
  // THEN the rim's forces (the sidewalls') equal the law's steady state at the same slips and load
  const StepDiagnostics& d = t.diagnostics();
  SlipInput s;
  s.Fz_N = o.contact.Fz_N;
  s.kappa = -(10 - o.Re_m * in.omega_radps) / 10;
  s.alpha_rad = std::atan(0.2 / 10);
  s.vx_mps = 10;
  s.omega_radps = in.omega_radps;
  s.omega_given = true;
  // the patch's slips are the rim's (the belt at rest relative to the rim)
  EXPECT_NEAR(d.kappa, s.kappa, 1e-9);
  EXPECT_NEAR(d.alpha_rad, s.alpha_rad, 1e-9);
  EXPECT_NEAR(d.kappa_t, s.kappa, 1e-9);
  EXPECT_NEAR(d.alpha_t_rad, s.alpha_rad, 1e-9);
  EXPECT_NEAR(s.kappa, 0.03, 1e-3);
  const ForceOutput law = Evaluate(m, MakeSteadyState(s));
  const Vec3& F = o.centre.F_E_N;
  std::printf("steady: Fx %.6f vs %.6f, Fy %.6f vs %.6f, Fz %.6f vs %.6f\n", F.x(), law.Fx_N, F.y(), law.Fy_N,
              F.z(), s.Fz_N);
  EXPECT_NEAR(F.x() / law.Fx_N, 1, 1e-6);
  EXPECT_NEAR(F.y() / law.Fy_N, 1, 1e-6);
  EXPECT_NEAR(F.z() / s.Fz_N, 1, 1e-6);
  EXPECT_NEAR(o.contact.Fx_N / law.Fx_N, 1, 1e-6);
  EXPECT_NEAR(o.contact.Mz_Nm / law.Mz_Nm, 1, 1e-6);
}

TEST(RingYaw, SteadySeriesYawStiffnessIsTheFilesYawStiffness) {
  // GIVEN swift_car rolling freely at 10 m/s with alpha 0.02 rad near FNOMIN: the law's M_z
  const Model m = SwiftCar();
  Tire t = Configured(m, 1'000'000);
  const RingPrepared& p = t.ring();
  const Static st = RingStatic(m, p, m.mf.FNOMIN);
  const double h = R0(m) - st.rho_rim_m;
  StepOutput o;
  WheelInput in = Rim(h, 10, 0.2, 10 / h);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(t.Step(in, o), StepStatus::kAccepted);
  in.omega_radps = 10 / o.Re_m;
  t.Reset();
  for (int i = 0; i < 6000; ++i) ASSERT_EQ(t.Step(in, o), StepStatus::kAccepted);
  // THEN the residual yaw spring carries the law's M_z (the patch's yaw beta), and the yaw
  // deflection rim to patch (the belt's psi + beta) is M_z / YAW_STIFFNESS: the belt's psi also
  // carries the patch force's moment about the belt centre (its lateral and fore-aft offsets),
  // 2e-5 of M_z at free rolling, hence the bound 1e-3; without beta the ratio is c_rpsi / (c_bpsi +
  // c_rpsi) = 0.15
  const RingState& r = t.state().ring;
  const double Mz = o.contact.Mz_Nm;
  ASSERT_GT(std::abs(Mz), 1.0);
  const double total_rad = r.psi_rad + r.beta_rad;
  std::printf("yaw: M_z %.4f N m, c_rpsi beta %.6f N m, psi %.4e + beta %.4e = %.4e rad vs M_z/K %.4e (%+.3f %%)\n",
              Mz, p.c_rpsi * r.beta_rad, r.psi_rad, r.beta_rad, total_rad, Mz / m.mf.YAW_STIFFNESS,
              100 * (total_rad * m.mf.YAW_STIFFNESS / Mz - 1));
  EXPECT_NEAR(p.c_rpsi * r.beta_rad / Mz, 1, 1e-6);
  EXPECT_NEAR(total_rad * m.mf.YAW_STIFFNESS / Mz, 1, 1e-3);
  // AND the belt's yaw rate over the rim turns the patch: the law's turn slip is -(r + wpsi) / V_x
  TireState s = t.state();
  s.ring.wpsi_radps = 0.5;
  t.Restore(s);
  ASSERT_EQ(t.Step(in, o), StepStatus::kAccepted);
  EXPECT_NEAR(t.diagnostics().phit_1pm, -0.5 / 10, 1e-12);
}

// The belt's yaw rung from psi = 1e-3 rad on the flat at standstill (rim held at FNOMIN's height):
// the largest |psi| in [t0, t0 + 25 ms].
double StandstillYawAmplitude(const Model& m, double t0) {
  Tire t = Configured(m, 500'000);
  const Static st = RingStatic(m, t.ring(), m.mf.FNOMIN);
  const WheelInput in = Rim(R0(m) - st.rho_rim_m);
  StepOutput o;
  for (int i = 0; i < 2000; ++i) EXPECT_EQ(t.Step(in, o), StepStatus::kAccepted);
  TireState s = t.state();
  s.ring.psi_rad = 1e-3;
  t.Restore(s);
  double peak = 0;
  for (int i = 1; i <= static_cast<int>((t0 + 0.025) / 5e-4); ++i) {
    EXPECT_EQ(t.Step(in, o), StepStatus::kAccepted);
    if (i * 5e-4 >= t0) peak = std::max(peak, std::abs(t.state().ring.psi_rad));
  }
  return peak;
}

TEST(RingYaw, LowSpeedYawDampingDecaysTheBeltsYawAsItsClosedForm) {
  // GIVEN swift_car loaded at standstill (low-speed weight 1), with and without DAMP_VLOW
  const Model m = SwiftCar();
  Model undamped = m;
  undamped.mf.DAMP_VLOW = 0;
  const RingPrepared p = Configured(m, 500'000).ring();
  // THEN the belt's yaw decays faster by exp(-k_vpsi t / (2 BELT_IXX)), k_vpsi = DAMP_VLOW c_rpsi
  // (the yaw block is a damped oscillator: the law gives no M_z at zero slip): bound 1 %
  const double t0 = 0.1;
  const double ratio = StandstillYawAmplitude(m, t0) / StandstillYawAmplitude(undamped, t0);
  const double expected = std::exp(-m.mf.DAMP_VLOW * p.c_rpsi * t0 / (2 * p.Ixx_kgm2));
  std::printf("standstill yaw decay at %.2f s: DAMP_VLOW on/off %.4f, closed form %.4f\n", t0, ratio, expected);
  EXPECT_NEAR(ratio / expected, 1, 0.01);
}

// Amplitude of a sinusoid at f_Hz in x (least squares over whole periods), from t0 on.
double Amplitude(const std::vector<double>& x, double dt, double f_Hz, double t0) {
  double c = 0, s = 0;
  int n = 0;
  const std::size_t i0 = static_cast<std::size_t>(t0 / dt);
  for (std::size_t i = i0; i < x.size(); ++i, ++n) {
    const double ph = kTwoPi * f_Hz * static_cast<double>(i) * dt;
    c += x[i] * std::cos(ph);
    s += x[i] * std::sin(ph);
  }
  return 2 * std::hypot(c, s) / n;
}

// Steer (lateral velocity) or brake (spin) sine at f_Hz, 20 m/s: F_y or F_x amplitude at the rim.
double LowFrequencyResponse(const Model& m, RingMode mode, bool steer, double f_Hz) {
  Tire t = Configured(m, 1'000'000, mode);
  double h = R0(m) - LawPenetration(m, m.mf.FNOMIN);
  if (t.ring().active) h = R0(m) - RingStatic(m, t.ring(), m.mf.FNOMIN).rho_rim_m;
  const double V = 20, Re = h;  // omega's mean: free rolling at about R_e
  std::vector<double> F;
  StepOutput o;
  const double dt = 1e-3;
  const double T = 2.0 + 4.0 / f_Hz;
  for (int i = 0; i < static_cast<int>(T / dt); ++i) {
    const double ph = std::sin(kTwoPi * f_Hz * i * dt);
    const WheelInput in = steer ? Rim(h, V, V * 0.02 * ph, V / Re) : Rim(h, V, 0, V / Re * (1 - 0.03 * ph));
    EXPECT_EQ(t.Step(in, o), StepStatus::kAccepted);
    F.push_back(steer ? o.centre.F_E_N.y() : o.centre.F_E_N.x());
  }
  return Amplitude(F, dt, f_Hz, 2.0);
}

TEST(RingLowFrequency, SteerAndBrakeBelow5HzAgreeWithTheRelaxationTyreWithin3Percent) {
  const Model m = SwiftCar();
  for (bool steer : {true, false}) {
    for (double f : {0.5, 1.0, 2.0, 4.0}) {
      const double ring = LowFrequencyResponse(m, RingMode::kAsModel, steer, f);
      const double relax = LowFrequencyResponse(m, RingMode::kOff, steer, f);
      std::printf("%s %.1f Hz: ring %.1f N, relaxation %.1f N (%+.2f %%)\n", steer ? "steer" : "brake", f, ring,
                  relax, 100 * (ring / relax - 1));
      EXPECT_NEAR(ring / relax, 1, 0.03) << (steer ? "steer " : "brake ") << f << " Hz";
    }
  }
}

// The ring's energy relative to the rim (kinetic + sidewalls), undamped, in the air.
double Energy(const RingPrepared& p, const RingState& s) {
  return 0.5 * (p.m_kg * (s.vx_mps * s.vx_mps + s.vy_mps * s.vy_mps + s.vz_mps * s.vz_mps) +
                p.Iyy_kgm2 * s.wtheta_radps * s.wtheta_radps +
                p.Ixx_kgm2 * (s.wphi_radps * s.wphi_radps + s.wpsi_radps * s.wpsi_radps) + p.c_bx * s.x_m * s.x_m +
                p.c_by * s.y_m * s.y_m + p.c_bz * s.z_m * s.z_m + p.c_btheta * s.theta_rad * s.theta_rad +
                p.c_bphi * s.phi_rad * s.phi_rad + p.c_bpsi * s.psi_rad * s.psi_rad);
}

TEST(RingEnergy, UndampedRingKeepsItsEnergyWithin0p1PercentOver10s) {
  // GIVEN swift_car with every damping set to zero, the rim held in the air, every DOF displaced
  std::string text = SwiftText();
  for (const char* k : {"DAMP_LONG", "DAMP_LAT", "DAMP_YAW", "DAMP_WINDUP", "DAMP_RESIDUAL", "DAMP_VLOW"})
    text = Replace(text, k, std::string(k) + " = 0");
  const auto lt = LoadTyreText(text);
  ASSERT_EQ(lt->status, Status::kOk);
  Tire t = Configured(lt->model, 1'000'000);
  TireState s = t.state();
  s.ring.x_m = 1e-3;
  s.ring.z_m = -5e-4;
  s.ring.y_m = 2e-3;
  s.ring.theta_rad = 2e-3;
  s.ring.phi_rad = 1e-3;
  s.ring.psi_rad = -1e-3;
  t.Restore(s);
  const double e0 = Energy(t.ring(), t.state().ring);
  double worst = 0;
  StepOutput o;
  for (int i = 0; i < 10000; ++i) {
    ASSERT_EQ(t.Step(Rim(1.0), o), StepStatus::kAccepted);
    worst = std::max(worst, std::abs(Energy(t.ring(), t.state().ring) / e0 - 1));
  }
  std::printf("undamped ring, 10 s at 1 ms: worst energy drift %.3g\n", worst);
  EXPECT_LT(worst, 1e-3);
}

TEST(RingBadInput, NaNAndAbsurdInputsNeverReachTheOutputs) {
  const Model m = SwiftCar();
  Tire t = Configured(m, 1'000'000);
  const double h = R0(m) - RingStatic(m, t.ring(), m.mf.FNOMIN).rho_rim_m;
  StepOutput o;
  for (int i = 0; i < 200; ++i) ASSERT_EQ(t.Step(Rim(h, 10, 0, 10 / h), o), StepStatus::kAccepted);
  const TireState before = t.state();
  const double nan = std::nan("");
  for (const WheelInput& bad : {Rim(nan, 10), Rim(h, nan), Rim(h, 10, 0, nan), Rim(h, 1e9), Rim(h, 10, 0, 1e9)}) {
    EXPECT_EQ(t.Step(bad, o), StepStatus::kRejectedHeld);
    EXPECT_TRUE(std::isfinite(o.centre.F_E_N.x() + o.centre.M_E_Nm.y() + o.contact.Fz_N));
    EXPECT_EQ(std::memcmp(&before, &t.state(), sizeof before), 0);
  }
  // absurd but accepted motion: deep penetration, spinning at standstill, reverse: finite
  for (const WheelInput& hard : {Rim(0.05, 0, 0, 0), Rim(h, 0, 0, 300), Rim(h, -15, 1, -15 / h), Rim(h, 0, 0, 0)}) {
    for (int i = 0; i < 300; ++i) {
      (void)t.Step(hard, o);
      ASSERT_TRUE(std::isfinite(o.centre.F_E_N.norm() + o.centre.M_E_Nm.norm() + o.contact.Fx_N + o.contact.Fy_N))
          << i;
    }
  }
}

TEST(RingStandstill, AWheelAtRestSettlesAndAReversingWheelMirrorsTheForwardOne) {
  const Model m = SwiftCar();
  Tire t = Configured(m, 1'000'000);
  const double h = R0(m) - RingStatic(m, t.ring(), m.mf.FNOMIN).rho_rim_m;
  StepOutput o;
  for (int i = 0; i < 3000; ++i) ASSERT_EQ(t.Step(Rim(h), o), StepStatus::kAccepted);
  // at rest: no longitudinal or lateral force, the load FNOMIN
  EXPECT_NEAR(o.centre.F_E_N.x(), 0, 1e-6);
  EXPECT_NEAR(o.centre.F_E_N.z() / m.mf.FNOMIN, 1, 1e-6);
  // braking forward and backward at 10 m/s (kappa -0.05): F_x opposes the motion, same size
  Tire fwd = Configured(m, 1'000'000), rev = Configured(m, 1'000'000);
  for (int i = 0; i < 3000; ++i) {
    (void)fwd.Step(Rim(h, 10, 0, 0.95 * 10 / h), o);
  }
  const double Fx_fwd = o.centre.F_E_N.x();
  for (int i = 0; i < 3000; ++i) {
    (void)rev.Step(Rim(h, -10, 0, -0.95 * 10 / h), o);
  }
  const double Fx_rev = o.centre.F_E_N.x();
  EXPECT_LT(Fx_fwd, -100);
  EXPECT_GT(Fx_rev, 100);
  EXPECT_NEAR(Fx_rev / -Fx_fwd, 1, 0.05);
}

TEST(RingReplay, TwoRunsAreBitIdenticalAndRestoreRepeatsTheRest) {
  const Model m = SwiftCar();
  const double h = R0(m) - 0.02;
  auto run = [&](Tire& t, int from, int to, std::vector<double>& out) {
    StepOutput o;
    for (int i = from; i < to; ++i) {
      const double ph = std::sin(0.05 * i);
      (void)t.Step(Rim(h + 0.003 * ph, 12, 0.3 * ph, 12 / h * (1 - 0.05 * ph)), o);
      out.push_back(o.centre.F_E_N.x());
      out.push_back(o.centre.F_E_N.z());
      out.push_back(o.centre.M_E_Nm.y());
    }
  };
  Tire a = Configured(m, 1'000'000), b = Configured(m, 1'000'000);
  std::vector<double> ra, rb, rc;
  run(a, 0, 2000, ra);
  run(b, 0, 1000, rb);
  const TireState mid = b.state();
  run(b, 1000, 2000, rb);
  ASSERT_EQ(ra.size(), rb.size());
  EXPECT_EQ(std::memcmp(ra.data(), rb.data(), ra.size() * sizeof(double)), 0);
  Tire c = Configured(m, 1'000'000);
  c.Restore(mid);
  run(c, 1000, 2000, rc);
  EXPECT_EQ(std::memcmp(ra.data() + 3000, rc.data(), rc.size() * sizeof(double)), 0);
}

// The series stiffness of the tyre at the contact point at a load, lateral or longitudinal, from
// the phase of F_y (F_x) behind a slow lateral-velocity (spin) sine at 5 m/s: first order with
// the relaxation length sigma = |K| / C, so C = |K| omega / (V tan(lag)).
double SeriesStiffness(const Model& m, RingMode mode, double Fz_N, bool lateral) {
  Tire t = Configured(m, 1'000'000, mode);
  double h = R0(m) - LawPenetration(m, Fz_N);
  if (t.ring().active) h = R0(m) - RingStatic(m, t.ring(), Fz_N).rho_rim_m;
  const double V = 5, w = kTwoPi * 1.0, dt = 1e-3;
  double c = 0, s = 0;
  StepOutput o;
  for (int i = 0; i < 4000; ++i) {
    const double ph = w * i * dt, sn = 0.002 * std::sin(ph);
    EXPECT_EQ(t.Step(lateral ? Rim(h, V, V * sn, V / h) : Rim(h, V, 0, V / h * (1 + sn)), o), StepStatus::kAccepted);
    if (i >= 2000) {  // two periods settled, two recorded
      const double F = lateral ? -o.centre.F_E_N.y() : o.centre.F_E_N.x();
      c += F * std::cos(ph);
      s += F * std::sin(ph);
    }
  }
  const RuntimeProperties x = ZeroSlipProperties(m, o.contact.Fz_N, 0, V, V / h, 0, 1);
  return std::abs(lateral ? x.Kya_Nprad : x.Kxk_N) * w / (V * (-c / s));  // tan(lag) = -c/s
}

TEST(RingResidual, ResidualSpringsFollowPcfxAndPcfyAtTwoLoads) {
  // GIVEN swift_car with PCFX1 = 0.2 and PCFY1 = 0.1 (the totals' load dependence), and the same
  // file with both 0: C(F_z) = STIFFNESS (1 + PCF1 dfz), dfz = (F_z - FNOMIN) / FNOMIN (PCF2 = 0,
  // PCF3 at the nominal pressure has no effect).
  std::string text = Replace(SwiftText(), "PCFX1", "PCFX1 = 0.2");
  const auto with = LoadTyreText(Replace(text, "PCFY1", "PCFY1 = 0.1"));
  const auto without = LoadTyreText(Replace(Replace(text, "PCFX1", "PCFX1 = 0"), "PCFY1", "PCFY1 = 0"));
  ASSERT_EQ(with->status, Status::kOk);
  ASSERT_EQ(without->status, Status::kOk);
  // Compliances add in series (sidewalls, wind-up or camber, residual): the residual spring alone
  // changes between the two files, so the measured compliances differ by 1/C_with - 1/C_without
  // whatever the sidewalls' share (docs/comfort.md "Parameters").
  for (const bool lateral : {false, true}) {
    const double C0 = lateral ? with->model.mf.LATERAL_STIFFNESS : with->model.mf.LONGITUDINAL_STIFFNESS;
    const double pcf1 = lateral ? 0.1 : 0.2;
    for (const double load : {1.0, 1.6}) {
      const double Fz = load * with->model.mf.FNOMIN;
      const double closed = 1 / (C0 * (1 + pcf1 * (load - 1))) - 1 / C0;
      const double measured = 1 / SeriesStiffness(with->model, RingMode::kAsModel, Fz, lateral) -
                              1 / SeriesStiffness(without->model, RingMode::kAsModel, Fz, lateral);
      std::printf("%s, F_z %.0f N: compliance change closed form %.4g m/N, ring %.4g m/N\n",
                  lateral ? "lateral" : "longitudinal", Fz, closed, measured);
      EXPECT_NEAR(measured, closed, 0.05 * std::abs(1 / C0 - 1 / (C0 * (1 + 0.6 * pcf1)))) << lateral << " " << Fz;
      if (load > 1) {
        EXPECT_NEAR(measured, lateral ? -3.742e-7 : -3.021e-7, 5e-11) << "docs/comfort.md's figure";
      }
    }
  }
}

// The ring's spin linearisation (StepDiagnostics::dTy_domega_Nmsprad) is the derivative of the
// step's centre moment about the spin axis: a central difference of two steps from one state.
TEST(RingSpin, CentreMomentDerivativeMatchesAFiniteDifferenceOfTheStep) {
  const Model m = SwiftCar();
  TireConfig cfg;
  cfg.diagnostics = kDiagSpinLinearisation;
  Tire t;
  ASSERT_EQ(t.Configure(m, cfg, Dt{1'000'000}), Status::kOk);
  ASSERT_TRUE(t.ring().active);
  const double h = R0(m) - RingStatic(m, t.ring(), m.mf.FNOMIN).rho_rim_m;
  // braking at 10 m/s (kappa about -0.03) and creeping at 0.3 m/s (the low-speed dampers)
  for (const double V : {10.0, 0.3}) {
    t.Reset();
    StepOutput o;
    for (int i = 0; i < 500; ++i) ASSERT_EQ(t.Step(Rim(h, V, 0, 0.97 * V / h), o), StepStatus::kAccepted);
    const TireState s = t.state();
    const double w = 0.97 * V / h, dw = 1e-4;
    StepDiagnostics d;
    ASSERT_EQ(t.Step(Rim(h, V, 0, w), o, d), StepStatus::kAccepted);
    const double D = d.dTy_domega_Nmsprad;
    t.Restore(s);
    ASSERT_EQ(t.Step(Rim(h, V, 0, w + dw), o), StepStatus::kAccepted);
    const double T_plus = o.centre.M_E_Nm.y();
    t.Restore(s);
    ASSERT_EQ(t.Step(Rim(h, V, 0, w - dw), o), StepStatus::kAccepted);
    const double fd = (T_plus - o.centre.M_E_Nm.y()) / (2 * dw);
    std::printf("V %.1f m/s: dT/domega %.4f N m s/rad, central difference %.4f\n", V, D, fd);
    EXPECT_LT(D, 0) << V;  // the tyre resists a faster spin
    EXPECT_NEAR(D / fd, 1, 1e-3) << V;
    // the figures docs/comfort.md quotes
    EXPECT_NEAR(D, V > 1 ? -99.2931 : -1938.2591, 5e-4) << V;
    EXPECT_NEAR(fd, V > 1 ? -99.2942 : -1938.2598, 5e-4) << V;
  }
}

// The rim's low-speed damper (docs/comfort.md "Low speed") is bounded by the road's friction: a
// locked wheel (omega = 0) loaded at FNOMIN sliding at 0.5 m/s (below V_low, w = 0.5) would give
// w k_low 0.5 m/s, well over mu F_z, unbounded; bounded, the road's F_x stays within
// max(|F_law|, F_z) (mu_road 1; F_law <= the MF peak, D_x below 1.3 F_z for swift_car) and the
// damper still opposes the slide.
TEST(RingLowSpeed, TheRimDamperStaysWithinTheRoadsFriction) {
  const Model m = SwiftCar();
  Tire t = Configured(m, 1'000'000);
  ASSERT_TRUE(t.ring().active);
  const double h = R0(m) - RingStatic(m, t.ring(), m.mf.FNOMIN).rho_rim_m;
  StepOutput o;
  double worst = 0;
  for (int i = 0; i < 300; ++i) {
    ASSERT_EQ(t.Step(Rim(h, 0.5, 0, 0), o), StepStatus::kAccepted);
    if (i >= 100) worst = std::max(worst, std::abs(o.contact.Fx_N) / o.contact.Fz_N);
  }
  std::printf("locked wheel sliding at 0.5 m/s on the ring: largest |F_x|/F_z %.4f, last F_x %.1f N\n", worst,
              o.contact.Fx_N);
  EXPECT_LT(o.contact.Fx_N, 0);  // against the slide
  EXPECT_LT(worst, 1.3);
}

// A Corner on the ring (the rim's spin inertia IYY - BELT_IYY) braking the wheel of a car that
// decelerates to a stop at dt = 1 ms: finite, no growing spin oscillation, held at rest after.
std::vector<double> CornerBrakingToRest(const Model& m, double I_rim_kgm2, bool& finite, bool& held) {
  Corner c;
  CornerParams cp;
  cp.spin_inertia_kgm2 = I_rim_kgm2;
  EXPECT_EQ(c.Configure(m, TireConfig{}, cp, Dt{1'000'000}), Status::kOk);
  Tire probe = Configured(m, 1'000'000);
  const double h = R0(m) - RingStatic(m, probe.ring(), m.mf.FNOMIN).rho_rim_m;
  c.Reset(10 / h);
  std::vector<double> slip_speed;  // V - omega h, m/s
  finite = true;
  CornerOutput out;
  for (int i = 0; i < 3000; ++i) {
    const double V = std::max(10 - 5e-3 * i, 0.0);  // 5 m/s^2 to rest at 2 s
    CornerInput in;
    in.wheel = Rim(h, V);
    in.brake_torque_Nm = 600;
    finite = finite && c.Step(in, out) == StepStatus::kAccepted && std::isfinite(out.omega_radps) &&
             std::isfinite(out.tire.centre.F_E_N.x() + out.tire.centre.M_E_Nm.y());
    slip_speed.push_back(V - out.omega_radps * h);
  }
  held = out.holding && out.omega_radps == 0;
  return slip_speed;
}

TEST(RingCorner, BrakingToStandstillAtOneMillisecondIsStableAndFinite) {
  const Model m = SwiftCar();
  // The file's rim (IYY - BELT_IYY = 0.2 kg m^2) and a light one (0.02 kg m^2), on which a spin
  // integrator explicit in the tyre's moment (no linearisation) diverges at 1 ms.
  for (const double I_rim : {m.mf.IYY - m.mf.BELT_IYY, 0.02}) {
    bool finite = false, held = false;
    const std::vector<double> vs = CornerBrakingToRest(m, I_rim, finite, held);
    EXPECT_TRUE(finite) << I_rim;
    EXPECT_TRUE(held) << I_rim;
    // After the start (0.2 s) the slip speed follows the slow deceleration: its step-to-step
    // change stays small (an unstable spin integration oscillates at the step's Nyquist frequency).
    double worst = 0;
    for (std::size_t i = 201; i < vs.size(); ++i) worst = std::max(worst, std::abs(vs[i] - vs[i - 1]));
    std::printf("corner on the ring, rim %.2f kg m^2, 1 ms: largest step-to-step slip-speed change %.4g m/s\n",
                I_rim, worst);
    EXPECT_LT(worst, 0.05) << I_rim;
  }
}

}  // namespace
}  // namespace rtire::test
