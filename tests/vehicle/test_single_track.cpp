// The single-track model against the closed-form linear bicycle (linear_bicycle.h): linear tyres
// (STIFFNESS_LAW CONSTANT, no relaxation), --linear-slip, a small step steer. Three setups:
// understeered, near-neutral, overdamped; and seed 004 §5's parameter set.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <vector>

#include <Eigen/Dense>

#include "support/alloc_guard.h"
#include "vehicle/linear_bicycle.h"
#include "vehicle/linear_tyre.h"
#include "vehicle/single_track.h"

namespace rtire::vehicle {
namespace {

using rtire::test::LinearBicycle;
using rtire::test::LinearTyre;

VehicleParams Car(double m, double izz, double a, double L) {
  VehicleParams p;
  p.mass_kg = m;
  p.izz_kgm2 = izz;
  p.cg_to_front_m = a;
  p.wheelbase_m = L;
  p.track_front_m = p.track_rear_m = 1.5;
  p.cg_height_m = 0.5;
  p.wheel_inertia_kgm2 = 1;
  return p;
}

struct Run {
  std::vector<double> t, vy, r, delta;
};

// Step steer delta at t_step, --linear-slip, linear tyres (C per axle split over two tyres).
Run Simulate(const VehicleParams& p, double Cf_axle, double Cr_axle, double V, double delta, double dt_s,
             double t_step, double duration) {
  SingleTrack st;
  SingleTrackConfig c;
  c.linear_slip = true;
  c.transient = false;
  c.speed_mps = V;
  EXPECT_EQ(st.Configure(p, LinearTyre(Cf_axle / 2), LinearTyre(Cr_axle / 2), c,
                         Dt{static_cast<std::int64_t>(std::llround(dt_s * 1e9))}),
            Status::kOk);
  Run run;
  const auto n = static_cast<std::size_t>(std::llround(duration / dt_s));
  run.t.reserve(n + 1);
  for (std::size_t i = 0; i <= n; ++i) {
    const double t = st.time_s();
    const double d = t >= t_step - 1e-12 ? delta : 0.0;
    run.t.push_back(t);
    run.vy.push_back(st.state().vy_mps);
    run.r.push_back(st.state().yaw_rate_radps);
    run.delta.push_back(d);
    (void)st.Step(SingleTrackInput{d, 0});
  }
  return run;
}

// Identifies A and B of dx/dt = A x + B delta from the simulated trajectory (least squares on
// the forward differences), so omega_n and zeta come from the simulation, not from the formula.
void Identify(const Run& run, double dt_s, Eigen::Matrix2d& A, Eigen::Vector2d& B) {
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs_vy = Eigen::Vector3d::Zero(), rhs_r = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i + 1 < run.t.size(); ++i) {
    const Eigen::Vector3d phi(run.vy[i], run.r[i], run.delta[i]);
    N += phi * phi.transpose();
    rhs_vy += phi * (run.vy[i + 1] - run.vy[i]) / dt_s;
    rhs_r += phi * (run.r[i + 1] - run.r[i]) / dt_s;
  }
  const Eigen::Vector3d row_vy = N.ldlt().solve(rhs_vy), row_r = N.ldlt().solve(rhs_r);
  A << row_vy(0), row_vy(1), row_r(0), row_r(1);
  B << row_vy(2), row_r(2);
}

struct Figures {
  double gain_sim, gain_cf, wn_sim, wn_cf, zeta_sim, zeta_cf, max_err_of_peak, peak;
};

Figures Compare(const char* name, const VehicleParams& p, double Cf, double Cr, double V, double delta,
                double dt_s) {
  const double t_step = 0.5, duration = 8;
  const Run run = Simulate(p, Cf, Cr, V, delta, dt_s, t_step, duration);
  const LinearBicycle lb{p.mass_kg, p.izz_kgm2, p.cg_to_front_m, p.cg_to_rear_m(), Cf, Cr, V};
  Figures f{};
  double err = 0;
  for (std::size_t i = 0; i < run.t.size(); ++i) {
    const double cf = run.t[i] < t_step - 1e-12 ? 0.0 : lb.YawRate(delta, run.t[i] - t_step);
    err = std::max(err, std::fabs(run.r[i] - cf));
    f.peak = std::max(f.peak, std::fabs(cf));
  }
  f.max_err_of_peak = err / f.peak;
  f.gain_sim = run.r.back() / delta;
  f.gain_cf = lb.yaw_gain();
  Eigen::Matrix2d A;
  Eigen::Vector2d B;
  Identify(run, dt_s, A, B);
  f.wn_sim = std::sqrt(A.determinant());
  f.zeta_sim = -A.trace() / (2 * f.wn_sim);
  f.wn_cf = lb.omega_n();
  f.zeta_cf = lb.zeta();
  std::printf("%s: V %.2f m/s, K %.3e s^2/m; r/delta sim %.6f cf %.6f 1/s; omega_n sim %.5f cf %.5f rad/s; "
              "zeta sim %.5f cf %.5f; max |r - r_cf| %.4f %% of the peak %.5f rad/s\n",
              name, V, lb.K(), f.gain_sim, f.gain_cf, f.wn_sim, f.wn_cf, f.zeta_sim, f.zeta_cf,
              100 * f.max_err_of_peak, f.peak);
  return f;
}

void ExpectClose(const Figures& f) {
  EXPECT_NEAR(f.gain_sim / f.gain_cf, 1.0, 1e-4);
  EXPECT_NEAR(f.wn_sim / f.wn_cf, 1.0, 1e-4);
  EXPECT_NEAR(f.zeta_sim / f.zeta_cf, 1.0, 1e-4);
  EXPECT_LT(f.max_err_of_peak, 0.002);
}

// 0.1 ms: explicit Euler's O(lambda dt) transient error is then < 0.1 % of the peak (at 1 ms it is 0.1-0.6 %).
constexpr double kDt = 1e-4;

TEST(SingleTrackClosedForm, Understeered) {
  const VehicleParams p = Car(1300, 1950, 1.04, 2.6);
  const Figures f = Compare("understeered", p, 100000, 110000, 25, 0.01, kDt);
  EXPECT_LT(f.zeta_cf, 1.0);
  EXPECT_NEAR(f.gain_cf, 5.5304, 5e-4);  // the figures docs/vehicle.md quotes
  EXPECT_NEAR(f.wn_cf, 9.0333, 5e-4);
  EXPECT_NEAR(f.zeta_cf, 0.7844, 5e-4);
  EXPECT_GT(LinearBicycle({1300, 1950, 1.04, 1.56, 100000, 110000, 25}).K(), 1e-3);
  ExpectClose(f);
}

TEST(SingleTrackClosedForm, NearNeutral) {
  const VehicleParams p = Car(1300, 1950, 1.29, 2.6);
  const Figures f = Compare("near-neutral", p, 100000, 100000, 30, 0.01, kDt);
  EXPECT_NEAR(f.gain_cf, 11.1524, 5e-4);
  EXPECT_NEAR(f.wn_cf, 5.5367, 5e-4);
  EXPECT_NEAR(f.zeta_cf, 0.9849, 5e-4);
  EXPECT_LT(std::fabs(LinearBicycle({1300, 1950, 1.29, 1.31, 100000, 100000, 30}).K()), 2e-4);
  ExpectClose(f);
}

TEST(SingleTrackClosedForm, Overdamped) {
  // Low speed, a light yaw inertia: two real roots.
  const VehicleParams p = Car(1300, 1200, 1.2, 2.6);
  const Figures f = Compare("overdamped", p, 100000, 110000, 8, 0.02, kDt);
  EXPECT_GT(f.zeta_cf, 1.0);
  EXPECT_NEAR(f.gain_cf, 2.9642, 5e-4);
  EXPECT_NEAR(f.wn_cf, 27.8051, 5e-4);
  EXPECT_NEAR(f.zeta_cf, 1.0367, 5e-4);
  ExpectClose(f);
}

// Seed 004 §5: m 950 kg, I 1200 kg m^2, L 2.7 m, C_f 1066 N/deg, C_r 900 N/deg, 80 mph,
// delta 0.4 rad; the CG by the 65/35 weight split (a = 0.35 L), not the sheet's a = 1.9 m.
TEST(SingleTrackClosedForm, Seed004Section5) {
  const double deg = 3.14159265358979323846 / 180;
  const double Cf = 1066 / deg, Cr = 900 / deg, V = 80 * 0.44704, L = 2.7;
  const VehicleParams p = Car(950, 1200, 0.35 * L, L);
  const Figures f = Compare("seed 004 (65/35 split)", p, Cf, Cr, V, 0.4, kDt);
  ExpectClose(f);
  // The figures the note reports beside the seed's (r_inf 1.697 rad/s, omega_n 7.012 rad/s,
  // zeta 0.599 on the under-damped sheet), at the figure they are quoted to.
  EXPECT_NEAR(0.4 * f.gain_cf, 1.9374, 5e-4);
  EXPECT_NEAR(f.wn_cf, 6.5623, 5e-4);
  EXPECT_NEAR(f.zeta_cf, 0.6314, 5e-4);
  // With the sheet's own a = 1.9 m the car is oversteered beyond its critical speed: no steady
  // state, one root positive.
  const LinearBicycle sheet{950, 1200, 1.9, 0.8, Cf, Cr, V};
  std::printf("seed 004 with a = 1.9 m: K %.4e s^2/m, det A %.3f (< 0: divergent)\n", sheet.K(), sheet.det());
  EXPECT_LT(sheet.det(), 0);
  EXPECT_NEAR(sheet.K(), -8.36e-3, 5e-6);  // docs/vehicle.md's K = -8.36e-3 s^2/m
  // The sheet's Y_r/V = -74 794 is -(a C_f - b C_r) with a = 1.9 m, not divided by V; its
  // N_beta = 40 102 is a C_f - b C_r neither with a = 1.9 m nor with the 65/35 split.
  EXPECT_NEAR(-(1.9 * Cf - 0.8 * Cr), -74794, 1);
  EXPECT_GT(std::fabs((1.9 * Cf - 0.8 * Cr) - 40102), 1000);
  EXPECT_GT(std::fabs((0.35 * L * Cf - 0.65 * L * Cr) - 40102), 1000);
}

TEST(SingleTrack, StepDoesNotAllocate) {
  SingleTrack st;
  SingleTrackConfig c;
  ASSERT_EQ(st.Configure(Car(1300, 1950, 1.04, 2.6), LinearTyre(5e4), LinearTyre(5e4), c, Dt{}), Status::kOk);
  const rtire::test::AllocGuard guard;
  for (int i = 0; i < 1000; ++i) (void)st.Step(SingleTrackInput{0.01, 0.5});
  EXPECT_EQ(guard.allocations(), 0);
  EXPECT_GT(st.state().yaw_rate_radps, 0);
}

TEST(SingleTrack, NonFiniteInputGivesFiniteState) {
  SingleTrack st;
  ASSERT_EQ(st.Configure(Car(1300, 1950, 1.04, 2.6), LinearTyre(5e4), LinearTyre(5e4), SingleTrackConfig{}, Dt{}),
            Status::kOk);
  for (int i = 0; i < 100; ++i) (void)st.Step(SingleTrackInput{std::nan(""), std::numeric_limits<double>::infinity()});
  EXPECT_TRUE(std::isfinite(st.state().vy_mps));
  EXPECT_EQ(st.state().yaw_rate_radps, 0.0);
}

}  // namespace
}  // namespace rtire::vehicle
