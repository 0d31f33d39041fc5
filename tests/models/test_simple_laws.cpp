// Linear (models.md §1), HSRI (§2) and elastic foundation (§4): hand values from their
// equations, load laws, continuity at s_R = 0.5 and at the foundation sliding limit, the locked
// wheel, and file errors with key and line.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "laws_support.h"
#include "rtire/laws/foundation.h"
#include "rtire/laws/hsri.h"
#include "rtire/laws/linear.h"

namespace rtire::test {
namespace {

// ---------------------------------------------------------------- linear
TEST(Linear, HandValuesAtTheReferenceLoadAndProportionalLaw) {
  const linear::Params p = LoadDefault("linear_car.tir").linear;
  const ForceOutput o = linear::Evaluate(p, Slip(4000, 0.01, 0.02, 0.01));
  EXPECT_NEAR(o.Fx_N, 800.0, 1e-9);                   // 80000 * 0.01
  EXPECT_NEAR(o.Fy_N, -48000 * 0.02 - 40.0, 1e-9);    // -C_a a - C_g g
  EXPECT_NEAR(o.Mz_Nm, 1440 * 0.02, 1e-9);
  EXPECT_NEAR(o.My_Nm, -0.003 * 4000, 1e-12);
  // LOAD_PROPORTIONAL: half the load, half the stiffness (C_alpha = C_S F_z)
  const ForceOutput h = linear::Evaluate(p, Slip(2000, 0.01, 0.02, 0.01));
  EXPECT_NEAR(h.Fx_N, 400.0, 1e-9);
  EXPECT_NEAR(h.Fy_N, 0.5 * o.Fy_N, 1e-9);
  EXPECT_NEAR(h.extras.Kya_Nprad, -24000.0, 1e-9);
}

TEST(Linear, ExponentialLoadLawPeaksAtFnOverK) {
  linear::Params p = LoadDefault("linear_car.tir").linear;
  p.load_law = linear::LoadLaw::kExponential;
  p.K_load = 0.5;  // maximum at F_z = F_N / K = 8000 N
  const double g1 = linear::LoadFactor(p, 4000);
  EXPECT_DOUBLE_EQ(g1, 1.0);
  const double gm = linear::LoadFactor(p, 8000);
  EXPECT_NEAR(gm, 2.0 * std::exp(-0.5), 1e-15);
  EXPECT_GT(gm, linear::LoadFactor(p, 7900));
  EXPECT_GT(gm, linear::LoadFactor(p, 8100));
  EXPECT_NEAR(linear::Evaluate(p, Slip(8000, 0, 0.01)).Fy_N, -48000 * 0.01 * gm, 1e-9);
}

TEST(Linear, OperatingPointFormUsesTanAlphaAndOffsets) {
  linear::Params p = LoadDefault("linear_car.tir").linear;
  p.load_law = linear::LoadLaw::kConstant;
  p.use_tan_alpha = true;
  p.Fy0_N = 150;
  p.Fx0_N = -20;
  const ForceOutput o = linear::Evaluate(p, Slip(3000, 0.02, 0.3));
  EXPECT_NEAR(o.Fy_N, -48000 * std::tan(0.3) + 150, 1e-9);
  EXPECT_NEAR(o.Fx_N, 80000 * 0.02 - 20, 1e-9);
}

TEST(Linear, BadStiffnessLawIsRejectedWithItsLine) {
  const auto ok = LoadTyreFile(DefaultTyre("linear_car.tir"));
  ASSERT_EQ(ok->status, Status::kOk);
  std::string text = ok->text;
  text.replace(text.find("'LOAD_PROPORTIONAL'"), 19, "'QUADRATIC'");
  const auto t = LoadTyreText(text);
  EXPECT_EQ(t->status, Status::kInvalidParameter);
  EXPECT_EQ(std::string(t->load.key), "STIFFNESS_LAW");
  EXPECT_EQ(t->load.line, ok->doc->Find("MODEL", "STIFFNESS_LAW")->line);
  text = ok->text;
  text.replace(text.find("FNOMIN             = 4000"), 25, "FNOMIN             = -1");
  const auto f = LoadTyreText(text);
  EXPECT_EQ(f->status, Status::kInvalidParameter);
  EXPECT_EQ(std::string(f->load.key), "FNOMIN");
  EXPECT_EQ(f->load.line, ok->doc->Find("VERTICAL", "FNOMIN")->line);
}

// ---------------------------------------------------------------- HSRI
hsri::Params Hsri() {
  hsri::Params p = LoadDefault("hsri_car.tir").hsri;
  return p;
}

TEST(Hsri, HandValuesStickingSlidingAndLocked) {
  hsri::Params p = Hsri();
  p.calpha1_prad = 0;  // constant C_alpha = 48000 for hand values
  p.Calpha_Nprad = 48000;
  // sticking: kappa = 0.01, s_R = 800/(4000*0.99) = 0.202: F_x = 800/0.99
  EXPECT_NEAR(hsri::Evaluate(p, Slip(4000, 0.01, 0)).Fx_N, 800 / 0.99, 1e-9);
  // partial sliding (seed's form): kappa = 0.05, s_R = 4000/3800
  const double sR = 4000.0 / 3800.0;
  const double Fx = 80000 * 0.05 / 0.95 * (sR - 0.25) / (sR * sR);
  EXPECT_NEAR(Fx, 3050.0, 1e-9);
  EXPECT_NEAR(hsri::Evaluate(p, Slip(4000, 0.05, 0)).Fx_N, Fx, 1e-9);
  // combined, sliding: kappa = -0.1, alpha = 0.1 rad
  {
    const double k = 0.1, t = std::tan(0.1);
    const double Sx = 80000 * k, Sy = 48000 * t, N = std::hypot(Sx, Sy);
    const double s = N / (4000 * (1 - k));
    const double f = (s - 0.25) / (s * s) / (1 - k);
    const ForceOutput o = hsri::Evaluate(p, Slip(4000, -k, 0.1));
    EXPECT_NEAR(o.Fx_N, -Sx * f, 1e-9);
    EXPECT_NEAR(o.Fy_N, -Sy * f, 1e-9);
  }
  // locked wheel (|kappa| = 1): finite sliding force mu F_z along (S_x, -S_y)
  const ForceOutput l = hsri::Evaluate(p, Slip(4000, -1.0, 0.2));
  const double Sx = -80000.0, Sy = 48000 * std::tan(0.2), N = std::hypot(Sx, Sy);
  EXPECT_NEAR(l.Fx_N, 4000 * Sx / N, 1e-9);
  EXPECT_NEAR(l.Fy_N, -4000 * Sy / N, 1e-9);
  EXPECT_NEAR(std::hypot(l.Fx_N, l.Fy_N), 4000, 1e-9);
  // |kappa| > 1 is clamped and flagged
  const ForceOutput c = hsri::Evaluate(p, Slip(4000, -1.5, 0.2));
  EXPECT_TRUE(c.health.Has(Health::kInputClamped));
  EXPECT_NEAR(c.Fx_N, l.Fx_N, 1e-9);
}

TEST(Hsri, ExtensionsLoadDependentStiffnessCamberCastor) {
  const hsri::Params p = Hsri();
  // C_alpha = (15 - 3 F_z/4000) F_z: 48000 at 4 kN, 13500*... at 2 kN: (15-1.5)*2000 = 27000
  EXPECT_NEAR(hsri::CorneringStiffness(p, 4000), 48000, 1e-9);
  EXPECT_NEAR(hsri::CorneringStiffness(p, 2000), 27000, 1e-9);
  EXPECT_EQ(hsri::CorneringStiffness(p, 30000), 0.0);  // floored
  // camber in sticking: F_y = -C_g g exactly (kappa = 0)
  EXPECT_NEAR(hsri::Evaluate(p, Slip(4000, 0, 0, 0.01)).Fy_N, -40.0, 1e-9);
  // aligning moment while sticking: M_z = -F_y n_R - F_x y_c with n_R = a/3
  const ForceOutput o = hsri::Evaluate(p, Slip(4000, 0, 0.01));
  const double a = 0.5 * o.extras.contact_length_m;
  EXPECT_NEAR(o.extras.trail_m, a / 3, 1e-12);
  EXPECT_NEAR(o.Mz_Nm, -o.Fy_N * a / 3, 1e-9);
  EXPECT_GT(o.Mz_Nm, 0.0);
  // castor from the file: n_R = n_R0 F_z/F_z0
  hsri::Params q = p;
  q.nR0_m = 0.04;
  q.Fz0_N = 4000;
  EXPECT_NEAR(hsri::Evaluate(q, Slip(2000, 0, 0.01)).extras.trail_m, 0.02, 1e-12);
  // braking at a slip angle reduces the aligning moment (F_x times the lateral lever)
  EXPECT_LT(hsri::Evaluate(p, Slip(4000, -0.01, 0.02)).Mz_Nm,
            hsri::Evaluate(p, Slip(4000, 0, 0.02)).Mz_Nm);
  // relaxation length from the carcass: C_alpha / c_y
  EXPECT_NEAR(o.extras.sigma_y_m, 48000.0 / 100000.0, 1e-12);
}

TEST(Hsri, ContinuousAtSr05AndTrailVanishesInDeepSliding) {
  const hsri::Params p = Hsri();
  const double e = 1e-9;
  for (double a : {0.0, 0.01, 0.03})
    for (double fz : {2000.0, 4000.0}) {
      // find kappa with s_R = 0.5 by bisection on the sticking condition
      double lo = 0, hi = 0.9;
      const double Ca = hsri::CorneringStiffness(p, fz), Sy = Ca * std::tan(a);
      for (int i = 0; i < 200; ++i) {
        const double k = 0.5 * (lo + hi);
        const double sR = std::hypot(80000 * k, Sy) / (fz * (1 - k));
        (sR < 0.5 ? lo : hi) = k;
      }
      if (!(lo > 1e-6)) continue;
      const ForceOutput b = hsri::Evaluate(p, Slip(fz, lo * (1 - e), a));
      const ForceOutput c = hsri::Evaluate(p, Slip(fz, lo * (1 + e), a));
      EXPECT_NEAR(b.Fx_N, c.Fx_N, 1e-4) << a << " " << fz;
      EXPECT_NEAR(b.Fy_N, c.Fy_N, 1e-4) << a << " " << fz;
      EXPECT_NEAR(b.Mz_Nm, c.Mz_Nm, 1e-5) << a << " " << fz;
    }
  // pure side slip at s_R = 0.5: C_a tan a = 0.5 mu F_z
  const double at = std::atan(0.5 * 4000 / 48000.0);
  const ForceOutput b = hsri::Evaluate(p, Slip(4000, 0, at * (1 - e)));
  const ForceOutput c = hsri::Evaluate(p, Slip(4000, 0, at * (1 + e)));
  EXPECT_NEAR(b.Fy_N, c.Fy_N, 1e-4);
  EXPECT_NEAR(b.Mz_Nm, c.Mz_Nm, 1e-5);
  EXPECT_NEAR(b.Fy_N, -2000, 1e-3);
  // deep sliding: the trail and the moment go to 0
  const ForceOutput d = hsri::Evaluate(p, Slip(4000, 0, 1.55));
  EXPECT_LT(d.extras.trail_m, 1e-3 * b.extras.trail_m);
}

TEST(Hsri, BadFileRejectedWithKeyAndLine) {
  const auto ok = LoadTyreFile(DefaultTyre("hsri_car.tir"));
  ASSERT_EQ(ok->status, Status::kOk);
  std::string text = ok->text;
  text.replace(text.find("FRICTION                  = 1.0"), 31, "FRICTION                  = 0.0");
  const auto t = LoadTyreText(text);
  EXPECT_EQ(t->status, Status::kInvalidParameter);
  EXPECT_EQ(std::string(t->load.key), "FRICTION");
  EXPECT_EQ(t->load.line, ok->doc->Find("PARAMETER", "FRICTION")->line);
  text = ok->text;
  text.replace(text.find("LONGITUDINAL_STIFFNESS"), 22, "LONGITUDINAL_STIFNESS");
  const auto m = LoadTyreText(text);
  EXPECT_EQ(m->status, Status::kMissingKey);
  EXPECT_EQ(std::string(m->load.key), "LONGITUDINAL_STIFFNESS");
}

TEST(Hsri, SubTangentSpringIsProgressiveAndInvertible) {
  hsri::Params p = Hsri();
  p.s1_m = 0.02;
  EXPECT_NEAR(hsri::VerticalForce(p, 1e-6, 0), p.c1_Npm * 1e-6, 1e-3);  // initial slope c_1
  EXPECT_GT(hsri::VerticalForce(p, 0.02, 0), p.c1_Npm * 0.02);          // progressive
  const double F = hsri::VerticalForce(p, 0.015, 0);
  EXPECT_NEAR(hsri::DeflectionAt(p, F), 0.015, 1e-12);
  EXPECT_TRUE(std::isfinite(hsri::VerticalForce(p, 100.0, 0)));
}

// ---------------------------------------------------------------- foundation
foundation::Params Foundation(double l) {
  foundation::Params p = LoadDefault("foundation_car.tir").foundation;
  p.length_m = l;
  return p;
}

TEST(Foundation, HandValuesBothRegimes) {
  const foundation::Params p = Foundation(0.2);  // S = c l² t = 2e6 * 0.04 * t = 80000 t
  // no sliding (t = 0.02 <= mu F/80000 = 0.05): F_y = -S/2 = -800, M_z = S l/12
  const ForceOutput a = foundation::Evaluate(p, Slip(4000, 0, std::atan(0.02)));
  EXPECT_NEAR(a.Fy_N, -800.0, 1e-9);
  EXPECT_NEAR(a.Mz_Nm, 1600 * 0.2 / 12, 1e-9);
  EXPECT_NEAR(a.extras.trail_m, 0.2 / 6, 1e-12);
  // sliding (t = 0.1, S = 8000): F = 4000 - 4000²/16000 = 3000; M = 100 - 33.333
  const ForceOutput b = foundation::Evaluate(p, Slip(4000, 0, std::atan(0.1)));
  EXPECT_NEAR(b.Fy_N, -3000.0, 1e-9);
  EXPECT_NEAR(b.Mz_Nm, 100.0 - 100.0 / 3.0, 1e-9);
  // longitudinal: c_x = 3.3e6, kappa = 0.01: S = 1320 <= 4000: F_x = 660
  EXPECT_NEAR(foundation::Evaluate(p, Slip(4000, 0.01, 0)).Fx_N, 660.0, 1e-9);
  // camber in adhesion: F_y = -C_C F_z gamma = -0.25 * 4000 * 0.01
  EXPECT_NEAR(foundation::Evaluate(p, Slip(4000, 0, 0, 0.01)).Fy_N, -10.0, 1e-9);
}

TEST(Foundation, ContinuousAtTheSlidingLimit) {
  const foundation::Params p = Foundation(0.2);
  const double t = 0.05, e = 1e-9;  // c l² t = mu F_z
  const ForceOutput b = foundation::Evaluate(p, Slip(4000, 0, std::atan(t * (1 - e))));
  const ForceOutput c = foundation::Evaluate(p, Slip(4000, 0, std::atan(t * (1 + e))));
  EXPECT_NEAR(b.Fy_N, c.Fy_N, 1e-4);
  EXPECT_NEAR(b.Mz_Nm, c.Mz_Nm, 1e-5);
  EXPECT_NEAR(b.Fy_N, -2000.0, 1e-4);             // mu F_v / 2
  EXPECT_NEAR(b.Mz_Nm, 4000 * 0.2 / 12, 1e-5);   // mu F_v l / 12
  EXPECT_FALSE(b.health.Has(Health::kSaturated));
  // the same in x
  const double k = 4000 / (3.3e6 * 0.04);
  EXPECT_NEAR(foundation::Evaluate(p, Slip(4000, k * (1 - e), 0)).Fx_N,
              foundation::Evaluate(p, Slip(4000, k * (1 + e), 0)).Fx_N, 1e-4);
}

TEST(Foundation, ContactLengthFromDeflectionByDefault) {
  const foundation::Params p = LoadDefault("foundation_car.tir").foundation;
  const double rho = 4000 / 2e5, R = 0.3135;
  const double l = 2 * std::sqrt(R * R - (R - rho) * (R - rho));
  EXPECT_NEAR(foundation::ContactLength(p, 4000), l, 1e-12);
  EXPECT_NEAR(foundation::Evaluate(p, Slip(4000, 0, 0)).extras.Kya_Nprad, -0.5 * 2e6 * l * l, 1e-6);
}

}  // namespace
}  // namespace rtire::test
