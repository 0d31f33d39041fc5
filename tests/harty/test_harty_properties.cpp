// Properties of the Harty law that can fail: finiteness for any input, friction bound, odd
// symmetry, continuity at every branch switch except the original's one jump (Q6), direction.
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "rtire/laws/harty.h"
#include "support/csv.h"
#include "support/tyres.h"

namespace rtire::test {
namespace {

harty::Params LoadDefault(const char* name) {
  const auto t = LoadTyreFile(std::string(RTIRE_SOURCE_DIR) + "/data/tyres/" + name);
  EXPECT_EQ(t->status, Status::kOk) << name << ": " << t->load.message;
  return t->model.harty;
}

SlipInput Slip(double Fz, double kappa, double alpha, double gamma, double vx = 10.0) {
  SlipInput in;
  in.Fz_N = Fz;
  in.kappa = kappa;
  in.alpha_rad = alpha;
  in.gamma_rad = gamma;
  in.vx_mps = vx;
  return MakeSteadyState(in);
}

bool AllFinite(const ForceOutput& o) {
  return std::isfinite(o.Fx_N) && std::isfinite(o.Fy_N) && std::isfinite(o.Fz_N) &&
         std::isfinite(o.Mx_Nm) && std::isfinite(o.My_Nm) && std::isfinite(o.Mz_Nm);
}

class HartyProps : public ::testing::TestWithParam<const char*> {
 protected:
  harty::Prepared p = harty::Prepare(LoadDefault(GetParam()));  // the law evaluates a Prepared
};

TEST_P(HartyProps, FiniteForAnyInputAndFlagsBadInput) {
  std::mt19937_64 rng(12345);
  const double specials[] = {std::numeric_limits<double>::quiet_NaN(),
                             std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity(), 1e300, -1e300, 0.0, -0.0,
                             std::numeric_limits<double>::denorm_min()};
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    SlipInput in = Slip(6000.0 * (u(rng) + 1.0), 2.0 * u(rng), 1.6 * u(rng), 1.6 * u(rng), 50.0 * u(rng));
    in.mu_road = 1.0 + u(rng);
    in.kappa_t = 2.0 * u(rng);
    in.alpha_t_rad = 1.6 * u(rng);
    const bool inject = i % 4 == 0;
    if (inject) {
      double* fields[] = {&in.Fz_N, &in.kappa, &in.alpha_rad, &in.gamma_rad, &in.vx_mps,
                          &in.mu_road, &in.kappa_t, &in.alpha_t_rad};
      *fields[static_cast<std::size_t>(i / 4) % 8] = specials[static_cast<std::size_t>(i / 32) % 8];
    }
    const ForceOutput o = harty::Evaluate(p, in);
    ASSERT_TRUE(AllFinite(o)) << "iteration " << i;
    if (!std::isfinite(in.Fz_N) || !std::isfinite(in.kappa) || !std::isfinite(in.alpha_rad) ||
        !std::isfinite(in.mu_road)) {
      EXPECT_TRUE(o.health.Has(Health::kNonFiniteInput)) << i;
    }
    if ((std::isfinite(in.Fz_N) && std::abs(in.Fz_N) > 1e299) ||
        (std::isfinite(in.kappa) && std::abs(in.kappa) > 1e299)) {
      EXPECT_TRUE(o.health.Has(Health::kInputClamped)) << i;
    }
  }
}

TEST_P(HartyProps, FrictionBound) {
  // THEN the horizontal force never exceeds mu_max * mu_road * Fz * max(1, B) (ellipse axes).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const double Fz = 8000.0 * (u(rng) + 1.0) / 2.0;
    const SlipInput in = Slip(Fz, 1.5 * u(rng), 1.5 * u(rng), 1.2 * u(rng));
    const ForceOutput o = harty::Evaluate(p, in);
    const double B = std::max(1.0, p.B0 + (Fz - p.Fr_N) * p.kB_pN);
    const double bound = p.mu_max * Fz * B * (1.0 + 1e-12);
    ASSERT_LE(std::hypot(o.Fx_N, o.Fy_N), bound) << i;
  }
}

