// Corner: standstill on a slope, stop and go, spin stability at 1 kHz, drop and touchdown
// (runtime.md §9 items 3, 4, 6), with the Harty car tyre.
#include <cmath>
#include <vector>

#include "runtime_fixture.h"

namespace rtire::test {
namespace {

PointMassCorner MakeCorner(const Model& m, const TireConfig& cfg, double mass_kg = 400,
                           double inertia_kgm2 = 1.0) {
  PointMassCorner pc;
  CornerParams p;
  p.spin_inertia_kgm2 = inertia_kgm2;
  EXPECT_EQ(pc.corner.Configure(m, cfg, p, Dt{}), Status::kOk);
  pc.mass_kg = mass_kg;
  return pc;
}

TEST(Standstill, BrakedCornerOnTwentyPercentSlopeHoldsWithoutCreepOrOscillation) {
  // GIVEN a 400 kg corner on a 20 % slope (rising along +x), wheel braked with 1500 N m
  const Model m = HartyCar();
  TireConfig cfg;
  cfg.road = InclinedRoad(std::atan(0.2));
  PointMassCorner pc = MakeCorner(m, cfg);
  pc.Place(cfg.road, 0.0);
  const Vec3 start = pc.pos_E_m;
  // WHEN it is released and held for 62 s at 1 kHz
  Vec3 pos_2s = Vec3::Zero();
  double Fx_min = 1e300, Fx_max = -1e300, Fz_min = 1e300, Fz_max = -1e300;
  bool always_held = true;
  CornerOutput o;
  for (int i = 0; i < 62000; ++i) {
    o = pc.Step(0, 1500);
    ASSERT_TRUE(OutputFinite(o.tire)) << "step " << i;
    always_held = always_held && o.holding && o.omega_radps == 0.0;
    if (i == 2000) pos_2s = pc.pos_E_m;
    if (i >= 2000) {
      Fx_min = std::min(Fx_min, o.tire.contact.Fx_N);
      Fx_max = std::max(Fx_max, o.tire.contact.Fx_N);
      Fz_min = std::min(Fz_min, o.tire.contact.Fz_N);
      Fz_max = std::max(Fz_max, o.tire.contact.Fz_N);
    }
  }
  const double load_N = o.tire.contact.Fz_N;
  const double creep_m = (pc.pos_E_m - pos_2s).norm();
  const double settle_m = (pos_2s - start).norm();
  std::printf("settle %.3e m in 2 s, creep %.3e m over 60 s, Fx p-p %.3e N, Fz p-p %.3e N, load %.1f N\n",
              settle_m, creep_m, Fx_max - Fx_min, Fz_max - Fz_min, load_N);
  // THEN the brake holds the wheel at exactly omega = 0 throughout,
  EXPECT_TRUE(always_held);
  // the tyre carries the slope force m g sin(theta) (deflection spring, not creep),
  const double th = std::atan(0.2);
  EXPECT_NEAR(o.tire.contact.Fx_N, 400 * 9.80665 * std::sin(th), 1.0);  // up the slope
  // creep below 1 mm over 60 s after settling, oscillation below 1 % of the load after 2 s
  EXPECT_LT(creep_m, 1e-3);
  EXPECT_LT(Fx_max - Fx_min, 0.01 * load_N);
  EXPECT_LT(Fz_max - Fz_min, 0.01 * load_N);
  EXPECT_LT(settle_m, 0.01) << "the deflection spring takes up a few millimetres";
  // docs/runtime.md item 3: it settles by 2.55 mm (asserted 2.50 to 2.60 mm)
  EXPECT_NEAR(settle_m, 2.55e-3, 0.05e-3);
  // docs/runtime.md's figures: creep < 1e-14 m over 60 s, F_x and F_z peak-to-peak < 1e-10 N
  EXPECT_LT(creep_m, 1e-14);
  EXPECT_LT(Fx_max - Fx_min, 1e-10);
  EXPECT_LT(Fz_max - Fz_min, 1e-10);
}

TEST(StopAndGo, BrakingToRestHasNoChatterAndRestartIsSmooth) {
  // GIVEN a 400 kg corner rolling at 10 m/s on a flat road
  const Model m = HartyCar();
  PointMassCorner pc = MakeCorner(m, TireConfig{});
  pc.Place(FlatRoad(), 0.0);
  pc.vel_E_mps = Vec3(10, 0, 0);
  pc.corner.Reset(10 / (Geometry(m).R0_m - 400 * 9.80665 / Geometry(m).Kz_Npm));
  // WHEN braked with 800 N m until at rest, held 3 s, then the brake released and a drive
  // torque ramped 0 -> 400 N m over 0.5 s
  int stop_step = -1;
  std::vector<double> Fx_after_stop;
  CornerOutput o;
  for (int i = 0; i < 15000 && stop_step < 0; ++i) {
    o = pc.Step(0, 800);
    ASSERT_TRUE(OutputFinite(o.tire));
    if (std::abs(pc.vel_E_mps.x()) < 1e-3 && o.holding) stop_step = i;
  }
  ASSERT_GT(stop_step, 0) << "never came to rest";
  int sign_changes = 0;
  double prev = o.tire.contact.Fx_N;
  double max_v_after = 0;
  for (int i = 0; i < 3000; ++i) {
    o = pc.Step(0, 800);
    const double fx = o.tire.contact.Fx_N;
    if ((fx > 0) != (prev > 0) && std::abs(fx - prev) > 1e-9) {
      ++sign_changes;
    }
    prev = fx;
    max_v_after = std::max(max_v_after, std::abs(pc.vel_E_mps.x()));
    EXPECT_TRUE(o.holding);
  }
  // THEN F_x changes sign at most twice after the stop and the corner stays put
  std::printf("stopped after %d steps, F_x sign changes after stop %d, max |v| %.3e m/s, F_x end %.3e N\n",
              stop_step, sign_changes, max_v_after, o.tire.contact.Fx_N);
  EXPECT_EQ(sign_changes, 0);  // docs/runtime.md: 0
  EXPECT_LT(std::abs(o.tire.contact.Fx_N), 5.0);
  EXPECT_LT(max_v_after, 0.05);
  // AND restarting from rest is smooth: force rises without step-to-step jumps or sign flips
  double max_jump = 0;
  int flips = 0;
  prev = o.tire.contact.Fx_N;
  for (int i = 0; i < 3000; ++i) {
    o = pc.Step(400 * std::min(1.0, i / 500.0), 0);
    ASSERT_TRUE(OutputFinite(o.tire));
    const double fx = o.tire.contact.Fx_N;
    if (i > 200 && fx < 0) ++flips;
    max_jump = std::max(max_jump, std::abs(fx - prev));
    prev = fx;
  }
  std::printf("restart: max |dF_x| per step %.3e N, v after 3 s %.3f m/s\n", max_jump, pc.vel_E_mps.x());
  EXPECT_EQ(flips, 0);
  EXPECT_LT(max_jump, 0.01 * 400 * 9.80665);  // nominal 1.36 kN / 500 steps = 2.7 N per step
  EXPECT_LE(max_jump, 3.0);  // docs/runtime.md: at most 2.6 N per step
  EXPECT_GT(pc.vel_E_mps.x(), 1.0);
  EXPECT_NEAR(o.tire.contact.Fx_N, 400 / o.tire.Rl_m, 0.1 * 400 / o.tire.Rl_m);
}

TEST(Spin, StableAtEverySpeedAtOneKilohertz) {
  // GIVEN a light wheel (0.3 kg m^2) held at constant speed with a drive torque, 1 kHz
  const Model m = HartyCar();
  for (const double V : {0.05, 0.5, 2.0, 5.0, 30.0, -3.0}) {
    CornerParams p;
    p.spin_inertia_kgm2 = 0.3;
    Corner c;
    ASSERT_EQ(c.Configure(m, TireConfig{}, p, Dt{}), Status::kOk);
    const WheelInput w = RollingInput(m, {V, 0, 0, 0, 4000});
    c.Reset(w.omega_radps * 1.05);  // start 5 % off free rolling
    CornerInput in;
    in.wheel = w;
    in.drive_torque_Nm = 50;
    CornerOutput o;
    double late_min = 1e300, late_max = -1e300;
    for (int i = 0; i < 5000; ++i) {
      ASSERT_EQ(c.Step(in, o), StepStatus::kAccepted);
      ASSERT_TRUE(std::isfinite(o.omega_radps));
      if (i >= 4000) late_min = std::min(late_min, o.tire.contact.Fx_N), late_max = std::max(late_max, o.tire.contact.Fx_N);
    }
    // THEN the spin settles (no divergence, no limit cycle) where the tyre force balances the torque
    EXPECT_LT(late_max - late_min, 1.0) << "V = " << V;
    const double Rl = o.tire.Rl_m;
    // torque balance: R_l F_x = T_drive - |M_y| (rolling resistance)
    std::printf("V %.2f: Fx %.3f, (T - |My|)/Rl %.3f, omega %.4f, p-p %.3e\n", V, o.tire.contact.Fx_N,
                (50 - std::abs(o.brake_torque_Nm)) / Rl, o.omega_radps, late_max - late_min);
    EXPECT_NEAR(o.tire.contact.Fx_N, (50 - o.brake_torque_Nm) / Rl, 1e-6 * 50 / Rl) << "V = " << V;
    EXPECT_FALSE(o.health.Has(Health::kUnstable));
  }
}

TEST(Drop, FromFiftyMillimetresNoNanZeroForcesInFlightNoJumpAtTouchdown) {
  // GIVEN a 400 kg corner with the vertical DOF, its tyre 50 mm above the road, rolling at 10 m/s
  // with a 3 degree slip angle (state would build if it were in contact)
  const Model m = HartyCar();
  for (const bool continuous : {true, false}) {
    TireConfig cfg;
    cfg.continuous_touchdown = continuous;
    Model md = m;
    md.harty.Cz_Nspm = 3000;  // enough damping that the jump without the option is visible
    CornerParams p;
    p.vertical_dof = true;
    p.mass_kg = 400;
    Corner c;
    ASSERT_EQ(c.Configure(md, cfg, p, Dt{}), Status::kOk);
    const double R0 = Geometry(md).R0_m;
    const double Rl = R0 - 0.01;
    c.Reset(10 / Rl, R0 + 0.05, 0);
    CornerInput in;
    in.wheel = RollingInput(md, {10, 0, 0.05, 0, 0});
    CornerOutput o;
    double first_Fz = -1, max_dFz = 0, prev_Fz = 0;
    int flight_steps = 0;
    bool in_flight = true;
    for (int i = 0; i < 3000; ++i) {
      ASSERT_EQ(c.Step(in, o), StepStatus::kAccepted);
      ASSERT_TRUE(OutputFinite(o.tire)) << i;
      const double Fz = o.tire.contact.Fz_N;
      if (in_flight && Fz > 0) {
        in_flight = false;
        first_Fz = Fz;
      }
      if (in_flight) {
        ++flight_steps;
        EXPECT_EQ(o.tire.contact.Fy_N, 0.0);
        EXPECT_EQ(o.tire.centre.F_E_N.norm(), 0.0);
        EXPECT_TRUE(o.tire.health.Has(Health::kAirborne));
        EXPECT_EQ(c.state().tire.defl.v_m, 0.0);
      } else if (i < 400) {
        max_dFz = std::max(max_dFz, std::abs(Fz - prev_Fz));
      }
      prev_Fz = Fz;
    }
    const double v_touch = std::sqrt(2 * 9.80665 * 0.05);
    std::printf("continuous=%d: flight %d steps, first F_z %.1f N, max dF_z/step %.1f N, final z %.5f\n",
                continuous, flight_steps, first_Fz, max_dFz, c.state().z_m);
    // THEN the fall takes sqrt(2 h / g) = 101 ms in flight: 101 steps (docs/runtime.md item 6),
    EXPECT_EQ(flight_steps, 101);
    if (continuous) {
      // the load starts from (nearly) zero: at most twice the spring part Kz * v * dt
      EXPECT_LT(first_Fz, 2 * md.harty.Kz_Npm * v_touch * 1e-3 * 1.01);
      // docs/runtime.md item 6: touchdown F_z 216 N, asserted within 1 %
      EXPECT_NEAR(first_Fz, 216.0, 2.16);
    } else {
      EXPECT_GT(first_Fz, md.harty.Cz_Nspm * v_touch * 0.9);  // the damper's jump
      // docs/runtime.md item 6: touchdown F_z 3.08 kN, asserted within 1 %
      EXPECT_NEAR(first_Fz, 3080.0, 30.8);
    }
    // and the corner comes to rest on the tyre
    EXPECT_NEAR(o.tire.contact.Fz_N, 400 * 9.80665, 5.0);
  }
}

TEST(Corner, RejectedInputLeavesTheCornerStateUntouched) {
  const Model m = HartyCar();
  Corner a, b;
  ASSERT_EQ(a.Configure(m, TireConfig{}, CornerParams{}, Dt{}), Status::kOk);
  ASSERT_EQ(b.Configure(m, TireConfig{}, CornerParams{}, Dt{}), Status::kOk);
  CornerInput in;
  in.wheel = RollingInput(m, {15, 0, 0.03, 0, 4000});
  a.Reset(50);
  b.Reset(50);
  in.drive_torque_Nm = 100;
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(a.Step(in), StepStatus::kAccepted);
    ASSERT_EQ(b.Step(in), StepStatus::kAccepted);
  }
  const CornerOutput last = b.output();
  ASSERT_GT(last.tire.contact.Fz_N, 0.0);
  // WHEN a non-finite torque, a non-finite wheel input and an absurd torque come
  CornerInput bad = in;
  bad.drive_torque_Nm = std::nan("");
  EXPECT_EQ(b.Step(bad), StepStatus::kRejectedHeld);
  EXPECT_TRUE(b.output().health.Has(Health::kNonFiniteInput));
  EXPECT_TRUE(b.output().health.Has(Health::kRejected));
  bad = in;
  bad.wheel.omega_radps = 0;
  bad.wheel.carrier.centre_vel_E_mps.x() = std::nan("");
  EXPECT_EQ(b.Step(bad), StepStatus::kRejectedHeld);
  EXPECT_TRUE(b.output().health.Has(Health::kNonFiniteInput));
  EXPECT_TRUE(b.output().health.Has(Health::kRejected));
  bad = in;
  bad.brake_torque_Nm = 1e30;
  EXPECT_EQ(b.Step(bad), StepStatus::kRejectedHeld);
  // THEN each is flagged rejected, not clamped, and repeats the last accepted wrench
  const CornerOutput& held = b.output();
  EXPECT_TRUE(held.health.Has(Health::kRejected));
  EXPECT_FALSE(held.health.Has(Health::kInputClamped));
  EXPECT_FALSE(held.health.Has(Health::kNonFiniteInput));
  EXPECT_TRUE(BitEqual(held.tire.contact.Fx_N, last.tire.contact.Fx_N));
  EXPECT_TRUE(BitEqual(held.tire.contact.Fz_N, last.tire.contact.Fz_N));
  EXPECT_TRUE(BitEqual(held.tire.centre.F_E_N.z(), last.tire.centre.F_E_N.z()));
  EXPECT_TRUE(BitEqual(held.omega_radps, last.omega_radps));
  // and the next good steps continue as if the bad ones never came
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(a.Step(in), StepStatus::kAccepted);
    ASSERT_EQ(b.Step(in), StepStatus::kAccepted);
  }
  EXPECT_TRUE(BitEqual(a.state().omega_radps, b.state().omega_radps));
  EXPECT_TRUE(BitEqual(a.state().tire, b.state().tire));
}

TEST(Corner, UnconfiguredSaysSoAndIsNotAirborne) {
  Corner c;
  CornerOutput o;
  CornerInput in;
  in.wheel = RollingInput(HartyCar(), {15, 0, 0.03, 0, 4000});
  EXPECT_EQ(c.Step(in, o), StepStatus::kUnconfigured);
  EXPECT_EQ(o.health.bits, 0u);
  EXPECT_EQ(o.tire.contact.Fz_N, 0.0);
}

}  // namespace
}  // namespace rtire::test
