// The Magic Formula behind the tyre runtime (rtire::Tire): rtire's own MF 6.1 file settles to the
// law's steady state, runs backwards with the MFeval sign conventions, stays finite and does not
// allocate. No shared data needed.
#include <cmath>

#include <gtest/gtest.h>

#include "runtime/runtime_fixture.h"
#include "support/alloc_guard.h"
#include "support/step_record.h"

using rtire::test_support::StepRecord;

namespace rtire::test {
namespace {

Model MfCar() {
  static const std::unique_ptr<LoadedTyre> t = LoadTyreFile(ProjectTyre("mf61_car.tir"));
  EXPECT_EQ(t->status, Status::kOk) << "data/tyres/mf61_car.tir: " << t->load.key;
  return t->model;
}

TEST(MfRuntime, SettlesAndRunsBackwardsWithTheRunningDirectionSlip) {
  const Model m = MfCar();
  ASSERT_EQ(m.kind, KindOf<mf::Params>());
  for (const double kappa : {-0.1, 0.05}) {
    for (const double alpha : {-0.05, 0.03}) {
      // GIVEN the same slips forward and backward (ISO kappa flips with V_sx)
      TireConfig cfg;
      cfg.diagnostics = kDiagAll;  // the relaxation lengths are read from the extras below
      Tire fwd = MakeTire(m, cfg), rev = MakeTire(m, cfg);
      const WheelInput in_f = RollingInput(m, {15, kappa, alpha, 0.0, 4000});
      const WheelInput in_r = RollingInput(m, {-15, -kappa, alpha, 0.0, 4000});
      StepRecord f, r;
      const AllocGuard guard;
      for (int i = 0; i < 2000; ++i) { EXPECT_EQ(fwd.Step(in_f, f, f), StepStatus::kAccepted); EXPECT_EQ(rev.Step(in_r, r, r), StepStatus::kAccepted); }
      EXPECT_EQ(guard.allocations(), 0);
      // THEN the law forms its running-direction slip from the ISO one, so F_x opposes sliding
      // both ways
      ASSERT_TRUE(std::isfinite(f.contact.Fx_N) && std::isfinite(r.contact.Fx_N));
      EXPECT_NEAR(r.contact.Fx_N, -f.contact.Fx_N, 1e-6 * std::max(1.0, std::abs(f.contact.Fx_N)));
      EXPECT_NEAR(r.contact.Fy_N, f.contact.Fy_N, 1e-6 * std::max(1.0, std::abs(f.contact.Fy_N)));
      if (kappa < 0) {
        EXPECT_LT(f.contact.Fx_N * 15, 0);   // braking opposes the motion
        EXPECT_LT(r.contact.Fx_N * -15, 0);
      }
      // and the relaxation lengths come from the MF model (|K/C|)
      EXPECT_GT(f.extras.sigma_x_m, 0);
      EXPECT_GT(f.extras.sigma_y_m, 0);
    }
  }
}

}  // namespace
}  // namespace rtire::test
