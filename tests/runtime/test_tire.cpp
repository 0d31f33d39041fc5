// The tyre runtime with the Harty law: steady-state convergence, step-size robustness, reverse,
// airborne, bad input, no allocation, snapshot/restore (runtime.md §9 items 1, 2, 5, 6, 8, 9).
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "runtime_fixture.h"
#include "support/alloc_guard.h"

namespace rtire::test {
namespace {

double RelErr(double got, double ref) { return std::abs(got - ref) / std::max(1.0, std::abs(ref)); }

// ---- 1. Steady state -------------------------------------------------------------------------

struct SteadyCase {
  double kappa, alpha_rad, gamma_rad, Fz_N, V_mps;
};

class SteadyState : public ::testing::TestWithParam<SteadyCase> {};

TEST_P(SteadyState, ConvergesToTheForceLaw) {
  // GIVEN the Harty car tyre held at constant V_x, omega, alpha, gamma and penetration
  const SteadyCase c = GetParam();
  const Model m = HartyCar();
  Tire tire = MakeTire(m);
  const Rolling r{c.V_mps, c.kappa, c.alpha_rad, c.gamma_rad, c.Fz_N};
  const WheelInput in = RollingInput(m, r);
  // WHEN it runs for 30 relaxation lengths of travel (e^-30 ~ 1e-13; after 20 lengths the
  // first-order lag from rest is still e^-20 = 2e-9 away, above the 1e-9 target)
  const double sigma_m = m.harty.sigma_m;
  const int steps = static_cast<int>(std::ceil(30 * sigma_m / (std::abs(c.V_mps) * 1e-3)));
  StepRecord o;
  for (int i = 0; i < steps; ++i) EXPECT_EQ(tire.Step(in, o, o), StepStatus::kAccepted);
  // THEN every output equals the law's steady state within 1e-9 relative (scale max(1, |ref|))
  const ForceOutput ref = SteadyLaw(m, r);
  EXPECT_LT(RelErr(o.contact.Fz_N, ref.Fz_N), 1e-9);
  EXPECT_LT(RelErr(o.contact.Fx_N, ref.Fx_N), 1e-9) << o.contact.Fx_N << " vs " << ref.Fx_N;
  EXPECT_LT(RelErr(o.contact.Fy_N, ref.Fy_N), 1e-9) << o.contact.Fy_N << " vs " << ref.Fy_N;
  EXPECT_LT(RelErr(o.contact.Mx_Nm, ref.Mx_Nm), 1e-9);
  EXPECT_LT(RelErr(o.contact.My_Nm, ref.My_Nm), 1e-9);
  EXPECT_LT(RelErr(o.contact.Mz_Nm, ref.Mz_Nm), 1e-9) << o.contact.Mz_Nm << " vs " << ref.Mz_Nm;
  EXPECT_NEAR(o.kappa_t, o.kappa, 1e-12);
  EXPECT_NEAR(o.alpha_t_rad, o.alpha_rad, 1e-12);
  EXPECT_FALSE(o.health.Has(Health::kLowSpeed));
  EXPECT_GT(std::abs(ref.Fy_N) + std::abs(ref.Fx_N), 1.0) << "a case with force";
}

INSTANTIATE_TEST_SUITE_P(
    Grid, SteadyState,
    ::testing::Values(SteadyCase{0.0, 0.02, 0.0, 4000, 20}, SteadyCase{0.05, 0.0, 0.0, 4000, 20},
                      SteadyCase{-0.08, 0.05, 0.0, 3000, 15}, SteadyCase{0.03, -0.1, 0.05, 5000, 30},
                      SteadyCase{-0.3, 0.2, -0.1, 4000, 20}, SteadyCase{0.0, 0.0, 0.1, 4000, 10},
                      SteadyCase{0.02, 0.03, 0.0, 4000, -12}, SteadyCase{-1.0, 0.0, 0.0, 4000, 20}));

// ---- 2. Step size ----------------------------------------------------------------------------

TEST(StepSize, ManoeuvreAgreesWithTheFineStepRunAtTheDocumentedFigures) {
  // GIVEN the 5 s combined-slip manoeuvre, sampled every 2 ms
  const Model m = HartyCar();
  const Trace ref = RunManoeuvre(m, 5.0, 100'000, 20);  // 0.1 ms
  // docs/runtime.md item 2: the worst RMS error of F_x, F_y, M_z as a fraction of the peak is
  // 0.16 %, 0.37 % and 0.77 % at 0.5, 1 and 2 ms; asserted with a margin of about 20 %
  struct Case {
    std::int64_t dt_ns;
    int every;
    double bound;
  };
  for (const Case& c : {Case{500'000, 4, 0.0020}, Case{1'000'000, 2, 0.0045}, Case{2'000'000, 1, 0.0090}}) {
    // WHEN it is run at 0.5, 1 and 2 ms
    const Trace t = RunManoeuvre(m, 5.0, c.dt_ns, c.every);
    ASSERT_EQ(t.Fy.size(), ref.Fy.size());
    // THEN F_x, F_y and M_z agree with the 0.1 ms run within the documented RMS of the peak
    const double ex = RmsOfPeak(t.Fx, ref.Fx), ey = RmsOfPeak(t.Fy, ref.Fy), ez = RmsOfPeak(t.Mz, ref.Mz);
    const double worst = std::max({ex, ey, ez});
    EXPECT_LE(worst, c.bound) << "dt " << c.dt_ns << " ns";
    RecordProperty("rms_of_peak_dt" + std::to_string(c.dt_ns), std::to_string(worst));
    std::printf("dt %lld ns: RMS/peak Fx %.3e Fy %.3e Mz %.3e (bound %.2e)\n", static_cast<long long>(c.dt_ns),
                ex, ey, ez, c.bound);
  }
}

// ---- 5. Reverse ------------------------------------------------------------------------------

TEST(Reverse, RunningBackwardsMirrorsTheForces) {
  // GIVEN the same driving slip, slip angle and camber forward and backward
  const Model m = HartyCar();
  for (const double kappa : {-0.2, -0.05, 0.04, 0.15}) {
    for (const double alpha : {-0.08, 0.0, 0.03}) {
      Tire fwd = MakeTire(m), rev = MakeTire(m);
      const WheelInput in_f = RollingInput(m, {15, kappa, alpha, 0.02, 4000});
      // mirrored motion: V_x and V_sx reversed, so the ISO slip -V_sx/|V_x| changes sign
      const WheelInput in_r = RollingInput(m, {-15, -kappa, alpha, 0.02, 4000});
      StepRecord f, r;
      for (int i = 0; i < 1000; ++i) { EXPECT_EQ(fwd.Step(in_f, f, f), StepStatus::kAccepted); EXPECT_EQ(rev.Step(in_r, r, r), StepStatus::kAccepted); }
      // THEN (Harty's definition, harty.md §1.3): F_x and M_y flip with the running direction,
      // F_y, M_x and M_z stay; the deflections mirror the same way
      EXPECT_NEAR(r.contact.Fx_N, -f.contact.Fx_N, 1e-9 * std::max(1.0, std::abs(f.contact.Fx_N)));
      EXPECT_NEAR(r.contact.My_Nm, -f.contact.My_Nm, 1e-9);
      EXPECT_NEAR(r.contact.Fy_N, f.contact.Fy_N, 1e-9 * std::max(1.0, std::abs(f.contact.Fy_N)));
      EXPECT_NEAR(r.contact.Mx_Nm, f.contact.Mx_Nm, 1e-9);
      EXPECT_NEAR(r.kappa, -f.kappa, 1e-12);  // ISO kappa = -V_sx/|V_x| flips with V_sx
      EXPECT_NEAR(r.alpha_t_rad, f.alpha_t_rad, 1e-12);
      // physics: a braking wheel (kappa < 0 in the running direction) opposes the motion
      if (kappa < 0) {
        EXPECT_LT(f.contact.Fx_N * 15, 0);
        EXPECT_LT(r.contact.Fx_N * -15, 0);
      }
    }
  }
}

// ---- 6. Airborne (tyre level) ----------------------------------------------------------------

TEST(Airborne, LiftOffGivesZeroWrenchAndResetsTheDeflections) {
  // GIVEN a cornering tyre with built-up deflection
  const Model m = HartyCar();
  Tire tire = MakeTire(m);
  WheelInput in = RollingInput(m, {20, 0.05, 0.05, 0, 4000});
  StepRecord o;
  for (int i = 0; i < 200; ++i) EXPECT_EQ(tire.Step(in, o, o), StepStatus::kAccepted);
  ASSERT_GT(std::abs(tire.state().defl.v_m), 1e-3);
  // WHEN the wheel leaves the road
  in.carrier.centre_pos_E_m.z() = Geometry(m).R0_m + 0.01;
  EXPECT_EQ(tire.Step(in, o, o), StepStatus::kAccepted);
  // THEN all forces are exactly zero, flagged, the deflections are reset
  EXPECT_TRUE(o.health.Has(Health::kAirborne));
  EXPECT_EQ(o.contact.Fx_N, 0.0);
  EXPECT_EQ(o.contact.Fy_N, 0.0);
  EXPECT_EQ(o.contact.Fz_N, 0.0);
  EXPECT_EQ(o.contact.Mz_Nm, 0.0);
  EXPECT_EQ(o.centre.F_E_N.norm(), 0.0);
  EXPECT_EQ(o.centre.M_E_Nm.norm(), 0.0);
  EXPECT_EQ(tire.state().defl.u_m, 0.0);
  EXPECT_EQ(tire.state().defl.v_m, 0.0);
  EXPECT_EQ(tire.state().in_contact, 0u);
  EXPECT_LT(o.rho_m, 0);
}

TEST(Airborne, ContinuousTouchdownLimitsTheDampingPart) {
  // GIVEN a heavily damped variant of the car tyre touching down at 2 m/s
  Model m = HartyCar();
  m.harty.Cz_Nspm = 5000;
  for (const bool continuous : {true, false}) {
    TireConfig cfg;
    cfg.continuous_touchdown = continuous;
    Tire tire = MakeTire(m, cfg);
    WheelInput in = RollingInput(m, {10, 0, 0, 0, 0});
    in.carrier.centre_vel_E_mps.z() = -2;
    in.carrier.centre_pos_E_m.z() = m.harty.R0_m - 0.0005;  // 0.5 mm into the road
    ASSERT_EQ(tire.Step(in), StepStatus::kAccepted);
    const StepOutput& o = tire.output();
    const double spring_N = m.harty.Kz_Npm * 0.0005;  // 105 N
    // THEN with the option the load is at most twice the spring part; without it the damper
    // adds C_z * 2 m/s = 10 kN at once
    if (continuous) EXPECT_LE(o.contact.Fz_N, 2 * spring_N * (1 + 1e-12));
    else EXPECT_NEAR(o.contact.Fz_N, spring_N + 10000, 1e-6);
  }
}

// ---- 8. Bad input ----------------------------------------------------------------------------

// A reference run of 300 steps of a manoeuvre; the bad run replaces step 150 by a bad sample.
WheelInput ManoeuvreInput(const Model& m, int i) {
  const double t = i * 1e-3;
  return RollingInput(m, {20, 0.05 * std::sin(7 * t), 0.06 * std::sin(5 * t), 0.01, 4000});
}

using Poison = void (*)(WheelInput&, double);
struct Field {
  const char* name;
  Poison set;
};

const Field kFields[] = {
    {"centre.x", [](WheelInput& w, double v) { w.carrier.centre_pos_E_m.x() = v; }},
    {"centre.z", [](WheelInput& w, double v) { w.carrier.centre_pos_E_m.z() = v; }},
    {"vel.x", [](WheelInput& w, double v) { w.carrier.centre_vel_E_mps.x() = v; }},
    {"vel.y", [](WheelInput& w, double v) { w.carrier.centre_vel_E_mps.y() = v; }},
    {"vel.z", [](WheelInput& w, double v) { w.carrier.centre_vel_E_mps.z() = v; }},
    {"R_EC(1,1)", [](WheelInput& w, double v) { w.carrier.R_EC(1, 1) = v; }},
    {"R_EC(0,1)", [](WheelInput& w, double v) { w.carrier.R_EC(0, 1) = v; }},
    {"R_EC(2,1)", [](WheelInput& w, double v) { w.carrier.R_EC(2, 1) = v; }},
    {"angvel.z", [](WheelInput& w, double v) { w.carrier.carrier_angvel_E_radps.z() = v; }},
    {"omega", [](WheelInput& w, double v) { w.omega_radps = v; }},
    {"p_pa", [](WheelInput& w, double v) { w.p_pa = v; }},
    {"road.normal.z", [](WheelInput& w, double v) { w.road_given = true; w.road.normal_E.z() = v; }},
    {"road.point.z", [](WheelInput& w, double v) { w.road_given = true; w.road.point_E_m.z() = v; }},
    {"road.velocity.x", [](WheelInput& w, double v) { w.road_given = true; w.road.velocity_E_mps.x() = v; }},
    {"road.mu", [](WheelInput& w, double v) { w.road_given = true; w.road.mu_scale = v; }},
};

TEST(BadInput, EveryWheelFieldNonFiniteOrAbsurdLeavesTheStateUntouched) {
  const Model m = HartyCar();
  const double nan = std::nan(""), inf = HUGE_VAL;
  // GIVEN the reference run
  Tire ref = MakeTire(m);
  std::vector<StepOutput> ref_out(300);
  std::vector<TireState> ref_state(300);
  for (std::size_t i = 0; i < 300; ++i) {
    EXPECT_EQ(ref.Step(ManoeuvreInput(m, static_cast<int>(i)), ref_out[i]), StepStatus::kAccepted);
    ref_state[i] = ref.state();
  }
  for (const Field& f : kFields) {
    for (const double bad : {nan, inf, -inf, 1e30, -1e30}) {
      // WHEN step 150 carries the bad value in one field (and is then sent again, good)
      Tire t = MakeTire(m);
      StepRecord o;
      for (int i = 0; i < 150; ++i) EXPECT_EQ(t.Step(ManoeuvreInput(m, i), o, o), StepStatus::kAccepted);
      WheelInput w = ManoeuvreInput(m, 150);
      f.set(w, bad);
      const std::string what = std::string(f.name) + " = " + std::to_string(bad);
      EXPECT_EQ(t.Step(w, o, o), StepStatus::kRejectedHeld) << what;
      // THEN the output is finite, flagged rejected (and non-finite for NaN/Inf, never
      // "clamped": nothing was used), holds the last good wrench, the state is unchanged
      EXPECT_TRUE(OutputFinite(o)) << what;
      EXPECT_TRUE(o.health.Has(Health::kRejected)) << what;
      EXPECT_EQ(o.health.Has(Health::kNonFiniteInput), !std::isfinite(bad)) << what;
      EXPECT_FALSE(o.health.Has(Health::kInputClamped)) << what;
      EXPECT_EQ(o.contact.Fy_N, ref_out[149].contact.Fy_N) << what;
      EXPECT_TRUE(BitEqual(t.state(), ref_state[149])) << what;
      // and the run continues bit-identical to the one that never saw the bad sample
      for (int i = 150; i < 300; ++i) EXPECT_EQ(t.Step(ManoeuvreInput(m, i), o, o), StepStatus::kAccepted);
      EXPECT_TRUE(BitEqual(t.state(), ref_state[299])) << what;
      EXPECT_TRUE(BitEqual(o.contact.Fx_N, ref_out[299].contact.Fx_N)) << what;
      EXPECT_TRUE(BitEqual(o.contact.Mz_Nm, ref_out[299].contact.Mz_Nm)) << what;
    }
  }
}

using SlipPoison = void (*)(SlipLevelInput&, double);
struct SlipField {
  const char* name;
  SlipPoison set;
};
const SlipField kSlipFields[] = {
    {"Fz", [](SlipLevelInput& s, double v) { s.Fz_N = v; }},
    {"pen", [](SlipLevelInput& s, double v) { s.use_penetration = true; s.pen_m = v; }},
    {"pen_rate", [](SlipLevelInput& s, double v) { s.use_penetration = true; s.pen_m = 0.02; s.pen_rate_mps = v; }},
    {"kappa", [](SlipLevelInput& s, double v) { s.kappa = v; }},
    {"alpha", [](SlipLevelInput& s, double v) { s.alpha_rad = v; }},
    {"gamma", [](SlipLevelInput& s, double v) { s.gamma_rad = v; }},
    {"phit", [](SlipLevelInput& s, double v) { s.phit_1pm = v; }},
    {"vx", [](SlipLevelInput& s, double v) { s.vx_mps = v; }},
    {"omega", [](SlipLevelInput& s, double v) { s.omega_radps = v; }},
    {"p", [](SlipLevelInput& s, double v) { s.p_pa = v; }},
    {"mu", [](SlipLevelInput& s, double v) { s.mu_road = v; }},
    {"vsx", [](SlipLevelInput& s, double v) { s.slip_velocity_given = true; s.vsx_mps = v; }},
    {"vsy", [](SlipLevelInput& s, double v) { s.slip_velocity_given = true; s.vsy_mps = v; }},
};

SlipLevelInput SlipManoeuvre(int i) {
  SlipLevelInput s;
  const double t = i * 1e-3;
  s.Fz_N = 4000 + 500 * std::sin(3 * t);
  s.kappa = 0.05 * std::sin(7 * t);
  s.alpha_rad = 0.06 * std::sin(5 * t);
  s.vx_mps = 20;
  s.omega_radps = 20 * (1 + s.kappa) / 0.294;
  return s;
}

TEST(BadInput, EverySlipLevelFieldNonFiniteOrAbsurdLeavesTheStateUntouched) {
  const Model m = HartyCar();
  const double nan = std::nan(""), inf = HUGE_VAL;
  Tire ref = MakeTire(m);
  StepRecord ro;
  for (int i = 0; i < 300; ++i) EXPECT_EQ(ref.StepSlip(SlipManoeuvre(i), ro, ro), StepStatus::kAccepted);
  for (const SlipField& f : kSlipFields) {
    for (const double bad : {nan, inf, -inf, 1e30, -1e30}) {
      Tire t = MakeTire(m);
      StepRecord o;
      for (int i = 0; i < 150; ++i) EXPECT_EQ(t.StepSlip(SlipManoeuvre(i), o, o), StepStatus::kAccepted);
      const TireState before = t.state();
      const double Fy_before = o.contact.Fy_N;
      SlipLevelInput s = SlipManoeuvre(150);
      f.set(s, bad);
      const std::string what = std::string(f.name) + " = " + std::to_string(bad);
      EXPECT_EQ(t.StepSlip(s, o, o), StepStatus::kRejectedHeld) << what;
      EXPECT_TRUE(OutputFinite(o)) << what;
      EXPECT_TRUE(o.health.Has(Health::kRejected)) << what;
      EXPECT_EQ(o.health.Has(Health::kNonFiniteInput), !std::isfinite(bad)) << what;
      EXPECT_FALSE(o.health.Has(Health::kInputClamped)) << what;
      EXPECT_EQ(o.contact.Fy_N, Fy_before) << what;
      EXPECT_TRUE(BitEqual(t.state(), before)) << what;
      for (int i = 150; i < 300; ++i) EXPECT_EQ(t.StepSlip(SlipManoeuvre(i), o, o), StepStatus::kAccepted);
      EXPECT_TRUE(BitEqual(t.state(), ref.state())) << what;
      EXPECT_TRUE(BitEqual(o.contact.Fy_N, ro.contact.Fy_N)) << what;
    }
  }
}

TEST(BadInput, ALoadAboveItsBoundIsClampedAndUsedNotRejected) {
  // GIVEN a slip_limits load bound of 3 kN and a penetration that gives about 4 kN
  const Model m = HartyCar();
  TireConfig cfg;
  cfg.slip_limits.Fz_max_N = 3000;
  Tire t = MakeTire(m, cfg);
  Tire ts = MakeTire(m, cfg);
  SlipLevelInput sl = SlipManoeuvre(0);
  sl.Fz_N = 0;  // unused with a penetration (it is checked against the bound all the same)
  sl.use_penetration = true;
  sl.pen_m = 4000 / m.harty.Kz_Npm;
  StepRecord o, os;
  // WHEN it steps at both levels
  EXPECT_EQ(t.Step(RollingInput(m, {20, 0.02, 0.01, 0, 4000}), o, o), StepStatus::kAccepted);
  EXPECT_EQ(ts.StepSlip(sl, os, os), StepStatus::kAccepted);
  // THEN the load is the bound, flagged clamped (and not rejected), and the state advanced
  for (const StepOutput* out : {&o, &os}) {
    EXPECT_EQ(out->contact.Fz_N, 3000.0);
    EXPECT_TRUE(out->health.Has(Health::kInputClamped));
    EXPECT_FALSE(out->health.Has(Health::kRejected));
  }
  EXPECT_EQ(t.state().tick, 1);
  EXPECT_EQ(ts.state().tick, 1);
}

TEST(BadInput, ExtremeButValidInputsGiveFiniteOutput) {
  // GIVEN finite inputs at the edges of the valid range (standstill, reverse spin, deep
  // penetration, large camber, the friction scale 0)
  const Model m = HartyCar();
  Tire t = MakeTire(m);
  StepRecord o;
  for (const double vx : {0.0, 1e-9, -1e-9, 0.3, -50.0, 999.0}) {
    for (const double omega : {0.0, -500.0, 9000.0}) {
      for (const double z : {0.0, 0.1, 0.31, 0.5}) {
        for (const double g : {0.0, 0.7, 1.5}) {
          WheelInput w;
          w.carrier.R_EC = CarrierRotation(g);
          w.carrier.centre_pos_E_m = Vec3(0, 0, z);
          w.carrier.centre_vel_E_mps = Vec3(vx, 3, -1);
          w.omega_radps = omega;
          EXPECT_EQ(t.Step(w, o, o), StepStatus::kAccepted);
          EXPECT_TRUE(OutputFinite(o)) << vx << " " << omega << " " << z << " " << g;
          EXPECT_GE(o.contact.Fz_N, 0.0);
        }
      }
    }
  }
}

// ---- 9. Real time ----------------------------------------------------------------------------

TEST(RealTime, StepDoesNotAllocate) {
  // GIVEN every shipped tyre (all seven laws), with bad, airborne and slip-level samples mixed in
  const std::vector<std::string> files = ShippedTyreFiles();
  ASSERT_GE(files.size(), 8u);
  for (const std::string& f : files) {
    const auto tyre = LoadTyreFile(f);
    ASSERT_EQ(tyre->status, Status::kOk) << f;
    const Model m = tyre->model;
    Tire t = MakeTire(m);
    Corner c;
    ASSERT_EQ(c.Configure(m, TireConfig{}, CornerParams{}, Dt{}), Status::kOk) << f;
    std::vector<WheelInput> inputs;
    for (int i = 0; i < 2000; ++i) inputs.push_back(ManoeuvreInput(m, i));
    inputs[500].omega_radps = std::nan("");
    inputs[600].carrier.centre_pos_E_m.z() = 1;  // airborne
    StepRecord o;
    CornerInput ci;
    // WHEN Tire::Step, Tire::StepSlip and Corner::Step run under the guard
    const AllocGuard guard;
    int rejected = 0;
    for (const WheelInput& w : inputs) {
      rejected += t.Step(w, o, o) == StepStatus::kRejectedHeld ? 1 : 0;
      EXPECT_EQ(t.StepSlip(SlipManoeuvre(3), o, o), StepStatus::kAccepted) << f;
      ci.wheel = w;
      ci.brake_torque_Nm = 100;
      rejected += c.Step(ci) == StepStatus::kRejectedHeld ? 1 : 0;
    }
    // THEN no heap call of any kind, and Eigen's check never fired
    EXPECT_EQ(guard.allocations(), 0) << f;
    EXPECT_EQ(guard.calls(HeapCall::kEigenNoMallocCheck), 0) << f;
    EXPECT_EQ(rejected, 1) << f;  // the NaN spin rate at the tyre (the corner steps with its own spin)
  }
}

TEST(RealTime, StateIsTriviallyCopyableAndRestoreReplaysBitForBit) {
  static_assert(std::is_trivially_copyable_v<TireState>);
  static_assert(std::is_trivially_copyable_v<CornerState>);
  const Model m = HartyCar();
  Tire t = MakeTire(m);
  StepRecord o;
  for (int i = 0; i < 100; ++i) EXPECT_EQ(t.Step(ManoeuvreInput(m, i), o, o), StepStatus::kAccepted);
  const TireState snap = t.state();
  std::vector<double> first;
  for (int i = 100; i < 200; ++i) {
    EXPECT_EQ(t.Step(ManoeuvreInput(m, i)), StepStatus::kAccepted);
    first.push_back(t.output().contact.Fy_N);
  }
  t.Restore(snap);
  for (int i = 100; i < 200; ++i) {
    EXPECT_EQ(t.Step(ManoeuvreInput(m, i)), StepStatus::kAccepted);
    EXPECT_TRUE(BitEqual(t.output().contact.Fy_N, first[static_cast<std::size_t>(i - 100)]));
  }
  // time is tick * dt
  EXPECT_EQ(t.state().tick, 200);
  EXPECT_DOUBLE_EQ(t.time_s(), 0.2);
}

TEST(Configure, RejectsBadArguments) {
  const Model m = HartyCar();
  Tire t;
  EXPECT_EQ(t.Configure(m, TireConfig{}, Dt{0}), Status::kInvalidArgument);
  EXPECT_EQ(t.Configure(Model{}, TireConfig{}, Dt{}), Status::kUnsupported);
  TireConfig bad;
  bad.v_eps_mps = 0;
  EXPECT_EQ(t.Configure(m, bad, Dt{}), Status::kInvalidArgument);
  bad = TireConfig{};
  bad.lowspeed_zeta = std::nan("");
  EXPECT_EQ(t.Configure(m, bad, Dt{}), Status::kInvalidArgument);
  bad = TireConfig{};
  bad.shape = ContactShape::kToroidal;
  bad.crown_radius_m = 1.0;  // larger than R0
  EXPECT_EQ(t.Configure(m, bad, Dt{}), Status::kInvalidParameter);
  EXPECT_FALSE(t.configured());
  // an unconfigured tyre says so: zero outputs, no health bit (it is not airborne)
  StepRecord o;
  o.contact.Fz_N = 123;
  EXPECT_EQ(t.Step(RollingInput(m, {20, 0.05, 0, 0, 4000}), o, o), StepStatus::kUnconfigured);
  EXPECT_EQ(o.contact.Fz_N, 0.0);
  EXPECT_EQ(o.health.bits, 0u);
  SlipLevelInput sl;
  sl.Fz_N = 4000;
  sl.vx_mps = 20;
  EXPECT_EQ(t.StepSlip(sl, o, o), StepStatus::kUnconfigured);
  EXPECT_EQ(o.health.bits, 0u);
  EXPECT_EQ(t.state().tick, 0);
  bad.crown_radius_m = 0;  // default: width / 2
  EXPECT_EQ(t.Configure(m, bad, Dt{}), Status::kOk);
  EXPECT_NEAR(t.geometry().crown_radius_m, m.harty.width_m / 2, 1e-15);
}

TEST(Configure, RejectsLimitsThatAreNotFinitePositiveAndOrdered) {
  const Model m = HartyCar();
  // every slip_limits and wheel_limits bound: 0, negative, NaN and +Inf are refused
  using WheelBound = Real WheelInputLimits::*;
  const WheelBound wheel_bounds[] = {&WheelInputLimits::pos_max_m,       &WheelInputLimits::vel_max_mps,
                                     &WheelInputLimits::angvel_max_radps, &WheelInputLimits::omega_max_radps,
                                     &WheelInputLimits::spin_axis_tol,   &WheelInputLimits::p_max_pa,
                                     &WheelInputLimits::mu_max};
  const Real bad_values[] = {0, -1, std::numeric_limits<Real>::quiet_NaN(), std::numeric_limits<Real>::infinity()};
  for (const Real v : bad_values) {
    for (const SlipBound b : kSlipBounds) {
      TireConfig cfg;
      cfg.slip_limits.*b = v;
      Tire t;
      EXPECT_EQ(t.Configure(m, cfg, Dt{}), Status::kInvalidArgument) << v;
      EXPECT_FALSE(t.configured());
    }
    for (const WheelBound b : wheel_bounds) {
      TireConfig cfg;
      cfg.wheel_limits.*b = v;
      Tire t;
      EXPECT_EQ(t.Configure(m, cfg, Dt{}), Status::kInvalidArgument) << v;
    }
  }
  // out of order: |alpha| bound above pi/2, |gamma| bound above pi, spin-axis tolerance >= 1
  TireConfig cfg;
  cfg.slip_limits.alpha_max_rad = Real(1.6);
  Tire t;
  EXPECT_EQ(t.Configure(m, cfg, Dt{}), Status::kInvalidArgument);
  cfg = TireConfig{};
  cfg.slip_limits.gamma_max_rad = Real(3.2);
  EXPECT_EQ(t.Configure(m, cfg, Dt{}), Status::kInvalidArgument);
  cfg = TireConfig{};
  cfg.wheel_limits.spin_axis_tol = Real(1);
  EXPECT_EQ(t.Configure(m, cfg, Dt{}), Status::kInvalidArgument);
  // tighter, positive, ordered bounds are accepted
  cfg = TireConfig{};
  cfg.slip_limits.kappa_max = Real(2);
  cfg.slip_limits.alpha_max_rad = Real(1);
  cfg.wheel_limits.vel_max_mps = Real(100);
  EXPECT_EQ(t.Configure(m, cfg, Dt{}), Status::kOk);
}

TEST(SlipLevel, AgreesWithTheWheelLevelInSteadyState) {
  // GIVEN the same rolling state at both levels
  const Model m = HartyCar();
  Tire a = MakeTire(m), b = MakeTire(m);
  const Rolling r{20, 0.04, 0.05, 0.02, 4000};
  const WheelInput w = RollingInput(m, r);
  SlipLevelInput s;
  s.Fz_N = 4000;
  s.kappa = r.kappa;
  s.alpha_rad = r.alpha_rad;
  s.gamma_rad = r.gamma_rad;
  s.vx_mps = r.V_mps * std::cos(r.alpha_rad);
  s.omega_radps = w.omega_radps;
  StepRecord oa, ob;
  for (int i = 0; i < 1000; ++i) { EXPECT_EQ(a.Step(w, oa, oa), StepStatus::kAccepted); EXPECT_EQ(b.StepSlip(s, ob, ob), StepStatus::kAccepted); }
  EXPECT_NEAR(ob.contact.Fy_N, oa.contact.Fy_N, 1e-8 * std::abs(oa.contact.Fy_N));
  EXPECT_NEAR(ob.contact.Fx_N, oa.contact.Fx_N, 1e-8 * std::abs(oa.contact.Fx_N));
}

// ---- dF_x/domega only when asked (kDiagSpinLinearisation) ------------------------------------

TEST(SpinLinearisation, OnlyWhenAskedAndTheForcesDoNotDependOnIt) {
  // GIVEN the Harty car tyre rolling at 20 m/s with a mild driving slip, once with every
  // diagnostic group and once with all but kDiagSpinLinearisation
  const Model m = HartyCar();
  Tire a = MakeTireWith(m, kDiagAll);
  Tire b = MakeTireWith(m, kDiagAll & ~std::uint32_t{kDiagSpinLinearisation});
  const WheelInput in = RollingInput(m, Rolling{20, 0.02, 0.01, 0.0, 4000});
  StepRecord oa, ob;
  for (int i = 0; i < 500; ++i) {
    EXPECT_EQ(a.Step(in, oa, oa), StepStatus::kAccepted);
    EXPECT_EQ(b.Step(in, ob, ob), StepStatus::kAccepted);
  }
  // THEN the forces, moments and states are bit-identical; only the linearised tyre reports
  // dF_x/domega
  EXPECT_TRUE(BitEqual(oa.contact.Fx_N, ob.contact.Fx_N));
  EXPECT_TRUE(BitEqual(oa.contact.Fy_N, ob.contact.Fy_N));
  EXPECT_TRUE(BitEqual(oa.contact.Mz_Nm, ob.contact.Mz_Nm));
  EXPECT_TRUE(BitEqual(a.state(), b.state()));
  EXPECT_EQ(ob.dFx_domega_Nsprad, 0.0);
  EXPECT_GT(oa.dFx_domega_Nsprad, 0.0);

  // AND it is the larger of the local slope (a central difference of two steps from the same
  // state with omega +- h) and the secant |F_x| (dkappa/domega) / |kappa|, dkappa/domega = R_e/|V_x|
  const TireState s0 = a.state();
  EXPECT_EQ(a.Step(in, oa, oa), StepStatus::kAccepted);
  const double h = 1e-3;
  WheelInput up = in, down = in;
  up.omega_radps += h;
  down.omega_radps -= h;
  StepRecord ou, od;
  a.Restore(s0);
  EXPECT_EQ(a.Step(up, ou, ou), StepStatus::kAccepted);
  a.Restore(s0);
  EXPECT_EQ(a.Step(down, od, od), StepStatus::kAccepted);
  const double slope = (ou.contact.Fx_N - od.contact.Fx_N) / (2 * h);
  const double secant = std::abs(oa.contact.Fx_N) * (oa.Re_m / std::abs(oa.vx_mps)) /
                        std::max(std::abs(oa.kappa), 1e-3);
  EXPECT_NEAR(oa.dFx_domega_Nsprad, std::max(slope, secant), 1e-4 * std::max(slope, secant));
}

// ---- the law's extras only when asked (kDiagLawExtras) ---------------------------------------

// Every StepOutput field, bit for bit.
bool SameStep(const StepOutput& a, const StepOutput& b) {
  const ContactWrench &x = a.contact, &y = b.contact;
  bool eq = BitEqual(x.Fx_N, y.Fx_N) && BitEqual(x.Fy_N, y.Fy_N) && BitEqual(x.Fz_N, y.Fz_N) &&
            BitEqual(x.Mx_Nm, y.Mx_Nm) && BitEqual(x.My_Nm, y.My_Nm) && BitEqual(x.Mz_Nm, y.Mz_Nm) &&
            a.health.bits == b.health.bits && a.status == b.status && BitEqual(a.Re_m, b.Re_m) &&
            BitEqual(a.Rl_m, b.Rl_m);
  for (int i = 0; i < 3; ++i)
    eq = eq && BitEqual(a.centre.F_E_N[i], b.centre.F_E_N[i]) && BitEqual(a.centre.M_E_Nm[i], b.centre.M_E_Nm[i]);
  return eq;
}

// Every StepOutput field and every diagnostic except the law's extras, bit for bit.
bool SameStepBesidesExtras(const StepRecord& a, const StepRecord& b) {
  bool eq = SameStep(a, b);
  for (int i = 0; i < 3; ++i) {
    eq = eq && BitEqual(a.P_E_m[i], b.P_E_m[i]);
    for (int j = 0; j < 3; ++j) eq = eq && BitEqual(a.R_EW(i, j), b.R_EW(i, j));
  }
  for (const auto& [u, v] :
       {std::pair{a.rho_m, b.rho_m}, std::pair{a.rho_dot_mps, b.rho_dot_mps},
        std::pair{a.gamma_rad, b.gamma_rad}, std::pair{a.vx_mps, b.vx_mps},
        std::pair{a.vy_mps, b.vy_mps}, std::pair{a.vsx_mps, b.vsx_mps}, std::pair{a.vsy_mps, b.vsy_mps},
        std::pair{a.kappa, b.kappa}, std::pair{a.alpha_rad, b.alpha_rad}, std::pair{a.phit_1pm, b.phit_1pm},
        std::pair{a.kappa_t, b.kappa_t}, std::pair{a.alpha_t_rad, b.alpha_t_rad},
        std::pair{a.low_speed_weight, b.low_speed_weight}, std::pair{a.k_low_Nspm, b.k_low_Nspm},
        std::pair{a.dFx_domega_Nsprad, b.dFx_domega_Nsprad}})
    eq = eq && BitEqual(u, v);
  return eq;
}

TEST(LawExtras, OnlyWhenAskedAndTheStepDoesNotDependOnThem) {
  // GIVEN the Harty car tyre over rolling states with slip, camber and a low-speed one, once
  // with every diagnostic group and once with all but kDiagLawExtras
  const Model m = HartyCar();
  Tire a = MakeTireWith(m, kDiagAll);
  Tire b = MakeTireWith(m, kDiagAll & ~std::uint32_t{kDiagLawExtras});
  EXPECT_EQ(TireConfig{}.diagnostics, 0u);
  for (const Rolling& r : {Rolling{20, 0.02, 0.01, 0.0, 4000}, Rolling{15, -0.3, 0.2, 0.04, 6000},
                           Rolling{-8, 0.05, -0.05, -0.02, 3000}, Rolling{0.3, 0.0, 0.02, 0.0, 4000}}) {
    const WheelInput in = RollingInput(m, r);
    StepRecord oa, ob;
    for (int i = 0; i < 300; ++i) {
      EXPECT_EQ(a.Step(in, oa, oa), StepStatus::kAccepted);
      EXPECT_EQ(b.Step(in, ob, ob), StepStatus::kAccepted);
      // THEN every output but the extras and the state are bit-identical at every step
      ASSERT_TRUE(SameStepBesidesExtras(oa, ob)) << "V " << r.V_mps << " step " << i;
      ASSERT_TRUE(BitEqual(a.state(), b.state())) << "V " << r.V_mps << " step " << i;
    }
    // AND without kDiagLawExtras the extras are not written (they stay as constructed); with it
    // Harty reports its friction, contact length and the zero-slip properties the runtime uses
    const ModelExtras& xa = oa.extras;
    const ModelExtras& xb = ob.extras;
    EXPECT_GT(xa.Rl_m, 0.0);
    EXPECT_GT(ob.Rl_m, 0.0);
    for (const double zero : {xb.Re_m, xb.Rl_m, xb.rho_m, xb.contact_length_m, xb.contact_width_m, xb.trail_m, xb.mu_x,
                              xb.mu_y, xb.Cz_Npm, xb.Kxk_N, xb.Kya_Nprad, xb.sigma_x_m, xb.sigma_y_m,
                              xb.kappa_sat, xb.alpha_sat_rad})
      EXPECT_EQ(zero, 0.0) << "V " << r.V_mps;
    EXPECT_GT(xa.mu_x, 0.0);
    EXPECT_GT(xa.mu_y, 0.0);
    EXPECT_GT(xa.contact_length_m, 0.0);
    EXPECT_EQ(xa.Cz_Npm, m.harty.Kz_Npm);
    EXPECT_EQ(xa.sigma_x_m, m.harty.sigma_m);
    const RuntimeProperties zp = ZeroSlipProperties(m, oa.contact.Fz_N, oa.gamma_rad, oa.vx_mps,
                                                    in.omega_radps, in.p_pa, Real(1));
    EXPECT_TRUE(BitEqual(xa.Kxk_N, zp.Kxk_N)) << xa.Kxk_N << " vs " << zp.Kxk_N;
    EXPECT_TRUE(BitEqual(xa.Kya_Nprad, zp.Kya_Nprad)) << xa.Kya_Nprad << " vs " << zp.Kya_Nprad;
  }
}

TEST(LawExtras, SlipLevelLoadedRadiusComesFromTheLawEitherWay) {
  // GIVEN the Harty car tyre at slip level, with and without kDiagLawExtras
  const Model m = HartyCar();
  Tire a = MakeTireWith(m, kDiagAll);
  Tire b = MakeTireWith(m, kDiagAll & ~std::uint32_t{kDiagLawExtras});
  SlipLevelInput s;
  s.Fz_N = 4000;
  s.kappa = 0.05;
  s.alpha_rad = 0.03;
  s.vx_mps = 20;
  s.omega_radps = 20 * 1.05 / 0.3;
  StepRecord oa, ob;
  for (int i = 0; i < 100; ++i) { EXPECT_EQ(a.StepSlip(s, oa, oa), StepStatus::kAccepted); EXPECT_EQ(b.StepSlip(s, ob, ob), StepStatus::kAccepted); }
  // THEN the outputs are bit-identical and R_l (from the law's extras) is there in both
  EXPECT_TRUE(SameStepBesidesExtras(oa, ob));
  EXPECT_GT(ob.Rl_m, 0.0);
  EXPECT_EQ(ob.extras.mu_x, 0.0);
  EXPECT_GT(oa.extras.mu_x, 0.0);
}

// ---- the lean step: diagnostics are computed only when asked and change nothing ---------------

TEST(Diagnostics, OffOrOnTheStepOutputAndTheStateAreBitIdentical) {
  // GIVEN the Harty car tyre on the manoeuvre (with its two bad samples' neighbourhood: wheel
  // level), once without diagnostics (the default) and once with every group
  const Model m = HartyCar();
  Tire off = MakeTireWith(m, 0);
  Tire on = MakeTireWith(m, kDiagAll);
  StepOutput o_off;
  StepRecord o_on;
  for (int i = 0; i < 400; ++i) {
    const WheelInput in = ManoeuvreInput(m, i);
    const StepStatus s_off = off.Step(in, o_off);
    // WHEN both step the same input
    EXPECT_EQ(on.Step(in, o_on, o_on), s_off);
    // THEN the output (status included) and the state are the same bits
    ASSERT_TRUE(SameStep(o_off, o_on)) << "step " << i;
    ASSERT_TRUE(BitEqual(off.state(), on.state())) << "step " << i;
    EXPECT_EQ(o_off.status, s_off);
  }
  // AND the tyre without diagnostics never wrote its own (they are as constructed)
  const StepDiagnostics untouched{};
  EXPECT_EQ(off.diagnostics().kappa, untouched.kappa);
  EXPECT_EQ(off.diagnostics().rho_m, untouched.rho_m);
  EXPECT_EQ(off.diagnostics().extras.Rl_m, untouched.extras.Rl_m);
  EXPECT_GT(o_on.rho_m, 0.0);
  EXPECT_NE(o_on.kappa, 0.0);
}

TEST(Diagnostics, EachGroupWritesItsFieldsAlone) {
  // GIVEN the Harty car tyre rolling with slip, one tyre per diagnostic group
  const Model m = HartyCar();
  const WheelInput in = RollingInput(m, Rolling{20, 0.02, 0.01, 0.0, 4000});
  for (const Diagnostics g : {kDiagContact, kDiagSlips, kDiagLawExtras, kDiagSpinLinearisation}) {
    Tire t = MakeTireWith(m, g);
    StepRecord o;
    // WHEN it steps
    for (int i = 0; i < 50; ++i) ASSERT_EQ(t.Step(in, o, o), StepStatus::kAccepted);
    // THEN the group's fields are written and the other groups' are as constructed
    EXPECT_EQ(o.rho_m > 0, g == kDiagContact) << g;
    EXPECT_EQ(o.kappa > 0, g == kDiagSlips) << g;
    EXPECT_EQ(o.extras.mu_x > 0, g == kDiagLawExtras) << g;
    EXPECT_EQ(o.dFx_domega_Nsprad > 0, g == kDiagSpinLinearisation) << g;
  }
  // AND the step's result is at most 128 bytes (issue 28)
  EXPECT_LE(sizeof(StepOutput), 128u);
}

// ---- what of R_EC the step reads (tire.h WheelInput) -----------------------------------------

TEST(CarrierRotation, OnlyTheSpinAxisColumnIsReadTheOtherColumnsCannotChangeTheStep) {
  // GIVEN a reference run of the manoeuvre with proper rotations
  const Model m = HartyCar();
  const double nan = std::nan(""), inf = HUGE_VAL;
  Tire ref = MakeTire(m);
  std::vector<StepRecord> ref_out(200);
  for (int i = 0; i < 200; ++i) {
    StepRecord& r = ref_out[static_cast<std::size_t>(i)];
    EXPECT_EQ(ref.Step(ManoeuvreInput(m, i), r, r), StepStatus::kAccepted);
  }
  for (const double bad : {nan, inf, -inf, 1e30, 0.0, 0.5}) {
    // WHEN every step carries x_C and z_C (columns 0 and 2) replaced by garbage: non-finite,
    // absurd, zero, or finite but not orthogonal to y_C
    Tire t = MakeTire(m);
    StepRecord o;
    for (int i = 0; i < 200; ++i) {
      WheelInput w = ManoeuvreInput(m, i);
      w.carrier.R_EC.col(0).setConstant(bad);
      w.carrier.R_EC.col(2).setConstant(bad);
      EXPECT_EQ(t.Step(w, o, o), StepStatus::kAccepted);
      // THEN every output (health included) is bit-identical to the reference run's
      ASSERT_TRUE(SameStepBesidesExtras(o, ref_out[static_cast<std::size_t>(i)])) << bad << " step " << i;
    }
    EXPECT_TRUE(BitEqual(t.state(), ref.state())) << bad;
  }
}

TEST(CarrierRotation, ASpinAxisThatIsNotUnitIsRejectedWithinTheToleranceAccepted) {
  const Model m = HartyCar();
  const double tol = WheelInputLimits{}.spin_axis_tol;
  for (const double scale : {1 + tol, 1 - tol, 10.0, 0.0, 1 + 0.4 * tol, 1 - 0.4 * tol}) {
    // GIVEN a tyre 150 steps into the manoeuvre
    Tire t = MakeTire(m);
    StepRecord o;
    for (int i = 0; i < 150; ++i) EXPECT_EQ(t.Step(ManoeuvreInput(m, i), o, o), StepStatus::kAccepted);
    const TireState before = t.state();
    const double Fy_before = o.contact.Fy_N;
    // WHEN the next sample's spin axis y_C is scaled: |y_C|^2 - 1 ~ 2 (scale - 1)
    WheelInput w = ManoeuvreInput(m, 150);
    w.carrier.R_EC.col(1) *= scale;
    const StepStatus status = t.Step(w, o, o);
    EXPECT_TRUE(OutputFinite(o)) << scale;
    if (std::abs(scale * scale - 1) > tol) {
      // THEN beyond the tolerance the sample is rejected: flagged, held wrench, state untouched
      EXPECT_EQ(status, StepStatus::kRejectedHeld) << scale;
      EXPECT_TRUE(o.health.Has(Health::kRejected)) << scale;
      EXPECT_EQ(o.contact.Fy_N, Fy_before) << scale;
      EXPECT_TRUE(BitEqual(t.state(), before)) << scale;
    } else {
      // AND within it the sample is used (the kinematics normalise y_C)
      EXPECT_EQ(status, StepStatus::kAccepted) << scale;
      EXPECT_FALSE(o.health.Has(Health::kRejected)) << scale;
      EXPECT_EQ(t.state().tick, before.tick + 1) << scale;
    }
  }
}

// ---- the commit guard (a non-finite law wrench never reaches the host or the state) -----------

TEST(CommitGuard, ANonFiniteLawWrenchIsRejectedAtBothLevels) {
  const std::unique_ptr<LoadedTyre> tyre = LoadTyreFile(ProjectTyre("linear_car.tir"));
  ASSERT_EQ(tyre->status, Status::kOk);
  const Model good = tyre->model;
  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    // GIVEN a rolling tyre's state and a law (hand-built, never loadable) whose F_x offset is
    // not finite, in one contact component only
    Model broken = good;
    broken.linear.Fx0_N = bad;
    Tire ref = MakeTire(good);
    const WheelInput in = RollingInput(good, Rolling{20, 0.02, 0.01, 0.0, 4000});
    StepRecord o;
    for (int i = 0; i < 100; ++i) EXPECT_EQ(ref.Step(in, o, o), StepStatus::kAccepted);
    const TireState s0 = ref.state();
    Tire t = MakeTire(broken);
    // WHEN it steps at wheel level and at slip level
    t.Restore(s0);
    EXPECT_EQ(t.Step(in, o, o), StepStatus::kRejectedHeld);
    // THEN the step is rejected (kUnstable, kRejected), the output is finite and holds the last
    // good wrench, the state is untouched
    EXPECT_TRUE(o.health.Has(Health::kUnstable)) << bad;
    EXPECT_TRUE(o.health.Has(Health::kRejected)) << bad;
    EXPECT_TRUE(OutputFinite(o)) << bad;
    EXPECT_TRUE(BitEqual(o.contact.Fx_N, s0.held.Fx_N)) << bad;
    EXPECT_TRUE(BitEqual(o.centre.F_E_N.x(), s0.held.F_E_N[0])) << bad;
    EXPECT_TRUE(BitEqual(t.state(), s0)) << bad;
    SlipLevelInput sl;
    sl.Fz_N = 4000;
    sl.kappa = 0.02;
    sl.vx_mps = 20;
    sl.omega_radps = 20 * 1.02 / 0.3;
    EXPECT_EQ(t.StepSlip(sl, o, o), StepStatus::kRejectedHeld);
    EXPECT_TRUE(o.health.Has(Health::kUnstable)) << bad;
    EXPECT_TRUE(o.health.Has(Health::kRejected)) << bad;
    EXPECT_TRUE(OutputFinite(o)) << bad;
    EXPECT_TRUE(BitEqual(t.state(), s0)) << bad;
  }
}

TEST(StepStatus, NamesAndTheRejectedBitsName) {
  EXPECT_STREQ(ToString(StepStatus::kAccepted), "accepted");
  EXPECT_STREQ(ToString(StepStatus::kRejectedHeld), "rejected (held)");
  EXPECT_STREQ(ToString(StepStatus::kUnconfigured), "not configured");
  EXPECT_EQ(static_cast<int>(StepStatus::kAccepted), 0);
  EXPECT_EQ(static_cast<int>(StepStatus::kRejectedHeld), 1);
  EXPECT_EQ(static_cast<int>(StepStatus::kUnconfigured), 2);
  EXPECT_EQ(static_cast<std::uint32_t>(Health::kRejected), 256u);
  char buf[64];
  FormatHealth(Health{Health::kNonFiniteInput | Health::kRejected}, buf, sizeof buf);
  EXPECT_STREQ(buf, "nonfinite_input|rejected");
}

}  // namespace
}  // namespace rtire::test
