// The five laws in the tyre runtime (issue 6 "must show"): steady-state convergence to the law,
// step-size robustness of a combined-slip manoeuvre, and a braked corner standing still on a
// 20 % slope, each with the project's default file of the law.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "runtime/runtime_fixture.h"
#include "support/step_record.h"

using rtire::test_support::StepRecord;

namespace rtire::test {
namespace {

const char* const kFiles[] = {"linear_car.tir", "hsri_car.tir", "fiala_car.tir",
                              "foundation_car.tir", "brush_car.tir"};

Model Load(const std::string& file) {
  const auto t = LoadTyreFile(ProjectTyre(file));
  EXPECT_EQ(t->status, Status::kOk) << file;
  return t->model;
}

double RelErr(double got, double ref) { return std::abs(got - ref) / std::max(1.0, std::abs(ref)); }

class LawInRuntime : public ::testing::TestWithParam<const char*> {};

TEST_P(LawInRuntime, SteadyStateConvergesToTheLaw) {
  // GIVEN the law's default tyre held at a constant rolling state (both running directions)
  const Model m = Load(GetParam());
  for (const Rolling r : {Rolling{20, 0.03, 0.04, 0.0, 4000}, Rolling{15, -0.08, -0.02, 0.03, 3000},
                          Rolling{-12, 0.02, 0.03, 0.0, 4000}}) {
    Tire tire = MakeTire(m);
    const WheelInput in = RollingInput(m, r);
    const ForceOutput ref = SteadyLaw(m, r);
    // WHEN it runs for 30 relaxation lengths of travel (at least 2 s)
    const double sigma_m = std::max({ref.extras.sigma_x_m, ref.extras.sigma_y_m, 0.01});
    const int steps = std::max(2000, static_cast<int>(std::ceil(30 * sigma_m / (std::abs(r.V_mps) * 1e-3))));
    StepRecord o;
    for (int i = 0; i < steps; ++i) EXPECT_EQ(tire.Step(in, o, o), StepStatus::kAccepted);
    // THEN the outputs equal the law's steady state
    EXPECT_LT(RelErr(o.contact.Fz_N, ref.Fz_N), 1e-9) << GetParam();
    EXPECT_LT(RelErr(o.contact.Fx_N, ref.Fx_N), 1e-7) << o.contact.Fx_N << " vs " << ref.Fx_N;
    EXPECT_LT(RelErr(o.contact.Fy_N, ref.Fy_N), 1e-7) << o.contact.Fy_N << " vs " << ref.Fy_N;
    EXPECT_LT(RelErr(o.contact.Mz_Nm, ref.Mz_Nm), 1e-7) << o.contact.Mz_Nm << " vs " << ref.Mz_Nm;
    EXPECT_LT(RelErr(o.contact.My_Nm, ref.My_Nm), 1e-7) << o.contact.My_Nm << " vs " << ref.My_Nm;
    EXPECT_FALSE(o.health.Has(Health::kLowSpeed));
  }
}

TEST_P(LawInRuntime, StepSizeManoeuvreAgreesWithTheFineStepRun) {
  const Model m = Load(GetParam());
  const Trace ref = RunManoeuvre(m, 3.0, 100'000, 20);  // 0.1 ms, sampled every 2 ms
  for (const auto& [dt_ns, every] : {std::pair<std::int64_t, int>{500'000, 4}, {1'000'000, 2}, {2'000'000, 1}}) {
    const Trace t = RunManoeuvre(m, 3.0, dt_ns, every);
    ASSERT_EQ(t.Fy.size(), ref.Fy.size());
    const double ex = RmsOfPeak(t.Fx, ref.Fx), ey = RmsOfPeak(t.Fy, ref.Fy), ez = RmsOfPeak(t.Mz, ref.Mz);
    // 1 % up to 1 ms. At 2 ms the saturating laws (HSRI, Fiala, foundation) reach 1.2 % in
    // F_x with sigma_x = 0.25 m at 20 m/s (tau = 12.5 ms, dt/tau = 0.16): the runtime's
    // first-order deflection step, not the law (Harty's 0.4 m gives 0.08 %). Bound: 1.5 %.
    // docs/models.md: <= 0.61 % at 1 ms (asserted 0.75 %); at 2 ms 0.4-0.8 % for linear and
    // brush (asserted 1 %), 1.21 % for the others (asserted 1.5 %).
    const std::string file = GetParam();
    const bool saturating_fx = file != "linear_car.tir" && file != "brush_car.tir";
    const double bound = dt_ns < 1'000'000 ? 0.01 : dt_ns == 1'000'000 ? 0.0075 : saturating_fx ? 0.015 : 0.010;
    EXPECT_LT(ex, bound) << GetParam() << " dt " << dt_ns;
    EXPECT_LT(ey, bound) << GetParam() << " dt " << dt_ns;
    EXPECT_LT(ez, bound) << GetParam() << " dt " << dt_ns;
    std::printf("%s dt %lld ns: RMS/peak Fx %.2e Fy %.2e Mz %.2e\n", GetParam(),
                static_cast<long long>(dt_ns), ex, ey, ez);
  }
}

TEST_P(LawInRuntime, BrakedCornerStandsStillOnTwentyPercentSlope) {
  // GIVEN a 400 kg corner on a 20 % slope, wheel braked with 1500 N m
  const Model m = Load(GetParam());
  TireConfig cfg;
  cfg.road = InclinedRoad(std::atan(0.2));
  PointMassCorner pc;
  CornerParams cp;
  cp.spin_inertia_kgm2 = 1.0;
  ASSERT_EQ(pc.corner.Configure(m, cfg, cp, Dt{}), Status::kOk);
  pc.mass_kg = 400;
  pc.Place(cfg.road, 0.0);
  // WHEN released and held for 22 s at 1 kHz
  Vec3 pos_2s = Vec3::Zero();
  double Fx_min = 1e300, Fx_max = -1e300;
  bool held = true;
  CornerOutput o;
  for (int i = 0; i < 22000; ++i) {
    o = pc.Step(0, 1500);
    ASSERT_TRUE(OutputFinite(o.tire)) << "step " << i;
    held = held && o.holding && o.omega_radps == 0.0;
    if (i == 2000) pos_2s = pc.pos_E_m;
    if (i >= 2000) {
      Fx_min = std::min(Fx_min, o.tire.contact.Fx_N);
      Fx_max = std::max(Fx_max, o.tire.contact.Fx_N);
    }
  }
  // THEN the brake holds, the tyre carries m g sin(theta), no creep, no oscillation
  const double creep_m = (pc.pos_E_m - pos_2s).norm();
  std::printf("%s: creep %.2e m over 20 s, Fx p-p %.2e N\n", GetParam(), creep_m, Fx_max - Fx_min);
  EXPECT_TRUE(held);
  EXPECT_NEAR(o.tire.contact.Fx_N, 400 * 9.80665 * std::sin(std::atan(0.2)), 1.0);
  EXPECT_LT(creep_m, 1e-3);
  EXPECT_LT(Fx_max - Fx_min, 0.01 * o.tire.contact.Fz_N);
  EXPECT_LT(creep_m, 1e-15);  // docs/models.md: creep < 1e-15 m
  EXPECT_LT(Fx_max - Fx_min, 1e-10);  // docs/models.md: F_x peak-to-peak < 1e-10 N (brush 3.2e-11 N)
}

INSTANTIATE_TEST_SUITE_P(DefaultTyres, LawInRuntime, ::testing::ValuesIn(kFiles),
                         [](const ::testing::TestParamInfo<const char*>& i) {
                           const std::string n = i.param;
                           return n.substr(0, n.find('_'));
                         });

}  // namespace
}  // namespace rtire::test
