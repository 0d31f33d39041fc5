// Fiala (models.md §3): hand values from the ADAMS equations, continuity at S* and alpha*,
// the identity with the parabolic brush law (C_Falpha = CALPHA), CALPHA in the file's angle
// unit, the classic ten parameters, and errors with key and line.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "laws_support.h"
#include "rtire/laws/brush.h"
#include "rtire/laws/fiala.h"

namespace rtire::test {
namespace {

fiala::Params Default() { return LoadDefault("fiala_car.tir").fiala; }

TEST(Fiala, HandValuesFromTheAdamsEquations) {
  const fiala::Params p = Default();
  // kappa = 0.01: S_alpha 0.01, U = 0.999, S* = 0.024975 > 0.01: F_x = CSLIP kappa = 800 N
  EXPECT_NEAR(fiala::Evaluate(p, Slip(4000, 0.01, 0)).Fx_N, 800.0, 1e-9);
  // kappa = 0.1: U = 0.99, U F_z = 3960, sliding branch 3960 - 3960²/(4*0.1*80000) = 3469.95
  EXPECT_NEAR(fiala::Evaluate(p, Slip(4000, 0.1, 0)).Fx_N, 3469.95, 1e-9);
  EXPECT_NEAR(fiala::Evaluate(p, Slip(4000, -0.1, 0)).Fx_N, -3469.95, 1e-9);
  // alpha = 0.05 rad: U = 1 - 0.1 tan(0.05), H = 1 - 48000 tan/(3 U 4000) (python, by hand)
  const ForceOutput a = fiala::Evaluate(p, Slip(4000, 0, 0.05));
  EXPECT_NEAR(a.Fy_N, -1951.1863977323007, 1e-9);
  EXPECT_NEAR(a.Mz_Nm, 83.66875302502383, 1e-9);
  const ForceOutput b = fiala::Evaluate(p, Slip(4000, 0, -0.03));
  EXPECT_NEAR(b.Fy_N, 1273.9679284222166, 1e-9);
  EXPECT_NEAR(b.Mz_Nm, -66.98615588920882, 1e-9);
  // beyond alpha*: full sliding -U F_z, no moment
  const ForceOutput c = fiala::Evaluate(p, Slip(4000, 0, 0.5));
  EXPECT_NEAR(c.Fy_N, -(1.0 - 0.1 * std::tan(0.5)) * 4000.0, 1e-9);  // U = 1 - 0.1 tan 0.5
  EXPECT_EQ(c.Mz_Nm, 0.0);
  EXPECT_TRUE(c.health.Has(Health::kSaturated));
  // rolling resistance: M_y = -0.003 * 4000 at speed
  EXPECT_NEAR(a.My_Nm, -12.0, 1e-12);
  EXPECT_DOUBLE_EQ(a.extras.sigma_y_m, 0.3);
  EXPECT_DOUBLE_EQ(a.extras.Kya_Nprad, -48000.0);
}

TEST(Fiala, ContinuousAtSstarAndAlphaStar) {
  fiala::Params p = Default();
  p.mu_min = p.mu_max;  // constant U so S* and alpha* are fixed points
  const double UFz = 4000.0;
  const double S = UFz / (2 * p.Cslip_N);
  const double e = 1e-9;
  const double below = fiala::Evaluate(p, Slip(4000, S * (1 - e), 0)).Fx_N;
  const double above = fiala::Evaluate(p, Slip(4000, S * (1 + e), 0)).Fx_N;
  EXPECT_NEAR(below, above, 1e-5);
  EXPECT_NEAR(below, 0.5 * UFz, 1e-4);
  // C1: the slope matches CSLIP on both sides
  const double h = 1e-7;
  const double sl = (fiala::Evaluate(p, Slip(4000, S * (1 + e) + h, 0)).Fx_N - above) / h;
  EXPECT_NEAR(sl, p.Cslip_N, 1e-3 * p.Cslip_N);
  const double as = std::atan(3 * UFz / p.Calpha_Nprad);
  const ForceOutput yb = fiala::Evaluate(p, Slip(4000, 0, as * (1 - e)));
  const ForceOutput ya = fiala::Evaluate(p, Slip(4000, 0, as * (1 + e)));
  EXPECT_NEAR(yb.Fy_N, ya.Fy_N, 1e-4);
  EXPECT_NEAR(yb.Mz_Nm, ya.Mz_Nm, 1e-4);
  EXPECT_NEAR(ya.Fy_N, -UFz, 1e-9);
  EXPECT_NEAR(yb.extras.alpha_sat_rad, as, 1e-12);
}

TEST(Fiala, LateralLawIsTheParabolicBrushLawWithCalpha) {
  // F_y = -U F_z (1 - H³), M_z = U F_z W (1 - H) H³ with H = 1 - lambda and
  // lambda = CALPHA |tan a| /(3 U F_z) = theta sigma: the brush PureSlip with mu = U, a = W.
  const fiala::Params p = Default();
  for (double fz : {500.0, 4000.0, 9000.0})
    for (double a = -1.4; a <= 1.4; a += 0.0125) {
      const ForceOutput o = fiala::Evaluate(p, Slip(fz, 0, a));
      const double U = fiala::Friction(p, 0, a, 1.0);
      const double lambda = p.Calpha_Nprad * std::abs(std::tan(a)) / (3 * U * fz);
      const brush::Normalized b = brush::PureSlip(lambda);
      const double sg = a > 0 ? 1.0 : (a < 0 ? -1.0 : 0.0);
      EXPECT_NEAR(o.Fy_N, -sg * U * fz * b.fy, 1e-9 * fz) << fz << " " << a;
      EXPECT_NEAR(o.Mz_Nm, sg * U * fz * p.width_m * b.mz, 1e-9 * fz) << fz << " " << a;
    }
  // and through the brush law itself: C_Falpha = 2 c_py a² = CALPHA, a = WIDTH, constant U
  brush::Params bp;
  bp.R0_m = 0.3135;
  bp.width_m = 0.205;
  bp.Kz_Npm = 2e5;
  bp.mu = 1.0;
  bp.a_m = 0.205;
  bp.cpy_Npm2 = p.Calpha_Nprad / (2 * bp.a_m * bp.a_m);
  bp.cpx_Npm2 = bp.cpy_Npm2;
  fiala::Params q = p;
  q.mu_min = q.mu_max;
  for (double a = -0.4; a <= 0.4; a += 0.01) {
    const ForceOutput f = fiala::Evaluate(q, Slip(4000, 0, a));
    const ForceOutput g = brush::Evaluate(bp, Slip(4000, 0, a));
    EXPECT_NEAR(f.Fy_N, g.Fy_N, 1e-9 * 4000) << a;
    EXPECT_NEAR(f.Mz_Nm, g.Mz_Nm, 1e-9 * 4000) << a;
  }
}

TEST(Fiala, CalphaFollowsTheFileAngleUnit) {
  // 48000 N/rad written as N/deg in a degree file
  const std::string text = R"([UNITS]
LENGTH = 'mm'
ANGLE = 'deg'
[MODEL]
PROPERTY_FILE_FORMAT = 'FIALA'
[DIMENSION]
UNLOADED_RADIUS = 313.5
WIDTH = 205
[PARAMETER]
VERTICAL_STIFFNESS = 200
VERTICAL_DAMPING = 0.5
ROLLING_RESISTANCE = 3
CSLIP = 80000
CALPHA = 837.7580409572781
CGAMMA = 0
UMIN = 0.9
UMAX = 1.0
RELAX_LENGTH_X = 100
RELAX_LENGTH_Y = 300
)";
  const auto t = LoadTyreText(text);
  ASSERT_EQ(t->status, Status::kOk) << t->load.message << " " << std::string(t->load.key);
  const fiala::Params& p = t->model.fiala;
  EXPECT_NEAR(p.Calpha_Nprad, 48000.0, 1e-9);
  EXPECT_NEAR(p.R0_m, 0.3135, 1e-15);
  EXPECT_NEAR(p.Kz_Npm, 2e5, 1e-9);
  EXPECT_NEAR(p.Cz_Nspm, 500.0, 1e-9);
  EXPECT_NEAR(p.crr_m, 0.003, 1e-15);
  EXPECT_NEAR(p.sigma_y_m, 0.3, 1e-15);
  // the same forces as the SI default file
  const ForceOutput a = fiala::Evaluate(p, Slip(4000, 0.02, 0.05));
  const ForceOutput b = fiala::Evaluate(Default(), Slip(4000, 0.02, 0.05));
  EXPECT_NEAR(a.Fy_N, b.Fy_N, 1e-9);
  EXPECT_NEAR(a.Mz_Nm, b.Mz_Nm, 1e-9);
}

const char* kClassic = R"([UNITS]
LENGTH = 'meter'
ANGLE = 'radians'
MASS = 'kg'
[MODEL]
PROPERTY_FILE_FORMAT = 'FIALA'
[PARAMETER]
R1 = 0.3135
R2 = 0.205
CNORMAL = 200000
CSLIP = 80000
CALPHA = 48000
CGAMMA = 0
CRR = 0.003
RDR = 0.05
U0 = 1.0
U1 = 0.9
[INERTIA]
MASS = 10
)";

