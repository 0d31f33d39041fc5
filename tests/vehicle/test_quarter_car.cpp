// The quarter car against the analytic 2-DoF transfer functions: gain within 1 %, phase within
// 2 deg from 0.5 to 25 Hz, on the linear tyre (constant vertical stiffness) and on the MF tyre
// (its vertical law linearised at the static load).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "rtire/tyre_source.h"
#include "support/alloc_guard.h"
#include "vehicle/drive.h"
#include "vehicle/quarter_car.h"
#include "vehicle/vehicle.h"

namespace rtire::vehicle {
namespace {

VehicleParams SmallCar() {
  VehicleFile v;
  std::string err;
  EXPECT_TRUE(LoadVehicle("builtin:small_car", v, err)) << err;
  return v.params;
}

void ExpectBodePasses(const char* tyre_spec, const VehicleParams& p) {
  tools::LoadedTyre t;
  std::string err;
  ASSERT_TRUE(tools::LoadTyre(tyre_spec, ModelKind::kNone, t, err)) << err;
  DriveOptions o;
  o.model = ModelType::kQuarterCar;
  o.manoeuvre = "ride";
  DriveResult r;
  ASSERT_TRUE(RunManoeuvre(p, t.model, t.model, o, r, err)) << err;
  ASSERT_EQ(r.bode.size(), 19u);
  EXPECT_DOUBLE_EQ(r.bode.front().f_Hz, 0.5);
  EXPECT_NEAR(r.bode.back().f_Hz, 25, 1e-12);
  for (const DriveResult::Bode& b : r.bode) {
    EXPECT_NEAR(b.body_gain / b.body_gain_ref, 1, 0.01) << tyre_spec << " " << b.f_Hz << " Hz";
    EXPECT_NEAR(b.upright_gain / b.upright_gain_ref, 1, 0.01) << b.f_Hz << " Hz";
    EXPECT_NEAR(std::remainder(b.body_phase_deg - b.body_phase_ref_deg, 360), 0, 2) << b.f_Hz << " Hz";
    EXPECT_NEAR(std::remainder(b.upright_phase_deg - b.upright_phase_ref_deg, 360), 0, 2) << b.f_Hz << " Hz";
  }
  for (const Check& c : r.checks) EXPECT_TRUE(c.pass) << c.name << ": " << c.detail;
  EXPECT_EQ(r.checks.size(), 3u);
}

TEST(QuarterCar, BodeMatchesAnalyticLinearTyre) { ExpectBodePasses("builtin:linear_car", SmallCar()); }

TEST(QuarterCar, BodeMatchesAnalyticMfTyre) { ExpectBodePasses("builtin:mf61_car", SmallCar()); }

TEST(QuarterCar, AnalyticLimits) {
  // Low frequency: the body follows the road (gain 1, phase 0); the static deflections are
  // consistent with the springs in series.
  const QuarterCarResponse r = QuarterCarTransfer(340, 40, 25000, 1900, 2e5, 0, 1e-4);
  EXPECT_NEAR(std::abs(r.body), 1, 1e-6);
  EXPECT_NEAR(std::abs(r.upright), 1, 1e-6);
  // Undamped wheel-hop isolation: far above both modes the body gain falls as 1/omega^2 per mode.
  const QuarterCarResponse h = QuarterCarTransfer(340, 40, 25000, 0, 2e5, 0, 2000);
  EXPECT_LT(std::abs(h.body), 1e-6);
}

TEST(QuarterCar, StepDoesNotAllocateAndStaysAtRest) {
  tools::LoadedTyre t;
  std::string err;
  ASSERT_TRUE(tools::LoadTyre("builtin:linear_car", ModelKind::kNone, t, err)) << err;
  QuarterCar qc;
  ASSERT_EQ(qc.Configure(SmallCar(), t.model, Dt{100000}), Status::kOk);
  const rtire::test::AllocGuard guard;
  for (int i = 0; i < 10000; ++i) (void)qc.Step(0, 0);
  EXPECT_EQ(guard.allocations(), 0);
  // Started at the static equilibrium: it stays there.
  EXPECT_LT(std::fabs(qc.state().zs_m), 1e-9);
  EXPECT_LT(std::fabs(qc.state().zu_m), 1e-9);
  EXPECT_NEAR(qc.output().wheel[kFL].fz_N, qc.static_load_N(), 1e-3);
}

}  // namespace
}  // namespace rtire::vehicle
