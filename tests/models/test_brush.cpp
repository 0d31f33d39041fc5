// Brush model (models.md §5): analytic single-row formulas against hand values, against each
// other (closed forms vs the exact piecewise solution), and against the numerical
// tread-element model (the oracle) within 1e-3 mu F_z in every regime; convergence of the
// numerical model; continuity at the adhesion limits and spin regime switches; signs of
// camber and turn slip; reverse running as the antiphase mirror (1 + kappa and the turn slip in
// the running direction), continuity through standstill; the contact-width spin moment.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "laws_support.h"
#include "rtire/laws/brush.h"
#include "support/alloc_guard.h"

namespace rtire::test {
namespace {

// A single-row brush with fixed contact (a = 0.1 m): theta and p are easy to set exactly.
brush::Params SingleRow(brush::Solver solver = brush::Solver::kAnalytic, int elements = 2000) {
  brush::Params p;
  p.R0_m = 0.3;
  p.width_m = 0.2;
  p.Kz_Npm = 2e5;
  p.cpx_Npm2 = 2e6;
  p.cpy_Npm2 = 2e6;
  p.mu = 1.0;
  p.a_m = 0.1;
  p.b_m = 0.08;
  p.solver = solver;
  p.elements = elements;
  p.rows = 1;
  return p;
}

constexpr double kFz = 4000.0;
// theta = 2 c a²/(3 mu F_z) = 2*2e6*0.01/(3*4000) = 10/3
constexpr double kTheta = 2.0 * 2e6 * 0.01 / (3.0 * kFz);

brush::NumericalResult Num(const brush::Params& p, double sx, double sy, double sphi, int n,
                           int rows = 1) {
  brush::TheoreticalSlip s;
  s.sx = sx;
  s.sy = sy;
  s.sphi_1pm = sphi;
  return brush::Numerical(p, kFz, p.mu, p.a_m, p.b_m, s, n, rows);
}

TEST(BrushAnalytic, PureSlipHandValues) {
  // lambda = 0.5: f = 1 - 0.5^3 = 0.875, m = 0.5 * 0.5^3 = 0.0625
  const brush::Normalized h = brush::PureSlip(0.5);
  EXPECT_DOUBLE_EQ(h.fy, 0.875);
  EXPECT_DOUBLE_EQ(h.mz, 0.0625);
  EXPECT_FALSE(h.full_sliding);
  // small slip: f = 3 lambda (C_Falpha = 3 theta mu F_z = 2 c a²)
  EXPECT_NEAR(brush::PureSlip(1e-6).fy, 3e-6, 1e-11);
  const brush::Normalized s = brush::PureSlip(1.0);
  EXPECT_EQ(s.fy, 1.0);
  EXPECT_EQ(s.mz, 0.0);
  EXPECT_TRUE(s.full_sliding);
}

TEST(BrushAnalytic, PureSpinHandValues) {
  // full adhesion: f = p; p = 3: f = sqrt(2/4), m = 3/8 * 2/4
  EXPECT_DOUBLE_EQ(brush::PureSpin(0.4).fy, 0.4);
  EXPECT_DOUBLE_EQ(brush::PureSpin(0.4).mz, 0.0);
  EXPECT_NEAR(brush::PureSpin(3.0).fy, std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(brush::PureSpin(3.0).mz, 0.1875, 1e-15);
  EXPECT_NEAR(brush::PureSpin(-3.0).mz, -0.1875, 1e-15);
  // spin -> infinity: F_y -> 0, M_z -> 3/8 mu F_z a (3.71)
  EXPECT_NEAR(brush::PureSpin(1e9).fy, 0.0, 1e-4);
  EXPECT_NEAR(brush::PureSpin(1e9).mz, 0.375, 1e-8);
}

TEST(BrushAnalytic, ClosedFormsEqualTheExactPiecewiseSolution) {
  // GIVEN the single-row lateral problem WHEN solved by the closed forms (pure slip, pure spin,
  // small spin with side slip) and by the piecewise integration THEN they agree to 1e-9
  for (double s = -1.4; s <= 1.4; s += 0.05) {
    const brush::Normalized a = brush::CombinedSlip(0.0, s);
    const brush::Normalized b = brush::SingleRowLateral(s, 0.0);
    EXPECT_NEAR(a.fy, b.fy, 1e-9) << s;
    EXPECT_NEAR(a.mz, b.mz, 1e-9) << s;
  }
  for (double p = -6.0; p <= 6.0; p += 0.125) {
    const brush::Normalized a = brush::PureSpin(p);
    const brush::Normalized b = brush::SingleRowLateral(0.0, p);
    EXPECT_NEAR(a.fy, b.fy, 1e-9) << p;
    EXPECT_NEAR(a.mz, b.mz, 1e-9) << p;
  }
  for (double p = -0.95; p <= 0.95; p += 0.05)
    for (double s = -2.0; s <= 2.0; s += 0.04) {
      const brush::Normalized a = brush::SmallSpinSideSlip(s, p);
      const brush::Normalized b = brush::SingleRowLateral(s, p);
      EXPECT_NEAR(a.fy, b.fy, 1e-9) << s << " " << p;
      EXPECT_NEAR(a.mz, b.mz, 1e-9) << s << " " << p;
    }
}

struct Regime {
  const char* name;
  double sx, sy, sphi;  // theoretical slips (sphi in 1/m)
};

// p = theta a sphi, s = theta sy; theta = 10/3, a = 0.1: sphi = 3 p.
const Regime kRegimes[] = {
    {"adhesion_side", 0.0, 0.05, 0.0},       // theta sigma = 0.167
    {"partial_side", 0.0, 0.2, 0.0},         // 0.667
    {"full_side", 0.0, 0.5, 0.0},            // full sliding
    {"partial_long", 0.15, 0.0, 0.0},
    {"partial_combined", 0.1, -0.12, 0.0},
    {"full_combined", -0.4, 0.3, 0.0},
    {"spin_adhesion", 0.0, 0.0, 1.5},        // p = 0.5: full adhesion
    {"spin_large", 0.0, 0.0, 9.0},           // p = 3: two sliding zones
    {"spin_huge", 0.0, 0.0, -60.0},          // p = -20
    {"small_spin_same_sign", 0.0, 0.1, -1.8},   // p = -0.6, s = 0.33
    {"small_spin_opposite", 0.0, -0.1, -1.8},   // p = -0.6, s = -0.33
    {"small_spin_full", 0.0, 0.4, 2.1},         // s* >= 1
    {"large_spin_small_slip", 0.0, 0.06, 7.5},  // p = 2.5, s = 0.2
    {"large_spin_opposite", 0.0, -0.15, 7.5},   // p = 2.5, s = -0.5
    {"large_spin_large_slip", 0.0, 0.6, -12.0}, // p = -4, s = 2
};

class BrushRegime : public ::testing::TestWithParam<Regime> {};

// The analytic solution of a regime, in N and N m.
void Analytic(const Regime& r, double& Fx, double& Fy, double& Mz) {
  const double s = kTheta * r.sy, p = kTheta * 0.1 * r.sphi;
  brush::Normalized n;
  if (r.sphi == 0.0) n = brush::CombinedSlip(kTheta * r.sx, s);
  else if (s == 0.0) n = brush::PureSpin(p);
  else if (std::abs(p) < 1.0) n = brush::SmallSpinSideSlip(s, p);
  else n = brush::SingleRowLateral(s, p);
  Fx = kFz * n.fx;
  Fy = kFz * n.fy;
  Mz = kFz * 0.1 * n.mz;
}

TEST_P(BrushRegime, AnalyticMatchesNumericalWithin1e3MuFz) {
  const Regime& r = GetParam();
  double Fx, Fy, Mz;
  Analytic(r, Fx, Fy, Mz);
  const brush::NumericalResult n = Num(SingleRow(), r.sx, r.sy, r.sphi, 2000);
  const double tol = 1e-3 * kFz;
  EXPECT_NEAR(n.Fx_N, Fx, tol);
  EXPECT_NEAR(n.Fy_N, Fy, tol);
  EXPECT_NEAR(n.Mz_Nm, Mz, tol * 0.1) << "moment tolerance 1e-3 mu F_z a";
  // and already at the default files' 100 elements per row
  const brush::NumericalResult c = Num(SingleRow(), r.sx, r.sy, r.sphi, 100);
  EXPECT_NEAR(c.Fx_N, Fx, tol);
  EXPECT_NEAR(c.Fy_N, Fy, tol);
  EXPECT_NEAR(c.Mz_Nm, Mz, tol * 0.1);
}

TEST_P(BrushRegime, NumericalConvergesAsElementsGrow) {
  const Regime& r = GetParam();
  double Fx, Fy, Mz;
  Analytic(r, Fx, Fy, Mz);
  double prev = 1e30;
  for (int n : {25, 100, 400, 1600}) {
    const brush::NumericalResult q = Num(SingleRow(), r.sx, r.sy, r.sphi, n);
    const double err = std::abs(q.Fx_N - Fx) + std::abs(q.Fy_N - Fy) + std::abs(q.Mz_Nm - Mz) / 0.1;
    // monotone until the error reaches the rounding floor of the sums (~1e-6 mu F_z)
    EXPECT_TRUE(err <= prev * 1.05 || err < 1e-5 * kFz) << n << " elements: " << err << " after " << prev;
    prev = err;
  }
  EXPECT_LT(prev, 2e-4 * kFz) << "1600 elements";
}

INSTANTIATE_TEST_SUITE_P(Regimes, BrushRegime, ::testing::ValuesIn(kRegimes),
                         [](const ::testing::TestParamInfo<Regime>& i) { return std::string(i.param.name); });

TEST(BrushNumerical, WorstErrorOverTheRegimesAtEachElementCountIsTheDocumentedOne) {
  // GIVEN the 15 regimes and the analytic solution of each
  // WHEN the numerical model runs with 25 to 2000 elements
  // THEN the worst error over the regimes (F_x, F_y in mu F_z, M_z in mu F_z a) is the one
  // docs/models.md §5.2 gives, asserted within 25 % of its figure
  struct Count {
    int elements;
    double documented;
  };
  const Count kCounts[] = {{25, 2.8e-3}, {50, 1.8e-3}, {100, 2.1e-4}, {200, 1.4e-4},
                           {400, 2.7e-5}, {1000, 4.0e-6}, {2000, 7.0e-7}};
  for (const Count& c : kCounts) {
    double worst = 0;
    for (const Regime& r : kRegimes) {
      double Fx, Fy, Mz;
      Analytic(r, Fx, Fy, Mz);
      const brush::NumericalResult q = Num(SingleRow(), r.sx, r.sy, r.sphi, c.elements);
      worst = std::max({worst, std::abs(q.Fx_N - Fx) / kFz, std::abs(q.Fy_N - Fy) / kFz,
                        std::abs(q.Mz_Nm - Mz) / (kFz * 0.1)});
    }
    std::printf("%4d elements: worst error %.2e (documented %.1e)\n", c.elements, worst, c.documented);
    EXPECT_LE(worst, 1.25 * c.documented) << c.elements << " elements";
  }
}

TEST(BrushAnalytic, ContinuousAtTheAdhesionLimitAndSpinSwitches) {
  const double e = 1e-9;
  // pure slip at lambda = 1
  EXPECT_NEAR(brush::PureSlip(1 - e).fy, brush::PureSlip(1 + e).fy, 1e-8);
  EXPECT_NEAR(brush::PureSlip(1 - e).mz, brush::PureSlip(1 + e).mz, 1e-8);
  // pure spin at |p| = 1 (phi_sl = 1/(a theta))
  EXPECT_NEAR(brush::PureSpin(1 - e).fy, brush::PureSpin(1 + e).fy, 1e-8);
  EXPECT_NEAR(brush::PureSpin(1 - e).mz, brush::PureSpin(1 + e).mz, 1e-8);
  // small <-> large spin with side slip at |p| = 1 (the switch Evaluate makes)
  for (double s : {-0.8, -0.3, -0.05, 0.05, 0.3, 0.8, 1.5}) {
    const brush::Normalized a = brush::SmallSpinSideSlip(s, 1 - e);
    const brush::Normalized b = brush::SingleRowLateral(s, 1 + e);
    EXPECT_NEAR(a.fy, b.fy, 1e-6) << s;
    EXPECT_NEAR(a.mz, b.mz, 1e-6) << s;
  }
  // small spin: full sliding threshold s* = 1
  for (double p : {-0.5, 0.0, 0.5}) {
    const double s1 = 1.0 + p;  // s > 0: q = 1 + p
    EXPECT_NEAR(brush::SmallSpinSideSlip(s1 * (1 - e), p).fy, brush::SmallSpinSideSlip(s1 * (1 + e), p).fy, 1e-7);
    EXPECT_NEAR(brush::SmallSpinSideSlip(s1 * (1 - e), p).mz, brush::SmallSpinSideSlip(s1 * (1 + e), p).mz, 1e-7);
  }
  // large spin: scan s finely, no jumps between regimes (two zones <-> one zone)
  for (double p : {-3.0, 1.5, 2.5, 6.0}) {
    brush::Normalized last = brush::SingleRowLateral(-3.0, p);
    for (double s = -3.0; s <= 3.0; s += 1e-4) {
      const brush::Normalized n = brush::SingleRowLateral(s, p);
      ASSERT_NEAR(n.fy, last.fy, 2e-3) << s << " " << p;
      ASSERT_NEAR(n.mz, last.mz, 2e-3) << s << " " << p;
      last = n;
    }
  }
}

TEST(BrushEvaluate, AnalyticEqualsFormulasAndNumericalSolverAgrees) {
  // GIVEN the same tyre with each solver WHEN evaluated through the law THEN they agree
  const brush::Params pa = SingleRow(brush::Solver::kAnalytic);
  const brush::Params pn = SingleRow(brush::Solver::kNumerical, 2000);
  for (double k : {-0.2, 0.0, 0.08})
    for (double a : {-0.3, -0.02, 0.0, 0.05, 0.6})
      for (double g : {0.0, 0.05})
        for (double ph : {0.0, -2.0}) {
          const ForceOutput A = brush::Evaluate(pa, Slip(kFz, k, a, g, ph));
          const ForceOutput N = brush::Evaluate(pn, Slip(kFz, k, a, g, ph));
          EXPECT_NEAR(A.Fx_N, N.Fx_N, 1e-3 * kFz) << k << " " << a << " " << g << " " << ph;
          EXPECT_NEAR(A.Fy_N, N.Fy_N, 1e-3 * kFz) << k << " " << a << " " << g << " " << ph;
          EXPECT_NEAR(A.Mz_Nm, N.Mz_Nm, 1e-3 * kFz * 0.1) << k << " " << a << " " << g << " " << ph;
        }
  // hand value through Evaluate: kappa = 0, tan alpha = 0.1: theta sigma = 1/3
  const ForceOutput o = brush::Evaluate(pa, Slip(kFz, 0.0, std::atan(0.1)));
  const double l = kTheta * 0.1;
  EXPECT_NEAR(o.Fy_N, -kFz * (3 * l - 3 * l * l + l * l * l), 1e-9);
  EXPECT_NEAR(o.Mz_Nm, kFz * 0.1 * l * std::pow(1 - l, 3), 1e-9);
  EXPECT_NEAR(o.extras.Kya_Nprad, -2 * 2e6 * 0.01, 1e-6);
}

TEST(BrushEvaluate, CamberAndTurnSlipSignsInIso) {
  // gamma > 0 (top to -y): camber thrust to -y and a moment turning the wheel to -y (M_z < 0)
  brush::Params p = SingleRow(brush::Solver::kNumerical, 400);
  p.rows = 2;
  const ForceOutput c = brush::Evaluate(p, Slip(kFz, 0.0, 0.0, 0.05));
  EXPECT_LT(c.Fy_N, 0.0);
  EXPECT_LT(c.Mz_Nm, 0.0);
  // turning left (psi_dot > 0, phi_t = -psi_dot/V < 0): force away from the centre (-y) and a
  // moment against the turn (M_z < 0)
  const ForceOutput t = brush::Evaluate(p, Slip(kFz, 0.0, 0.0, 0.0, -0.5));
  EXPECT_LT(t.Fy_N, 0.0);
  EXPECT_LT(t.Mz_Nm, 0.0);
  // camber and turn slip cancel when (1 - eps) sin(gamma)/R_e = phi_t (turning right)
  const double Re = c.extras.Re_m;
  const ForceOutput z = brush::Evaluate(p, Slip(kFz, 0.0, 0.0, 0.05, std::sin(0.05) / Re));
  EXPECT_NEAR(z.Fy_N, 0.0, 1e-9 * kFz);
  EXPECT_NEAR(z.Mz_Nm, 0.0, 1e-9 * kFz);
}

// A rolling state given by its running-direction slip kappa_r = -V_sx/V_x (-1: locked) at
// speed V (> 0 forward, < 0 reverse): the ISO input the runtime forms (kappa = -V_sx/|V_x|).
SlipInput Running(double kappa_r, double V, double alpha, double gamma, double phit, double Re) {
  SlipInput in = Slip(kFz, V > 0 ? kappa_r : -kappa_r, alpha, gamma, phit);
  in.vx_mps = V;
  in.omega_radps = V * (1.0 + kappa_r) / Re;
  in.omega_given = true;
  return in;
}

TEST(BrushEvaluate, ReverseRunningIsTheAntiphaseMirrorOfForward) {
  // GIVEN a forward state (kappa_r, alpha, gamma, phi_t) at +20 m/s and its antiphase mirror at
  // -20 m/s (half a turn about z: ISO kappa, alpha, gamma change sign; kappa_r and the yaw rate,
  // so phi_t = -psi_dot/|V_x|, do not), for each solver (single row; two numerical rows)
  brush::Params two_rows = SingleRow(brush::Solver::kNumerical, 200);
  two_rows.rows = 2;
  two_rows.eps_gamma = 0.5;
  for (const brush::Params& p : {SingleRow(brush::Solver::kAnalytic), two_rows}) {
    const double Re = brush::Evaluate(p, Slip(kFz, 0, 0)).extras.Re_m;
    for (double k : {-1.0, -0.3, -0.02, 0.0, 0.01, 0.1, 1.0})
      for (double a : {0.0, 0.01, -0.1})
        for (double g : {0.0, 0.04})
          for (double ph : {0.0, -0.8, 3.0}) {
            const ForceOutput f = brush::Evaluate(p, Running(k, 20.0, a, g, ph, Re));
            const ForceOutput r = brush::Evaluate(p, Running(k, -20.0, -a, -g, ph, Re));
            // THEN F_x, F_y, M_y and M_z (the forward-running moment) change sign, F_z does not
            const double tol = 1e-12 * kFz;
            EXPECT_NEAR(r.Fx_N, -f.Fx_N, tol) << k << " " << a << " " << g << " " << ph;
            EXPECT_NEAR(r.Fy_N, -f.Fy_N, tol) << k << " " << a << " " << g << " " << ph;
            EXPECT_NEAR(r.Mz_Nm, -f.Mz_Nm, tol * 0.1) << k << " " << a << " " << g << " " << ph;
            EXPECT_NEAR(r.My_Nm, -f.My_Nm, tol * 0.1) << k << " " << a << " " << g << " " << ph;
            EXPECT_EQ(r.Fz_N, f.Fz_N);
            EXPECT_EQ(r.health.Has(Health::kSaturated), f.health.Has(Health::kSaturated));
          }
  }
}

TEST(BrushEvaluate, LockedWheelSlidesFullyInBothRunningDirections) {
  // GIVEN a soft tread (theta = 1/3: driving at kappa_r = +1 does not saturate)
  brush::Params p = SingleRow(brush::Solver::kAnalytic);
  p.cpx_Npm2 = p.cpy_Npm2 = 2e5;
  const double Re = brush::Evaluate(p, Slip(kFz, 0, 0)).extras.Re_m;
  for (double V : {20.0, -20.0}) {
    // WHEN the wheel is locked (omega = 0: kappa_r = -1, ISO kappa = -sign(V_x))
    const SlipInput in = Running(-1.0, V, 0.0, 0.0, 0.0, Re);
    ASSERT_EQ(in.omega_radps, 0.0);
    const ForceOutput o = brush::Evaluate(p, in);
    // THEN every element slides: mu F_z against the motion, flagged saturated
    EXPECT_TRUE(o.health.Has(Health::kSaturated)) << V;
    EXPECT_NEAR(o.Fx_N, -std::copysign(kFz, V), 1e-9 * kFz) << V;
    const brush::TheoreticalSlip s = brush::Slips(p, in, Re);
    EXPECT_GT(std::abs(s.sx), 1e5) << V << ": 1 + kappa_r floored, not " << s.sx;
    // AND driving at kappa_r = +1 (the wheel spins at twice the rolling speed) gives
    // sigma_x = 1/2 in the direction of travel, the brush's drive/brake asymmetry, both ways
    const ForceOutput d = brush::Evaluate(p, Running(1.0, V, 0.0, 0.0, 0.0, Re));
    const double l = 0.5 / 3.0;  // theta sigma_x
    EXPECT_NEAR(d.Fx_N, std::copysign(kFz * (3 * l - 3 * l * l + l * l * l), V), 1e-9 * kFz) << V;
    EXPECT_FALSE(d.health.Has(Health::kSaturated)) << V;
  }
}

TEST(BrushEvaluate, ContinuousThroughStandstillWithAHeldDeflection) {
  // GIVEN the transient slips of a held wheel (the runtime's deflection) at V_x near 0
  const brush::Params p = SingleRow(brush::Solver::kAnalytic);
  SlipInput in = Slip(kFz, -0.02, 0.01, 0.0, 0.5);
  // WHEN V_x jitters through zero THEN the force does not jump (the running direction of
  // 1 + kappa_r and of the turn slip fades out below 0.5 m/s): sigma = kappa at V_x = 0
  in.vx_mps = 1e-7;
  const ForceOutput plus = brush::Evaluate(p, in);
  in.vx_mps = -1e-7;
  const ForceOutput minus = brush::Evaluate(p, in);
  EXPECT_NEAR(plus.Fx_N, minus.Fx_N, 1e-9 * kFz);
  EXPECT_NEAR(plus.Fy_N, minus.Fy_N, 1e-9 * kFz);
  in.vx_mps = 0.0;
  const brush::TheoreticalSlip s0 = brush::Slips(p, in, 0.3);
  EXPECT_EQ(s0.sx, -0.02);
  EXPECT_EQ(s0.sphi_1pm, 0.0);
  // AND from 0.5 m/s on the slips are those of the running direction
  EXPECT_EQ(brush::RunningDirection(0.5), 1.0);
  EXPECT_EQ(brush::RunningDirection(-0.7), -1.0);
  EXPECT_EQ(brush::RunningDirection(0.0), 0.0);
  in.vx_mps = -0.5;
  EXPECT_DOUBLE_EQ(brush::Slips(p, in, 0.3).sx, -0.02 / 1.02);
  in.vx_mps = 0.5;
  EXPECT_DOUBLE_EQ(brush::Slips(p, in, 0.3).sx, -0.02 / 0.98);
}

TEST(BrushNumerical, TwoRowsGiveTheSpinMomentOfTheContactWidth) {
  // full adhesion, rows at +-b/2: M_z = sum_rows (c_px/R) 2a² sphi y² = 2 a² c_px sphi b²/4
  const brush::Params p = SingleRow(brush::Solver::kNumerical);
  const double sphi = 0.02;  // p = 0.0067: tiny spin, (almost) no sliding
  const brush::NumericalResult r = Num(p, 0.0, 0.0, sphi, 2000, 2);
  const double expect = 2.0 * 0.01 * 2e6 * sphi * 0.08 * 0.08 / 4.0;
  EXPECT_NEAR(r.Mz_Nm, expect, 0.02 * expect);
  // lateral force: C_Fphi phi = (2/3) c_py a³ sphi regardless of the rows
  EXPECT_NEAR(r.Fy_N, 2.0 / 3.0 * 2e6 * 1e-3 * sphi, 1e-3 * std::abs(r.Fy_N));
  // one row has no width moment
  EXPECT_NEAR(Num(p, 0.0, 0.0, sphi, 2000, 1).Mz_Nm, 0.0, 1e-9);
}

TEST(BrushNumerical, SelfConvergesWhereNoFormulaExists) {
  // GIVEN combined slip with camber and turn slip on two and four rows (no analytic solution)
  // WHEN the element count grows THEN the result settles (differences shrink, < 1e-3 mu F_z)
  brush::Params p = SingleRow(brush::Solver::kNumerical);
  p.cpx_Npm2 = 3e6;  // anisotropic too
  for (int rows : {2, 4})
    for (const Regime& r : {Regime{"a", 0.05, 0.08, -2.0}, Regime{"b", -0.2, -0.05, 6.0},
                            Regime{"c", 0.01, 0.3, 1.0}}) {
      const brush::NumericalResult ref = Num(p, r.sx, r.sy, r.sphi, 3200, rows);
      double prev = 1e30;
      for (int n : {50, 200, 800}) {
        const brush::NumericalResult q = Num(p, r.sx, r.sy, r.sphi, n, rows);
        const double d = std::abs(q.Fx_N - ref.Fx_N) + std::abs(q.Fy_N - ref.Fy_N) +
                         std::abs(q.Mz_Nm - ref.Mz_Nm) / 0.1;
        EXPECT_LE(d, prev * 1.05 + 1e-6 * kFz) << r.name << " rows " << rows << " n " << n;
        prev = d;
      }
      EXPECT_LT(prev, 1e-3 * kFz) << r.name << " rows " << rows;
    }
}

TEST(BrushNumerical, AnisotropicReturnMappingStaysOnTheFrictionCircle) {
  brush::Params p = SingleRow(brush::Solver::kNumerical);
  p.cpx_Npm2 = 5e6;
  for (double sx : {-0.5, -0.05, 0.02, 0.3})
    for (double sy : {-0.4, 0.0, 0.1, 1.0}) {
      const brush::NumericalResult r = Num(p, sx, sy, 1.0, 400, 3);
      EXPECT_LE(std::hypot(r.Fx_N, r.Fy_N), kFz * (1 + 1e-9));
      EXPECT_TRUE(std::isfinite(r.Mz_Nm));
    }
  // full sliding: the force opposes the sliding velocity (the slip direction)
  const brush::NumericalResult s = Num(p, 0.6, -0.8, 0.0, 400);
  EXPECT_NEAR(s.Fx_N / kFz, 0.6, 2e-2);
  EXPECT_NEAR(s.Fy_N / kFz, 0.8, 2e-2);
}

TEST(BrushNumerical, UniformPressureSingleRowIsTheElasticFoundation) {
  // The foundation law (seed 002) is the single-row brush under uniform pressure, l = 2a.
  brush::Params p = SingleRow(brush::Solver::kNumerical);
  p.pressure = brush::Pressure::kUniform;
  const double l = 0.2;
  for (double t : {0.01, 0.04, 0.05, 0.08, 0.3, 2.0}) {
    const brush::NumericalResult r = Num(p, 0.0, t, 0.0, 4000);
    const double S = 2e6 * l * l * t;
    double F, M;
    if (S <= kFz) {
      F = 0.5 * S;
      M = S * l / 12.0;
    } else {
      F = kFz - kFz * kFz / (2 * S);
      M = kFz * kFz * l / (4 * S) - kFz * kFz * kFz * l / (6 * S * S);
    }
    EXPECT_NEAR(r.Fy_N, -F, 1e-3 * kFz) << t;
    EXPECT_NEAR(r.Mz_Nm, M, 1e-3 * kFz * 0.1) << t;
  }
}

TEST(BrushNumerical, NoAllocationAtTheMaximumSize) {
  brush::Params p = SingleRow(brush::Solver::kNumerical, brush::kMaxElements);
  p.rows = brush::kMaxRows;
  const AllocGuard guard;
  const ForceOutput o = brush::Evaluate(p, Slip(kFz, 0.1, 0.1, 0.05, 0.3));
  EXPECT_EQ(guard.allocations(), 0);
  EXPECT_TRUE(AllFinite(o));
}

TEST(BrushLoad, FileOptionsAndErrors) {
  const std::string base = R"([MODEL]
PROPERTY_FILE_FORMAT = 'RTIRE_BRUSH'
SOLVER = 'NUMERICAL'
[DIMENSION]
UNLOADED_RADIUS = 300
WIDTH = 200
[UNITS]
LENGTH = 'mm'
[VERTICAL]
VERTICAL_STIFFNESS = 200
[PARAMETER]
TREAD_STIFFNESS_X = 2
TREAD_STIFFNESS_Y = 3
FRICTION = 1.1
[NUMERICAL]
ELEMENTS = 50
ROWS = 3
)";
  const auto ok = LoadTyreText(base);
  ASSERT_EQ(ok->status, Status::kOk) << ok->load.message << " " << std::string(ok->load.key);
  const brush::Params& p = ok->model.brush;
  EXPECT_DOUBLE_EQ(p.R0_m, 0.3);
  EXPECT_DOUBLE_EQ(p.Kz_Npm, 2e5);          // N/mm -> N/m
  EXPECT_DOUBLE_EQ(p.cpy_Npm2, 3e6);        // N/mm² -> N/m²
  EXPECT_DOUBLE_EQ(p.b_m, 0.1);             // default: WIDTH/2
  EXPECT_EQ(p.elements, 50);
  EXPECT_EQ(p.rows, 3);
  EXPECT_EQ(p.solver, brush::Solver::kNumerical);

  std::string bad = base;
  bad.replace(bad.find("ROWS = 3"), 8, "ROWS = 2.5");
  const auto b1 = LoadTyreText(bad);
  EXPECT_EQ(b1->status, Status::kInvalidParameter);
  EXPECT_EQ(std::string(b1->load.key), "ROWS");
  EXPECT_EQ(b1->load.line, 17);

  bad = base;
  bad.replace(bad.find("'NUMERICAL'"), 11, "'MAGIC'");
  const auto b2 = LoadTyreText(bad);
  EXPECT_EQ(b2->status, Status::kInvalidParameter);
  EXPECT_EQ(std::string(b2->load.key), "SOLVER");
  EXPECT_EQ(b2->load.line, 3);

  bad = base;
  bad.replace(bad.find("FRICTION = 1.1"), 14, "FRICTION = -1");
  const auto b3 = LoadTyreText(bad);
  EXPECT_EQ(b3->status, Status::kInvalidParameter);
  EXPECT_EQ(std::string(b3->load.key), "FRICTION");
  EXPECT_EQ(b3->load.line, 14);

  bad = base;
  bad.replace(bad.find("TREAD_STIFFNESS_Y = 3\n"), 22, "");
  const auto b4 = LoadTyreText(bad);
  EXPECT_EQ(b4->status, Status::kMissingKey);
  EXPECT_EQ(std::string(b4->load.key), "TREAD_STIFFNESS_Y");

  // ELEMENTS in [2, 4000] and ROWS in [1, 16] (docs/models.md §5.2), each at its bounds and one
  // beyond
  struct Count {
    const char* line;
    const char* key;
    bool ok;
  };
  const Count kCounts[] = {{"ELEMENTS = 2", "ELEMENTS", true},  {"ELEMENTS = 1", "ELEMENTS", false},
                           {"ELEMENTS = 4000", "ELEMENTS", true}, {"ELEMENTS = 4001", "ELEMENTS", false},
                           {"ROWS = 1", "ROWS", true},           {"ROWS = 0", "ROWS", false},
                           {"ROWS = 16", "ROWS", true},          {"ROWS = 17", "ROWS", false}};
  for (const Count& c : kCounts) {
    bad = base;
    const std::string old_line = std::string(c.key) == "ROWS" ? "ROWS = 3" : "ELEMENTS = 50";
    bad.replace(bad.find(old_line), old_line.size(), c.line);
    const auto b = LoadTyreText(bad);
    EXPECT_EQ(b->status == Status::kOk, c.ok) << c.line << ": " << b->load.message;
    if (!c.ok) {
      EXPECT_EQ(b->status, Status::kInvalidParameter) << c.line;
      EXPECT_EQ(std::string(b->load.key), c.key) << c.line;
    }
  }
}

}  // namespace
}  // namespace rtire::test