TEST_P(HartyProps, OddInSlipAngleAtZeroCamber) {
  for (const double Fz : {500.0, 2000.0, 5000.0}) {
    for (const double kappa : {0.0, 0.05, -0.3, 0.7}) {
      for (double a = 0.001; a < 1.4; a *= 1.7) {
        const ForceOutput pos = harty::Evaluate(p, Slip(Fz, kappa, a, 0.0));
        const ForceOutput neg = harty::Evaluate(p, Slip(Fz, kappa, -a, 0.0));
        EXPECT_EQ(neg.Fy_N, -pos.Fy_N);
        EXPECT_EQ(neg.Mz_Nm, -pos.Mz_Nm);
        EXPECT_EQ(neg.Fx_N, pos.Fx_N);
        EXPECT_LT(pos.Fy_N, 0.0) << "ISO: positive slip angle gives negative side force";
      }
    }
  }
}

TEST_P(HartyProps, OddInCamberAtZeroSlipAngle) {
  for (double g = 0.001; g < 1.5; g *= 1.5) {
    const ForceOutput pos = harty::Evaluate(p, Slip(2000.0, 0.0, 0.0, g));
    const ForceOutput neg = harty::Evaluate(p, Slip(2000.0, 0.0, 0.0, -g));
    EXPECT_EQ(neg.Fy_N, -pos.Fy_N);
    EXPECT_EQ(neg.Mx_Nm, -pos.Mx_Nm);
    EXPECT_LT(pos.Fy_N, 0.0) << "positive inclination gives camber thrust to -y";
  }
}

// Checks |f(x0 - h) - f(x0 + h)| is small (continuity across a switch at x0).
template <typename F>
void ExpectContinuous(F f, double x0, double scale, const char* what) {
  for (const double h : {1e-7, 1e-9}) {
    const double lo = f(x0 - h), hi = f(x0 + h);
    EXPECT_NEAR(lo, hi, 1e-4 * scale) << what << " at " << x0 << " h=" << h;
  }
}

TEST_P(HartyProps, ContinuousAcrossEveryBranchSwitch) {
  const double Fz = 1500.0;
  const double scale = p.mu_max * Fz;
  // |s| = s_c (longitudinal plateau).
  ExpectContinuous([&](double k) { return harty::Evaluate(p, Slip(Fz, k, 0.0, 0.0)).Fx_N; },
                   p.sc_pct / 100.0, scale, "Fx at s_c");
  // |a| = alpha_c (lateral plateau, trail to zero).
  const double ac = p.alpha_c_deg / harty::kDegPerRad;
  ExpectContinuous([&](double a) { return harty::Evaluate(p, Slip(Fz, 0.0, a, 0.0)).Fy_N; }, ac,
                   scale, "Fy at alpha_c");
  ExpectContinuous([&](double a) { return harty::Evaluate(p, Slip(Fz, 0.0, a, 0.0)).Mz_Nm; }, ac,
                   scale * p.R0_m, "Mz at alpha_c");
  // gamma = gamma_c (camber clip onset) at zero slip: mu = mu_max.
  const double gc = std::atan(p.T * p.mu_max / p.Cgamma);
  ExpectContinuous([&](double g) { return harty::Evaluate(p, Slip(Fz, 0.0, 0.0, g)).Fy_N; }, gc,
                   scale, "Fy at gamma_c");
  // |e| = w/2 (contact-shift clip).
  const double ge = 1.0 / (2.0 * (p.Cmx - 1.0));
  ExpectContinuous([&](double g) { return harty::Evaluate(p, Slip(Fz, 0.1, 0.0, g)).Mx_Nm; }, ge,
                   scale * p.width_m, "Mx at e = w/2");
  ExpectContinuous([&](double g) { return harty::Evaluate(p, Slip(Fz, 0.1, 0.0, g)).Mz_Nm; }, ge,
                   scale * p.width_m, "Mz at e = w/2");
  // Deep-slip blend ends |s| = 50 % and 100 % inside the saturated region (alpha = 10 deg).
  for (const double k : {0.5, 1.0}) {
    ExpectContinuous([&](double x) { return harty::Evaluate(p, Slip(Fz, x, 0.1745, 0.0)).Fx_N; },
                     k, scale, "Fx at deep-slip blend end");
    ExpectContinuous([&](double x) { return harty::Evaluate(p, Slip(Fz, x, 0.1745, 0.0)).Fy_N; },
                     k, scale, "Fy at deep-slip blend end");
  }
}

