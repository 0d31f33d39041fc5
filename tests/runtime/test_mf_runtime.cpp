// The runtime over the Magic Formula law (data/tyres/mf61_car.tir): steady-state convergence at
// the slip level and standstill on a 20 % slope (runtime.md §9 items 1 and 3 for a second law).
#include <cmath>
#include <cstring>
#include <tuple>

#include "runtime_fixture.h"

namespace rtire::test {
namespace {

Model Mf61Car() {
  static const std::unique_ptr<LoadedTyre> t = LoadTyreFile(ProjectTyre("mf61_car.tir"));
  EXPECT_EQ(t->status, Status::kOk) << "data/tyres/mf61_car.tir: " << t->load.key;
  return t->model;
}

TEST(Configure, KeepsTheModelTheCallerGave) {
  // GIVEN a Magic Formula tyre with its low-speed scaling on
  const Model mf = Mf61Car();
  ASSERT_TRUE(mf.mf.options.low_speed_model);
  Tire t;
  ASSERT_EQ(t.Configure(mf, TireConfig{}, Dt{}), Status::kOk);
  // THEN model() is the caller's, bit for bit, and the tyre holds no second copy
  EXPECT_EQ(std::memcmp(&t.model(), &mf, sizeof(Model)), 0);
  EXPECT_TRUE(t.model().mf.options.low_speed_model);
  EXPECT_LT(sizeof(Tire), 2 * sizeof(Model));
}

TEST(MfRuntime, TheStepEvaluatesTheLawWithItsLowSpeedModelOff) {
  // GIVEN the MF 6.1 car tyre at 4 kN, slip level, steady state, below VXLOW (where MFeval's
  // low-speed model would scale the slips down)
  const Model m = Mf61Car();
  TireConfig cfg;
  cfg.transient = false;
  Tire t = MakeTire(m, cfg);
  SlipLevelInput s;
  s.Fz_N = 4000;
  s.kappa = 0.05;
  s.alpha_rad = 0.04;
  s.vx_mps = 0.5 * m.mf.VXLOW;
  s.omega_radps = 3;
  StepRecord o;
  ASSERT_EQ(t.StepSlip(s, o, o), StepStatus::kAccepted);
  // THEN the wrench is the law's on the step's input with the low-speed model off, bit for bit,
  // and not the one with it on
  const Model off = AsTheStepEvaluatesIt(m);
  const SlipInput in = LawInputOf(o, s.omega_radps, s.p_pa, s.mu_road);
  const ForceOutput ref_off = Evaluate(off, in, Outputs::kWrench);
  const ForceOutput ref_on = Evaluate(m, in, Outputs::kWrench);
  EXPECT_TRUE(BitEqual(o.contact.Fx_N, ref_off.Fx_N)) << o.contact.Fx_N << " vs " << ref_off.Fx_N;
  EXPECT_TRUE(BitEqual(o.contact.Fy_N, ref_off.Fy_N));
  EXPECT_TRUE(BitEqual(o.contact.Mz_Nm, ref_off.Mz_Nm));
  EXPECT_GT(std::abs(o.contact.Fy_N - ref_on.Fy_N), 1.0) << "the low-speed model would have changed F_y";
}

TEST(MfRuntime, SlipLevelConvergesToTheSteadyStateLaw) {
  const Model m = Mf61Car();
  ASSERT_EQ(m.kind, KindOf<mf::Params>());
  for (const auto& [kappa, alpha, gamma, vx] : {std::tuple{0.05, 0.03, 0.0, 20.0},
                                                std::tuple{-0.1, -0.06, 0.03, 15.0},
                                                std::tuple{0.02, 0.1, -0.02, -10.0}}) {
    // GIVEN constant slips at 4 kN
    Tire t = MakeTire(m);  // every diagnostic: sigma is read from the step's extras below
    SlipLevelInput s;
    s.Fz_N = 4000;
    s.kappa = kappa;
    s.alpha_rad = alpha;
    s.gamma_rad = gamma;
    s.vx_mps = vx;
    s.omega_radps = (vx + kappa * std::abs(vx)) / 0.3;
    // WHEN run for 30 of the law's relaxation lengths
    ASSERT_EQ(t.StepSlip(s), StepStatus::kAccepted);
    const StepDiagnostics& first = t.diagnostics();
    const double sigma = std::max(first.extras.sigma_x_m, first.extras.sigma_y_m);
    ASSERT_GT(sigma, 1e-3) << "the MF file gives relaxation lengths";
    const int n = static_cast<int>(30 * sigma / (std::abs(vx) * 1e-3)) + 1;
    StepRecord o;
    for (int i = 0; i < n; ++i) EXPECT_EQ(t.StepSlip(s, o, o), StepStatus::kAccepted);
    // THEN the forces equal the law's steady state within 1e-9 relative
    SlipInput ref;
    ref.Fz_N = 4000;
    ref.kappa = kappa;  // ISO, as the step gives it (the law forms MFeval's running-direction slip)
    ref.alpha_rad = alpha;
    ref.gamma_rad = gamma;
    ref.vx_mps = vx;
    ref.omega_radps = s.omega_radps;
    ref.omega_given = true;
    const ForceOutput r = Evaluate(m, MakeSteadyState(ref));
    for (const auto& [got, want] : {std::pair{o.contact.Fx_N, r.Fx_N}, std::pair{o.contact.Fy_N, r.Fy_N},
                                    std::pair{o.contact.Mz_Nm, r.Mz_Nm}, std::pair{o.contact.Mx_Nm, r.Mx_Nm}}) {
      EXPECT_LT(std::abs(got - want) / std::max(1.0, std::abs(want)), 1e-9) << got << " vs " << want;
    }
  }
}

TEST(MfRuntime, BrakedCornerOnTwentyPercentSlopeHolds) {
  // GIVEN a 400 kg corner with the MF tyre on a 20 % slope, wheel braked
  const Model m = Mf61Car();
  TireConfig cfg;
  cfg.road = InclinedRoad(std::atan(0.2));
  PointMassCorner pc;
  ASSERT_EQ(pc.corner.Configure(m, cfg, CornerParams{}, Dt{}), Status::kOk);
  pc.Place(cfg.road, 0.0);
  Vec3 pos_2s = Vec3::Zero();
  double Fx_min = 1e300, Fx_max = -1e300, Fz_min = 1e300, Fz_max = -1e300;
  CornerOutput o;
  for (int i = 0; i < 62000; ++i) {
    o = pc.Step(0, 1500);
    ASSERT_TRUE(OutputFinite(o.tire)) << i;
    if (i == 2000) pos_2s = pc.pos_E_m;
    if (i >= 2000) {
      Fx_min = std::min(Fx_min, o.tire.contact.Fx_N), Fx_max = std::max(Fx_max, o.tire.contact.Fx_N);
      Fz_min = std::min(Fz_min, o.tire.contact.Fz_N), Fz_max = std::max(Fz_max, o.tire.contact.Fz_N);
    }
  }
  const double creep = (pc.pos_E_m - pos_2s).norm();
  std::printf("MF: creep %.3e m over 60 s, Fx p-p %.3e N, Fz p-p %.3e N, Fx %.1f N\n", creep,
              Fx_max - Fx_min, Fz_max - Fz_min, o.tire.contact.Fx_N);
  // THEN creep < 1 mm over 60 s and oscillation < 1 % of the load after 2 s
  EXPECT_LT(creep, 1e-3);
  EXPECT_LT(Fx_max - Fx_min, 0.01 * o.tire.contact.Fz_N);
  EXPECT_LT(Fz_max - Fz_min, 0.01 * o.tire.contact.Fz_N);
  EXPECT_NEAR(o.tire.contact.Fx_N, 400 * 9.80665 * std::sin(std::atan(0.2)), 5.0);
  // docs/runtime.md's figures, asserted at the figures: creep 2e-10 m, F_x p-p 6e-5 N (the gcc,
  // clang and aarch64 builds give the same bits)
  EXPECT_LE(creep, 2e-10);
  EXPECT_LE(Fx_max - Fx_min, 6e-5);
}

}  // namespace
}  // namespace rtire::test
