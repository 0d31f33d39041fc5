// The single-precision build (RTIRE_REAL=float): the core compiles and runs in float, stays
// finite, and tracks the double reference tables to float accuracy. The double build is the
// reference; this build is checked for being usable, not for 1e-9 agreement.
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <type_traits>

#include <gtest/gtest.h>

#include "rtire/models.h"
#include "support/csv.h"
#include "support/shared_data.h"
#include "support/tyres.h"

namespace rtire::test {
namespace {

static_assert(std::is_same_v<Real, float>, "this test belongs to the float build");

TEST(FloatBuild, HartyTablesToFloatAccuracy) {
  RTIRE_REQUIRE_SHARED_DATA();
  const auto tg2 = LoadTyreFile(SharedData("harty/harty_tg2_motorcycle.tir"));
  const auto car = LoadTyreFile(SharedData("harty/harty_car_205_60R15.tir"));
  ASSERT_EQ(tg2->status, Status::kOk);
  ASSERT_EQ(car->status, Status::kOk);
  double worst = 0.0;
  for (const char* f : {"harty/sweep_alpha.csv", "harty/sweep_kappa.csv", "harty/sweep_camber.csv",
                        "harty/combined_drive_alpha.csv"}) {
    CsvTable t;
    ASSERT_TRUE(ReadCsv(SharedData(f), t));
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      const harty::Params& p = t.Str(i, "set") == "car" ? car->model.harty : tg2->model.harty;
      SlipInput in;
      in.kappa = static_cast<float>(t.Num(i, "kappa"));
      in.alpha_rad = static_cast<float>(-t.Num(i, "alpha_rad"));
      in.gamma_rad = static_cast<float>(t.Num(i, "gamma_rad"));
      in.mu_road = static_cast<float>(t.Num(i, "surf"));
      in.vx_mps = t.Num(i, "dir") > 0 ? 1.0f : -1.0f;
      in = MakeSteadyState(in);
      in.Fz_N = harty::VerticalForce(p, static_cast<float>(t.Num(i, "pen_m")), 0.0f);
      const ForceOutput o = harty::Evaluate(p, in);
      const double scale = std::max(1.0, t.Num(i, "Fz_N"));
      for (const auto& [got, col] : {std::pair<float, const char*>{o.Fx_N, "Fx_N"}, {o.Fy_N, "Fy_N"},
                                     {o.Mz_Nm, "Mz_Nm"}, {o.Mx_Nm, "Mx_Nm"}}) {
        const double err = std::abs(static_cast<double>(got) - t.Num(i, col)) / scale;
        worst = std::max(worst, err);
        ASSERT_LT(err, 1e-4) << f << " row " << i + 2 << " " << col;
      }
    }
  }
  std::printf("float build: worst error %.3g of Fz\n", worst);
}

TEST(FloatBuild, FiniteForAnyInput) {
  const auto tg2 = LoadTyreFile(std::string(RTIRE_SOURCE_DIR) + "/data/tyres/harty_tg2.tir");
  ASSERT_EQ(tg2->status, Status::kOk);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int i = 0; i < 20000; ++i) {
    SlipInput in = MakeSteadyState(SlipInput{5000.0f * (u(rng) + 1.0f), 2.0f * u(rng), 1.6f * u(rng),
                                             1.6f * u(rng), 0.0f, 30.0f * u(rng)});
    if (i % 7 == 0) in.kappa = std::numeric_limits<float>::infinity();
    if (i % 11 == 0) in.Fz_N = std::numeric_limits<float>::quiet_NaN();
    const ForceOutput o = Evaluate(tg2->model, in);
    ASSERT_TRUE(std::isfinite(o.Fx_N) && std::isfinite(o.Fy_N) && std::isfinite(o.Mz_Nm) &&
                std::isfinite(o.Mx_Nm) && std::isfinite(o.My_Nm)) << i;
  }
}

}  // namespace
}  // namespace rtire::test