TEST(Fiala, ClassicTenParametersMapToTheModernOnes) {
  const auto t = LoadTyreText(kClassic);
  ASSERT_EQ(t->status, Status::kOk) << t->load.message << " " << std::string(t->load.key);
  const fiala::Params& p = t->model.fiala;
  EXPECT_TRUE(p.classic);
  EXPECT_DOUBLE_EQ(p.R0_m, 0.3135);
  EXPECT_DOUBLE_EQ(p.width_m, 0.205);
  EXPECT_DOUBLE_EQ(p.mu_max, 1.0);
  EXPECT_DOUBLE_EQ(p.mu_min, 0.9);
  // damping ratio: c = 2 RDR sqrt(m K) = 2 * 0.05 * sqrt(10 * 2e5) = 141.42 N s/m
  EXPECT_NEAR(p.Cz_Nspm, 2 * 0.05 * std::sqrt(10 * 2e5), 1e-9);
  const ForceOutput a = fiala::Evaluate(p, Slip(4000, 0.05, -0.1));
  const ForceOutput b = fiala::Evaluate(Default(), Slip(4000, 0.05, -0.1));
  EXPECT_NEAR(a.Fx_N, b.Fx_N, 1e-9);
  EXPECT_NEAR(a.Fy_N, b.Fy_N, 1e-9);
}

