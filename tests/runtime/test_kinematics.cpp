// Contact kinematics, wrench transfer and the relaxation primitives, against hand-computed
// values (runtime.md §3, §5), and the inclined road (§9 item 7).
#include <cmath>

#include "runtime_fixture.h"

namespace rtire::test {
namespace {

constexpr double kPi = 3.141592653589793;

TEST(Kinematics, FlatUprightDiscGivesPenetrationAndContactPointBelowCentre) {
  // GIVEN a 0.3 m disc, centre 0.29 m above z = 0, moving at 10 m/s forward, 1 m/s down
  ContactGeometry geo{ContactShape::kDisc, 0.3, 0};
  CarrierMotion m;
  m.centre_pos_E_m = Vec3(1, 2, 0.29);
  m.centre_vel_E_mps = Vec3(10, 0.5, -1);
  // WHEN the contact is computed on the flat road
  const ContactKinematics k = ComputeContact(geo, m, SampleRoad(FlatRoad(), m.centre_pos_E_m));
  // THEN penetration 0.01 m, P straight below, W = E, V_x = 10, V_y = 0.5, rho_dot = 1
  ASSERT_FALSE(k.degenerate);
  EXPECT_NEAR(k.rho_m, 0.01, 1e-15);
  EXPECT_NEAR(k.Rl_m, 0.29, 1e-15);
  EXPECT_TRUE(k.P_E_m.isApprox(Vec3(1, 2, 0), 1e-15));
  EXPECT_TRUE(k.R_EW.isApprox(Mat33::Identity(), 1e-15));
  EXPECT_DOUBLE_EQ(k.vx_mps, 10);
  EXPECT_DOUBLE_EQ(k.vy_mps, 0.5);
  EXPECT_DOUBLE_EQ(k.rho_dot_mps, 1);
  EXPECT_DOUBLE_EQ(k.gamma_rad, 0);
}

TEST(Kinematics, InclinationSignAndDiscLoadedRadius) {
  // GIVEN a wheel whose spin axis is tilted up on the left by 0.1 rad (top leans right, -y)
  ContactGeometry geo{ContactShape::kDisc, 0.3, 0};
  CarrierMotion m;
  m.R_EC = CarrierRotation(0.1);
  m.centre_pos_E_m = Vec3(0, 0, 0.28);
  const ContactKinematics k = ComputeContact(geo, m, SampleRoad(FlatRoad(), m.centre_pos_E_m));
  // THEN gamma = +0.1, R_l = h / cos(gamma), P in the wheel plane below the centre
  EXPECT_NEAR(k.gamma_rad, 0.1, 1e-15);
  EXPECT_NEAR(k.Rl_m, 0.28 / std::cos(0.1), 1e-15);
  EXPECT_NEAR(k.rho_m, 0.3 - 0.28 / std::cos(0.1), 1e-15);
  EXPECT_NEAR(k.P_E_m.z(), 0, 1e-15);
  // the wheel plane contains P: (P - centre) . y_C = 0; and P lies to +y (the bottom swings left)
  EXPECT_NEAR((k.P_E_m - m.centre_pos_E_m).dot(m.R_EC.col(1)), 0, 1e-15);
  EXPECT_NEAR(k.P_E_m.y(), 0.28 * std::tan(0.1), 1e-15);
}

TEST(Kinematics, ToroidalContactUsesTheCrownCircle) {
  // GIVEN a motorcycle tyre R0 = 0.3, crown radius 0.08, leaning 0.5 rad
  ContactGeometry geo{ContactShape::kToroidal, 0.3, 0.08};
  CarrierMotion m;
  const double g = 0.5;
  m.R_EC = CarrierRotation(g);
  const double h = 0.08 + 0.22 * std::cos(g) - 0.005;  // 5 mm into the road
  m.centre_pos_E_m = Vec3(0, 0, h);
  const ContactKinematics k = ComputeContact(geo, m, SampleRoad(FlatRoad(), m.centre_pos_E_m));
  // THEN rho = r_c - (h - (R0 - r_c) cos g) = 5 mm; P is 0.08 below the crown centre
  EXPECT_NEAR(k.rho_m, 0.005, 1e-15);
  const Vec3 crown = m.centre_pos_E_m + 0.22 * Vec3(0, std::sin(g), -std::cos(g));
  EXPECT_TRUE(k.P_E_m.isApprox(crown - Vec3(0, 0, 0.08), 1e-14));
  EXPECT_NEAR(k.P_E_m.z(), -0.005, 1e-15);
  // a disc at the same lean would put P much further out: the geometries differ
  const ContactKinematics kd = ComputeContact({ContactShape::kDisc, 0.3, 0}, m,
                                              SampleRoad(FlatRoad(), m.centre_pos_E_m));
  EXPECT_GT(std::abs(kd.P_E_m.y() - k.P_E_m.y()), 0.01);
}

TEST(Kinematics, DegenerateWhenSpinAxisAlongNormal) {
  CarrierMotion m;
  m.R_EC = CarrierRotation(kPi / 2 - 1e-3);
  m.centre_pos_E_m = Vec3(0, 0, 0.1);
  const ContactKinematics k =
      ComputeContact({ContactShape::kDisc, 0.3, 0}, m, SampleRoad(FlatRoad(), m.centre_pos_E_m));
  EXPECT_TRUE(k.degenerate);
  EXPECT_TRUE(std::isfinite(k.gamma_rad));
}

TEST(Kinematics, CarrierRotationAddsContactPointVelocityAndTurnSlip) {
  // GIVEN a carrier yawing at 1 rad/s and rolling at 10 m/s, centre 0.3 above the road
  CarrierMotion m;
  m.centre_pos_E_m = Vec3(0, 0, 0.29);
  m.centre_vel_E_mps = Vec3(10, 0, 0);
  m.carrier_angvel_E_radps = Vec3(2, 0, 1);  // roll rate 2 rad/s, yaw rate 1 rad/s
  const ContactKinematics k =
      ComputeContact({ContactShape::kDisc, 0.3, 0}, m, SampleRoad(FlatRoad(), m.centre_pos_E_m));
  // THEN V_c = v + w × (P - c) = (10,0,0) + (2,0,1) × (0,0,-0.29) = (10, 0.58, 0)
  EXPECT_NEAR(k.vy_mps, 0.58, 1e-15);
  EXPECT_NEAR(k.yaw_rate_radps, 1, 1e-15);
  const KinematicSlip s = ComputeSlip(k.vx_mps, k.vy_mps, k.yaw_rate_radps, 10 / 0.29 * 1.1, 0.29, 1e-3);
  EXPECT_NEAR(s.kappa, 0.1, 1e-14);
  EXPECT_NEAR(s.alpha_rad, std::atan(0.058), 1e-15);
  EXPECT_NEAR(s.phit_1pm, -0.1, 1e-15);
}

TEST(Kinematics, SlipIsRegularisedAtStandstill) {
  const KinematicSlip s = ComputeSlip(0, 0.01, 0.1, 1, 0.3, 1e-3);
  EXPECT_NEAR(s.kappa, 0.3 / 1e-3, 1e-9);
  EXPECT_TRUE(std::isfinite(s.alpha_rad) && std::isfinite(s.phit_1pm));
  const KinematicSlip r = ComputeSlip(-10, 0, 0, -10 / 0.3 * 0.9, 0.3, 1e-3);
  EXPECT_NEAR(r.kappa, 0.1, 1e-14);  // reverse, braking: |V_x| in the denominator, F_x > 0 opposes
}

TEST(Wrench, ForceAtContactPointAgainstHandComputedCentreWrench) {
  // GIVEN 100 N forward, 50 N left, 4000 N up at P 0.3 m below the centre, M_z = 20 N m
  const Wrench w = WrenchAtCentre(Mat33::Identity(), Vec3(0, 0, -0.3), Vec3::Zero(),
                                  Vec3(100, 50, 4000), Vec3(0, 0, 20));
  // THEN M = r × F + M_W = (0,0,-0.3) × (100,50,4000) + (0,0,20) = (15, -30, 20)
  EXPECT_TRUE(w.F_E_N.isApprox(Vec3(100, 50, 4000), 1e-15));
  EXPECT_NEAR(w.M_E_Nm.x(), 15, 1e-12);
  EXPECT_NEAR(w.M_E_Nm.y(), -30, 1e-12);
  EXPECT_NEAR(w.M_E_Nm.z(), 20, 1e-12);
}

TEST(Wrench, MomentAboutContactPointIsRecovered) {
  // GIVEN an arbitrary rotated contact frame and offset point
  const Mat33 R = Eigen::AngleAxis<Real>(0.3, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const Vec3 P(0.1, -0.2, -0.25), C(0.4, 0.1, 0.05), F_W(300, -1200, 3500), M_W(-40, 15, 60);
  const Wrench w = WrenchAtCentre(R, P, C, F_W, M_W);
  // THEN shifting the centre wrench back to P gives R M_W
  const Vec3 M_P = w.M_E_Nm - (P - C).cross(w.F_E_N);
  EXPECT_TRUE(M_P.isApprox(R * M_W, 1e-12));
  EXPECT_TRUE(w.F_E_N.isApprox(R * F_W, 1e-15));
}

TEST(Transient, ZohMatchesTheExactSolution) {
  // dx/dt = b - l x: x(t) = b/l + (x0 - b/l) e^(-l t)
  Real phi = 0;
  const double x = ZohStep(0.2, 3.0, 50.0, 0.01, phi);
  EXPECT_NEAR(x, 3.0 / 50 + (0.2 - 3.0 / 50) * std::exp(-0.5), 1e-15);
  EXPECT_NEAR(phi, (1 - std::exp(-0.5)) / 50, 1e-16);
  // lambda = 0: pure integration, phi = dt
  EXPECT_DOUBLE_EQ(ZohStep(0.2, 3.0, 0.0, 0.01, phi), 0.2 + 0.03);
  EXPECT_DOUBLE_EQ(phi, 0.01);
  // tiny lambda: continuous with the limit
  EXPECT_NEAR(ZohStep(0.2, 3.0, 1e-300, 0.01, phi), 0.23, 1e-15);
  // stiff: lambda dt = 1e4 -> the steady state, no overshoot
  EXPECT_NEAR(ZohStep(5.0, 3.0, 1e6, 0.01, phi), 3e-6, 1e-18);
}

TEST(Transient, LowSpeedWeightIsSmoothAndBounded) {
  EXPECT_DOUBLE_EQ(LowSpeedWeight(0, 1), 1);
  EXPECT_NEAR(LowSpeedWeight(0.5, 1), 0.5, 1e-15);
  EXPECT_NEAR(LowSpeedWeight(-0.5, 1), 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(LowSpeedWeight(1, 1), 0);
  EXPECT_DOUBLE_EQ(LowSpeedWeight(5, 1), 0);
  EXPECT_LT(LowSpeedWeight(0.999999, 1), 1e-11);  // C1 at V_low
}

TEST(Transient, DeflectionConvergesToSigmaTimesSlipAndIsLimitedAfterASlide) {
  RelaxationParams p{0.4, 0.4, 0.12, 0.12, 1.0};
  Deflection d;
  // rolling at 20 m/s with kappa = 0.05 (V_sx = -1), tan(alpha) = 0.03 (V_sy = 0.6)
  for (int i = 0; i < 2000; ++i) d = AdvanceDeflection(d, p, 20, -1, 0.6, 1e-3).next;
  EXPECT_NEAR(d.u_m / 0.4, 0.05, 1e-15);
  EXPECT_NEAR(d.v_m / 0.4, 0.03, 1e-15);
  // a slide at standstill (V_x = 0, V_sx = -0.5 m/s) for 10 s cannot wind u beyond sigma*sat
  Deflection s;
  DeflectionStep st;
  for (int i = 0; i < 10000; ++i) st = AdvanceDeflection(s, p, 0, -0.5, 0, 1e-3), s = st.next;
  EXPECT_TRUE(st.limited);
  EXPECT_NEAR(s.u_m, 0.4 * 0.5, 1e-15);  // limit = sigma * max(sat, |V_sx|/V_low) = 0.2 m
  // ... and drops to sigma*sat the step the slide stops
  s = AdvanceDeflection(s, p, 0, 0, 0, 1e-3).next;
  EXPECT_NEAR(s.u_m, 0.4 * 0.12, 1e-15);
}

TEST(InclinedRoad, ContactFrameFromTheNormalAndWrenchOnATenDegreeSlope) {
  // GIVEN the Harty car tyre resting on a 10 degree slope rising along +x, wheel heading up it
  const Model m = HartyCar();
  TireConfig cfg;
  const double th = 10 * kPi / 180;
  cfg.road = InclinedRoad(th);
  Tire tire = MakeTire(m, cfg);
  const Vec3 n = RoadNormal(cfg.road);
  EXPECT_TRUE(n.isApprox(Vec3(-std::sin(th), 0, std::cos(th)), 1e-15));
  WheelInput in;
  const ModelGeometry g = Geometry(m);
  const double rho = 0.01;
  in.carrier.centre_pos_E_m = Vec3(2, 0, 2 * std::tan(th)) + (g.R0_m - rho) * n;
  in.carrier.R_EC = Eigen::AngleAxis<Real>(-th, Vec3::UnitY()).toRotationMatrix();  // pitched up the slope
  in.carrier.centre_vel_E_mps = 5 * Vec3(std::cos(th), 0, std::sin(th));
  in.omega_radps = 5 / (g.R0_m - rho) * 1.02;  // driving, kappa = 0.02
  StepRecord o;
  for (int i = 0; i < 400; ++i) EXPECT_EQ(tire.Step(in, o, o), StepStatus::kAccepted);
  // THEN z_W = n, x_W up the slope, P on the plane, rho = 10 mm, load Kz rho
  EXPECT_TRUE(o.R_EW.col(2).isApprox(n, 1e-15));
  EXPECT_TRUE(o.R_EW.col(0).isApprox(Vec3(std::cos(th), 0, std::sin(th)), 1e-15));
  EXPECT_NEAR((o.P_E_m - SampleRoad(cfg.road, o.P_E_m).point_E_m).dot(n), 0, 1e-15);
  EXPECT_NEAR(o.rho_m, rho, 1e-15);
  EXPECT_NEAR(o.contact.Fz_N, g.Kz_Npm * rho, 1e-9);
  EXPECT_NEAR(o.vx_mps, 5, 1e-14);
  EXPECT_GT(o.contact.Fx_N, 100);  // driving force up the slope
  // the centre wrench is the contact wrench moved: F = R F_W, M = R M_W + (P - c) × F
  const Vec3 F_W(o.contact.Fx_N, o.contact.Fy_N, o.contact.Fz_N);
  const Vec3 M_W(o.contact.Mx_Nm, o.contact.My_Nm, o.contact.Mz_Nm);
  const Vec3 F = o.R_EW * F_W;
  EXPECT_TRUE(o.centre.F_E_N.isApprox(F, 1e-15));
  EXPECT_TRUE(o.centre.M_E_Nm.isApprox(o.R_EW * M_W + (o.P_E_m - in.carrier.centre_pos_E_m).cross(F), 1e-14));
  // and the world z of the force is F_z cos(th) + F_x sin(th) (hand resolution on the slope)
  EXPECT_NEAR(o.centre.F_E_N.z(), o.contact.Fz_N * std::cos(th) + o.contact.Fx_N * std::sin(th), 1e-9);
  EXPECT_NEAR(o.centre.F_E_N.x(), -o.contact.Fz_N * std::sin(th) + o.contact.Fx_N * std::cos(th), 1e-9);
  // spin torque about the axle from F_x is -R_l F_x (lever R_l = R0 - rho)
  EXPECT_NEAR(o.centre.M_E_Nm.dot(in.carrier.R_EC.col(1)) - o.contact.My_Nm,
              -(g.R0_m - rho) * o.contact.Fx_N, 1e-9);
}

TEST(Road, PreparedPlaneSamplesBitForBitAsThePlane) {
  // GIVEN inclined planes in several headings and their prepared forms (the Tire's built-in road)
  for (const RoadPlane& plane : {FlatRoad(0.1, 0.8), InclinedRoad(std::atan(0.2)), InclinedRoad(0.3, 2.0, -0.5, 1.2),
                                 InclinedRoad(-0.1, -1.0)}) {
    const PreparedRoad prepared = PrepareRoad(plane);
    for (const Vec3& x : {Vec3(0, 0, 0), Vec3(12.5, -3.25, 0.3), Vec3(-1e3, 7e2, 1)}) {
      // WHEN both are sampled at the same point
      const RoadSample a = SampleRoad(plane, x);
      const RoadSample b = SampleRoad(prepared, x);
      // THEN the point, surface velocity and friction are the same bits; the normal is the
      // plane's, normalised (unit to rounding)
      for (int i = 0; i < 3; ++i) {
        EXPECT_TRUE(BitEqual(a.point_E_m[i], b.point_E_m[i])) << i;
        EXPECT_TRUE(BitEqual(a.velocity_E_mps[i], b.velocity_E_mps[i])) << i;
        EXPECT_NEAR(a.normal_E[i], b.normal_E[i], 1e-15) << i;
      }
      EXPECT_NEAR(b.normal_E.norm(), 1.0, 1e-15);
      EXPECT_TRUE(BitEqual(a.mu_scale, b.mu_scale));
    }
  }
}

}  // namespace
}  // namespace rtire::test
