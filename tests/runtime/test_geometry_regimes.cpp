// Motorcycle (toroidal) contact with the Harty TG2 tyre, and continuity of the runtime across
// its regime switches (V_low, V_x = 0, first contact).
#include <cmath>

#include "runtime_fixture.h"

namespace rtire::test {
namespace {

TEST(Toroidal, LeanedMotorcycleTyreKeepsItsLoadAndGivesCamberForce) {
  // GIVEN the TG2 tyre with toroidal contact (crown radius = width/2 = 90 mm), leaning 0.6 rad
  const Model m = HartyTg2();
  TireConfig cfg;
  cfg.shape = ContactShape::kToroidal;
  Tire tire = MakeTire(m, cfg);
  const double rc = m.harty.width_m / 2, R0 = m.harty.R0_m, g = 0.6, rho = 0.01;
  WheelInput in;
  in.carrier.R_EC = CarrierRotation(g);
  in.carrier.centre_pos_E_m = Vec3(0, 0, rc - rho + (R0 - rc) * std::cos(g));
  in.carrier.centre_vel_E_mps = Vec3(15, 0, 0);
  StepRecord o;
  in.omega_radps = 15 / (R0 - rho);  // free rolling on Harty's R_e = R0 - F_z/K_z
  for (int i = 0; i < 500; ++i) EXPECT_EQ(tire.Step(in, o, o), StepStatus::kAccepted);
  // THEN the penetration is measured on the crown (10 mm at any lean: a disc would lose contact),
  EXPECT_NEAR(o.rho_m, rho, 1e-12);
  EXPECT_NEAR(o.contact.Fz_N, m.harty.Kz_Npm * rho, 1e-6);
  // the contact point sits under the crown centre, off the wheel plane towards the lean side,
  const Vec3 crown = in.carrier.centre_pos_E_m + (R0 - rc) * Vec3(0, std::sin(g), -std::cos(g));
  EXPECT_NEAR(o.P_E_m.y(), crown.y(), 1e-12);
  EXPECT_NEAR(o.gamma_rad, g, 1e-12);
  // and the camber force pushes towards the lean (gamma > 0 leans right: F_y < 0)
  EXPECT_LT(o.contact.Fy_N, -0.1 * o.contact.Fz_N);
  // the same wheel as a disc would be far above the road
  TireConfig disc;
  Tire d = MakeTire(m, disc);
  EXPECT_EQ(d.Step(in), StepStatus::kAccepted);  // airborne is an accepted step
  EXPECT_TRUE(d.output().health.Has(Health::kAirborne));
}

TEST(Continuity, SteadyOutputIsContinuousAcrossVlow) {
  // GIVEN steady-state mode (no deflection lag), fixed slips, speed swept through V_low = 1 m/s
  const Model m = HartyCar();
  TireConfig cfg;
  cfg.transient = false;
  double prev = 0;
  double max_jump = 0;
  for (int i = 0; i <= 400; ++i) {
    const double V = 0.9 + 0.2 * i / 400.0;
    Tire t = MakeTire(m, cfg);
    ASSERT_EQ(t.Step(RollingInput(m, {V, 0.05, 0.04, 0, 4000})), StepStatus::kAccepted);
    const StepOutput& o = t.output();
    if (i > 0) max_jump = std::max(max_jump, std::abs(o.contact.Fy_N - prev));
    prev = o.contact.Fy_N;
  }
  // THEN no step in F_y larger than the smooth change (the blend is C1 at V_low)
  std::printf("max |dF_y| per 0.5 mm/s across V_low: %.3e N\n", max_jump);
  EXPECT_LT(max_jump, 5.0);
}

TEST(Continuity, LongitudinalForceIsContinuousThroughZeroSpeed) {
  // GIVEN a slowly reversing contact (V_x from +0.2 to -0.2 m/s) with the wheel locked
  const Model m = HartyCar();
  Tire t = MakeTire(m);
  double prev = 0, max_jump = 0;
  for (int i = 0; i <= 4000; ++i) {
    const double V = 0.2 - 0.4 * i / 4000.0;
    WheelInput in = RollingInput(m, {1, 0, 0, 0, 4000});
    in.carrier.centre_vel_E_mps = Vec3(V, 0, 0);
    in.omega_radps = 0;
    ASSERT_EQ(t.Step(in), StepStatus::kAccepted);
    const StepOutput& o = t.output();
    ASSERT_TRUE(OutputFinite(o));
    if (i > 0) max_jump = std::max(max_jump, std::abs(o.contact.Fx_N - prev));
    prev = o.contact.Fx_N;
  }
  // THEN F_x (deflection spring plus damping) has no jump at V_x = 0 (Harty's own F_X flips
  // with the running direction; the runtime's running-direction slip undoes it)
  std::printf("max |dF_x| per step through V_x = 0: %.3e N\n", max_jump);
  EXPECT_LT(max_jump, 0.01 * 4000);
}

}  // namespace
}  // namespace rtire::test