TEST(Fiala, BadFilesAreRejectedWithKeyAndLine) {
  std::string text = kClassic;
  text.replace(text.find("[INERTIA]\nMASS = 10\n"), 20, "");
  const auto noMass = LoadTyreText(text);
  EXPECT_EQ(noMass->status, Status::kMissingKey);
  EXPECT_EQ(std::string(noMass->load.key), "MASS");
  EXPECT_EQ(noMass->load.line, 15);  // the RDR line

  text = kClassic;
  text.replace(text.find("CALPHA = 48000"), 14, "CALPHA = 0");
  const auto zero = LoadTyreText(text);
  EXPECT_EQ(zero->status, Status::kInvalidParameter);
  EXPECT_EQ(std::string(zero->load.key), "CALPHA");
  EXPECT_EQ(zero->load.line, 12);

  text = kClassic;
  text.replace(text.find("CSLIP = 80000\n"), 14, "");
  const auto missing = LoadTyreText(text);
  EXPECT_EQ(missing->status, Status::kMissingKey);
  EXPECT_EQ(std::string(missing->load.key), "CSLIP");

  text = kClassic;
  text.replace(text.find("U1 = 0.9"), 8, "U1 = 'x'");
  const auto str = LoadTyreText(text);
  EXPECT_EQ(str->status, Status::kParseError);
  EXPECT_EQ(str->load.line, 17);
}

TEST(Fiala, CgammaIsReadButHasNoEffect) {
  fiala::Params p = Default();
  const ForceOutput a = fiala::Evaluate(p, Slip(4000, 0.0, 0.02, 0.1));
  p.Cgamma_Nprad = 5000;
  const ForceOutput b = fiala::Evaluate(p, Slip(4000, 0.0, 0.02, 0.1));
  EXPECT_EQ(a.Fy_N, b.Fy_N);
  EXPECT_EQ(a.Fy_N, fiala::Evaluate(p, Slip(4000, 0.0, 0.02, 0.0)).Fy_N);
}

}  // namespace
}  // namespace rtire::test