TEST_P(HartyProps, EllipseBoundaryContinuousBelowHalfSlipAndJumpsAbove) {
  const double Fz = 1000.0;
  // Find the alpha where Phi = 1 at kappa by bisection on the saturation flag.
  auto crossing = [&](double kappa) {
    double lo = 0.0, hi = 0.3;
    for (int i = 0; i < 80; ++i) {
      const double mid = 0.5 * (lo + hi);
      (harty::Evaluate(p, Slip(Fz, kappa, mid, 0.0)).health.Has(Health::kSaturated) ? hi : lo) = mid;
    }
    return 0.5 * (lo + hi);
  };
  // |s| <= 50 %: the projection is continuous at Phi = 1.
  const double a1 = crossing(0.3);
  const ForceOutput in1 = harty::Evaluate(p, Slip(Fz, 0.3, a1 - 1e-9, 0.0));
  const ForceOutput out1 = harty::Evaluate(p, Slip(Fz, 0.3, a1 + 1e-9, 0.0));
  EXPECT_NEAR(in1.Fy_N, out1.Fy_N, 1e-3);
  EXPECT_NEAR(in1.Fx_N, out1.Fx_N, 1e-3);
  // |s| > 50 %: the original's documented jump (Q6) is kept, faithful to the reference.
  const double a2 = crossing(0.8);
  const ForceOutput in2 = harty::Evaluate(p, Slip(Fz, 0.8, a2 - 1e-9, 0.0));
  const ForceOutput out2 = harty::Evaluate(p, Slip(Fz, 0.8, a2 + 1e-9, 0.0));
  EXPECT_GT(std::abs(in2.Fy_N - out2.Fy_N), 1.0) << "Q6 jump expected at kappa = 0.8";
}

TEST_P(HartyProps, ReverseFlipsFxAndMyOnly) {
  // The mirrored motion: V_x and V_sx reversed, so the ISO slip -V_sx/|V_x| changes sign and the
  // original's running-direction slip -V_sx/V_x (formed inside) is the same both ways.
  for (const double kappa : {-0.5, -0.1, 0.0, 0.1, 0.5}) {
    for (const double alpha : {-0.2, 0.0, 0.05, 0.3}) {
      for (const double gamma : {-0.3, 0.0, 0.2}) {
        const ForceOutput f = harty::Evaluate(p, Slip(3000.0, kappa, alpha, gamma, 10.0));
        const ForceOutput r = harty::Evaluate(p, Slip(3000.0, -kappa, alpha, gamma, -10.0));
        EXPECT_EQ(r.Fx_N, -f.Fx_N);
        EXPECT_EQ(r.My_Nm, -f.My_Nm);
        EXPECT_EQ(r.Fy_N, f.Fy_N);
        EXPECT_EQ(r.Mx_Nm, f.Mx_Nm);
        EXPECT_EQ(r.Mz_Nm, f.Mz_Nm) << "Q32: the -F_X e steer term uses the unflipped force";
        EXPECT_LT(f.My_Nm, 0.0) << "rolling resistance opposes forward rolling";
        EXPECT_GT(r.My_Nm, 0.0) << "and reverse rolling";
      }
    }
  }
}

TEST_P(HartyProps, HandComputedPureSlipValues) {
  // Pure longitudinal below s_c: Fx = mu |Fz| (1 - exp(-Ax |s| / s_c)), mu from combined slip.
  const double Fz = 2000.0, kappa = 0.05;
  const double mu = p.mu_max + (p.mu_min - p.mu_max) * kappa;
  const double fx = mu * Fz * (1.0 - std::exp(-p.Ax * 5.0 / p.sc_pct));
  EXPECT_NEAR(harty::Evaluate(p, Slip(Fz, kappa, 0.0, 0.0)).Fx_N, fx, 1e-9 * fx);
  // Rolling resistance M_y = -c_rr Fz forward.
  EXPECT_DOUBLE_EQ(harty::Evaluate(p, Slip(Fz, 0.0, 0.0, 0.0)).My_Nm, -p.crr_m * Fz);
  // Camber below onset: Fy = -Fz Cgamma tan(gamma) (ISO).
  const double g = 0.05;
  EXPECT_NEAR(harty::Evaluate(p, Slip(Fz, 0.0, 0.0, g)).Fy_N, -Fz * p.Cgamma * std::tan(g), 1e-9 * Fz);
  // Vertical law with damping, never tensile.
  EXPECT_DOUBLE_EQ(harty::VerticalForce(p, 0.01, 0.1), p.Kz_Npm * 0.01 + p.Cz_Nspm * 0.1);
  EXPECT_EQ(harty::VerticalForce(p, 0.001, -100.0), 0.0);
}

INSTANTIATE_TEST_SUITE_P(DefaultTyres, HartyProps, ::testing::Values("harty_tg2.tir", "harty_car.tir"),
                         [](const ::testing::TestParamInfo<const char*>& param_info) {
                           return std::string(param_info.param).substr(6, 3);
                         });

}  // namespace
}  // namespace rtire::test
