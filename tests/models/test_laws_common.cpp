// Properties every simple/physical force law must have (../shared/specs/models.md intro):
// default files load, finite output for every finite input, NaN/Inf flagged, odd symmetry,
// friction bound, no allocation, dispatch by name and by PROPERTY_FILE_FORMAT.
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "laws_support.h"
#include "support/alloc_guard.h"
#include "rtire/law_load.h"

namespace rtire::test {
namespace {

struct LawCase {
  const char* file;
  ModelKind kind;
  double mu_max;  // friction bound of the default file, or 0 if the law has none (linear)
  bool odd_in_kappa;
  bool per_component_bound;  // Fiala: F_x and F_y each bounded by U F_z (no friction circle)
  bool same_slip_same_force_in_reverse;  // F(kappa, alpha) independent of the running direction
};

const LawCase kLaws[] = {
    {"linear_car.tir", KindOf<linear::Params>(), 0.0, true, false, true},
    {"hsri_car.tir", KindOf<hsri::Params>(), 1.0, true, false, true},
    {"fiala_car.tir", KindOf<fiala::Params>(), 1.0, true, true, true},
    {"foundation_car.tir", KindOf<foundation::Params>(), 1.0, true, false, true},
    // brush: sigma_x = kappa/(1 + kappa_r) is not odd in kappa (driving vs braking differ), and
    // 1 + kappa_r is taken in the running direction (test_brush.cpp: the reverse mirror)
    {"brush_car.tir", KindOf<brush::Params>(), 1.0, false, false, false},
};

class Law : public ::testing::TestWithParam<LawCase> {};

TEST_P(Law, DefaultFileLoadsAsItsKind) {
  // GIVEN the default file WHEN loaded THEN the detected law is the expected one
  const auto t = LoadTyreFile(DefaultTyre(GetParam().file));
  ASSERT_EQ(t->status, Status::kOk) << t->load.message << " key " << std::string(t->load.key);
  EXPECT_EQ(t->model.kind, GetParam().kind);
  EXPECT_EQ(DetectModel(*t->doc), GetParam().kind);
  // and no key of the file is unknown to the law
  for (std::size_t i = 0; i < t->doc->warning_count(); ++i)
    ADD_FAILURE() << GetParam().file << " warning line " << t->doc->warning(i).line << " "
                  << std::string(t->doc->warning(i).key) << ": " << t->doc->warning(i).message;
  const ModelGeometry g = Geometry(t->model);
  EXPECT_GT(g.R0_m, 0.2);
  EXPECT_GT(g.Kz_Npm, 1e4);
  // and its rated load is the file's value under the key it names (SI), or 0 with no key
  if (g.Fz_rated_N > 0) {
    const tir::Entry* rated = t->doc->Find("", g.Fz_rated_key);
    ASSERT_NE(rated, nullptr) << g.Fz_rated_key;
    // Harty's RATED_LOAD is scaled by the file's mass unit, as TYR501 does (harty.cpp Q22)
    const tir::UnitFactors& u = t->doc->units();
    const double unit = std::string_view(g.Fz_rated_key) == "RATED_LOAD" ? u.mass : u.force;
    EXPECT_NEAR(g.Fz_rated_N, rated->number * unit, 1e-12 * g.Fz_rated_N);
  } else {
    EXPECT_EQ(g.Fz_rated_N, 0.0);
    EXPECT_STREQ(g.Fz_rated_key, "");
  }
}

TEST_P(Law, FiniteForEveryFiniteInput) {
  const Model m = LoadDefault(GetParam().file);
  const double h = 1.5707963267948966;
  const std::vector<double> Fz = {0.0, 1e-9, 10.0, 4000.0, 1e5, 1e6, 2e6};
  const std::vector<double> kap = {-100.0, -1.5, -1.0, -0.999999, -0.5, 0.0, 1e-12, 0.3, 1.0, 100.0};
  const std::vector<double> alp = {-h, -1.5, -0.1, -1e-12, 0.0, 0.1, 1.5, h, 3.0};
  const std::vector<double> gam = {-0.5, 0.0, 0.5};
  const std::vector<double> phit = {-10.0, 0.0, 0.5, 10.0};
  const std::vector<double> vx = {0.0, -5.0, 20.0};
  std::size_t n = 0;
  for (double fz : Fz)
    for (double k : kap)
      for (double a : alp)
        for (double g : gam)
          for (double ph : phit)
            for (double v : vx) {
              SlipInput in = Slip(fz, k, a, g, ph);
              in.vx_mps = v;
              in.mu_road = (n % 7 == 0) ? 0.0 : 1.0;
              const ForceOutput o = Evaluate(m, in);
              ASSERT_TRUE(AllFinite(o)) << "Fz " << fz << " kappa " << k << " alpha " << a
                                        << " gamma " << g << " phit " << ph << " vx " << v;
              ASSERT_GE(o.Fz_N, 0.0);
              ++n;
            }
  EXPECT_GT(n, 10000u);
}

TEST_P(Law, NonFiniteInputsAreFlaggedAndGiveFiniteOutput) {
  const Model m = LoadDefault(GetParam().file);
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (double b : bad) {
    for (int field = 0; field < 6; ++field) {
      SlipInput in = Slip(4000.0, 0.05, 0.05, 0.01, 0.1);
      double* f[] = {&in.Fz_N, &in.kappa, &in.alpha_rad, &in.gamma_rad, &in.phit_1pm, &in.mu_road};
      *f[field] = b;
      if (field == 1) in.kappa_t = b;
      if (field == 2) in.alpha_t_rad = b;
      const ForceOutput o = Evaluate(m, in);
      EXPECT_TRUE(AllFinite(o)) << "field " << field;
      EXPECT_TRUE(o.health.Has(Health::kNonFiniteInput)) << "field " << field;
    }
  }
}

TEST_P(Law, ZeroLoadGivesNoForceAndIsAirborne) {
  const Model m = LoadDefault(GetParam().file);
  const ForceOutput o = Evaluate(m, Slip(0.0, 0.2, 0.2, 0.05, 0.5));
  EXPECT_TRUE(o.health.Has(Health::kAirborne));
  EXPECT_EQ(o.Fx_N, 0.0);
  EXPECT_EQ(o.Fy_N, 0.0);
  EXPECT_EQ(o.Mz_Nm, 0.0);
  EXPECT_EQ(o.My_Nm, 0.0);
}

TEST_P(Law, OddInSlipAngleAndEvenInItForFx) {
  // GIVEN gamma = 0 and no spin WHEN alpha changes sign THEN F_y and M_z flip, F_x stays
  const Model m = LoadDefault(GetParam().file);
  for (double fz : {1000.0, 4000.0, 8000.0})
    for (double k : {-0.3, -0.02, 0.0, 0.05, 0.4})
      for (double a : {0.001, 0.02, 0.1, 0.4, 1.2}) {
        const ForceOutput p = Evaluate(m, Slip(fz, k, a));
        const ForceOutput q = Evaluate(m, Slip(fz, k, -a));
        const double tol = 1e-9 * fz;
        EXPECT_NEAR(q.Fy_N, -p.Fy_N, tol) << fz << " " << k << " " << a;
        EXPECT_NEAR(q.Mz_Nm, -p.Mz_Nm, tol) << fz << " " << k << " " << a;
        EXPECT_NEAR(q.Fx_N, p.Fx_N, tol) << fz << " " << k << " " << a;
        if (a > 0.01) {
          EXPECT_LT(p.Fy_N, 0.0) << "ISO: alpha > 0 gives F_y < 0";
        }
      }
}

TEST_P(Law, OddInLongitudinalSlip) {
  if (!GetParam().odd_in_kappa) GTEST_SKIP() << "not odd in kappa by its physics";
  const Model m = LoadDefault(GetParam().file);
  for (double k : {0.001, 0.02, 0.1, 0.5, 1.0})
    for (double a : {0.0, 0.05, 0.3}) {
      const ForceOutput p = Evaluate(m, Slip(4000.0, k, a));
      const ForceOutput q = Evaluate(m, Slip(4000.0, -k, a));
      EXPECT_NEAR(q.Fx_N, -p.Fx_N, 1e-6) << k << " " << a;
      EXPECT_NEAR(q.Fy_N, p.Fy_N, 1e-6) << k << " " << a;
      EXPECT_GT(p.Fx_N, 0.0);
    }
}

TEST_P(Law, RespectsItsFrictionBound) {
  const double mu = GetParam().mu_max;
  const Model m = LoadDefault(GetParam().file);
  if (!(mu > 0)) {
    // The linear law has no friction bound and says so: it grows without limit.
    const ForceOutput o = Evaluate(m, Slip(4000.0, 0.0, 1.0));
    EXPECT_GT(std::abs(o.Fy_N), 4000.0 * 5.0);
    return;
  }
  double worst = 0.0;
  for (double fz : {100.0, 4000.0, 9000.0})
    for (double k : {-1.0, -0.6, -0.1, -0.01, 0.0, 0.02, 0.15, 0.8, 1.0, 3.0})
      for (double a : {-1.5, -0.3, -0.05, 0.0, 0.01, 0.08, 0.5, 1.5})
        for (double g : {-0.2, 0.0, 0.1})
          for (double ph : {-5.0, 0.0, 1.0}) {
            for (double mr : {0.3, 1.0}) {
              SlipInput in = Slip(fz, k, a, g, ph);
              in.mu_road = mr;
              const ForceOutput o = Evaluate(m, in);
              // Fiala (as ADAMS defines it) shares only U between the directions: each
              // component is bounded, the resultant may reach sqrt(2) U F_z.
              const double r = (GetParam().per_component_bound
                                    ? std::max(std::abs(o.Fx_N), std::abs(o.Fy_N))
                                    : std::hypot(o.Fx_N, o.Fy_N)) /
                               (mu * mr * fz);
              worst = std::max(worst, r);
              ASSERT_LE(r, 1.0 + 1e-9) << fz << " " << k << " " << a << " " << g << " " << ph;
            }
          }
  EXPECT_GT(worst, 0.9) << "the bound is reached somewhere";
}

TEST_P(Law, EvaluateDoesNotAllocate) {
  const Model m = LoadDefault(GetParam().file);
  double sink = 0.0;
  const AllocGuard guard;
  for (int i = 0; i < 2000; ++i) {
    const double s = 0.001 * (i % 400 - 200);
    const ForceOutput o = Evaluate(m, Slip(4000.0 + i, s, 2.0 * s, 0.3 * s, s));
    sink += o.Fx_N + o.Fy_N + o.Mz_Nm;
    sink += VerticalForce(m, 0.02, 0.1, Slip(0, 0, 0));
  }
  EXPECT_EQ(guard.allocations(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

TEST_P(Law, RollingResistanceOpposesRollingAndVanishesAtRest) {
  const Model m = LoadDefault(GetParam().file);
  SlipInput in = Slip(4000.0, 0.0, 0.0);
  in.vx_mps = 20.0;
  const double fwd = Evaluate(m, in).My_Nm;
  in.vx_mps = -20.0;
  const double rev = Evaluate(m, in).My_Nm;
  in.vx_mps = 0.0;
  const double rest = Evaluate(m, in).My_Nm;
  EXPECT_LT(fwd, 0.0);
  EXPECT_DOUBLE_EQ(rev, -fwd);
  EXPECT_EQ(rest, 0.0);
  // continuous through zero speed
  in.vx_mps = 1e-6;
  EXPECT_NEAR(Evaluate(m, in).My_Nm, 0.0, 1e-6 * std::abs(fwd) + 1e-9);
}

TEST_P(Law, ReverseRunningFlipsOnlyRollingResistance) {
  // kappa and alpha are formed with |V_x|, so the slip forces need no flip in reverse; M_z is
  // the forward-running moment (docs/models.md: reverse running is not mirrored), M_y flips.
  if (!GetParam().same_slip_same_force_in_reverse)
    GTEST_SKIP() << "the brush's 1 + kappa_r is in the running direction: "
                    "BrushEvaluate.ReverseRunningIsTheAntiphaseMirrorOfForward";
  const Model m = LoadDefault(GetParam().file);
  for (double k : {-0.3, 0.0, 0.05})
    for (double a : {-0.2, 0.0, 0.04})
      for (double g : {0.0, 0.03}) {
        SlipInput in = Slip(4000.0, k, a, g);
        const ForceOutput f = Evaluate(m, in);
        in.vx_mps = -in.vx_mps;
        const ForceOutput r = Evaluate(m, in);
        EXPECT_EQ(r.Fx_N, f.Fx_N);
        EXPECT_EQ(r.Fy_N, f.Fy_N);
        EXPECT_EQ(r.Mz_Nm, f.Mz_Nm);
        EXPECT_EQ(r.My_Nm, -f.My_Nm);
      }
}

TEST_P(Law, VerticalForceIsSpringDamperAndNeverTensile) {
  const Model m = LoadDefault(GetParam().file);
  const ModelGeometry g = Geometry(m);
  const SlipInput in = Slip(0, 0, 0);
  EXPECT_NEAR(VerticalForce(m, 0.01, 0.0, in), g.Kz_Npm * 0.01, 1e-6 * g.Kz_Npm);
  EXPECT_EQ(VerticalForce(m, 0.01, -1e3, in), 0.0);
  EXPECT_EQ(VerticalForce(m, -0.01, 0.0, in), 0.0);
}

INSTANTIATE_TEST_SUITE_P(AllLaws, Law, ::testing::ValuesIn(kLaws),
                         [](const ::testing::TestParamInfo<LawCase>& i) {
                           return std::string(ModelName(i.param.kind));
                         });

TEST(LawDispatch, NamesRoundTrip) {
  for (ModelKind k : {KindOf<linear::Params>(), KindOf<hsri::Params>(), KindOf<fiala::Params>(),
                      KindOf<foundation::Params>(), KindOf<brush::Params>()}) {
    EXPECT_EQ(ModelFromName(ModelName(k)), k);
  }
  EXPECT_EQ(ModelFromName("FIALA"), KindOf<fiala::Params>());
  EXPECT_EQ(ModelFromName("Brush"), KindOf<brush::Params>());
  EXPECT_STREQ(ModelName(KindOf<foundation::Params>()), "foundation");
}

TEST(LawDispatch, ForcedKindOverridesDetection) {
  // GIVEN a brush file WHEN loaded as Fiala THEN the Fiala loader reports its missing key
  const auto t = LoadTyreFile(DefaultTyre("brush_car.tir"), KindOf<fiala::Params>());
  EXPECT_EQ(t->status, Status::kMissingKey);
  EXPECT_FALSE(std::string(t->load.key).empty());
}

}  // namespace
}  // namespace rtire::test
