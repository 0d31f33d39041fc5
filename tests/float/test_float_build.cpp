// The single-precision build (RTIRE_REAL=float): the core compiles and runs in float, stays
// finite for every law and the tyre step, flags bad input, and tracks the double reference tables
// (Harty, Magic Formula) and the law's steady state (tyre step) to float accuracy. The double build is the
// reference; this build is checked for being usable, not for 1e-9 agreement.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <limits>
#include <random>
#include <string>
#include <type_traits>

#include <vector>

#include <gtest/gtest.h>

// The references are double and the core is float here: the mixed arithmetic of this file and of
// the shared fixtures (written for the double build) is intended. (The -Wno- options in
// tests/CMakeLists.txt come before the project's -W options on the command line, so they do not
// switch these off.)
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wfloat-conversion"
#include "../mf/mf_rows.h"
#include "../runtime/runtime_fixture.h"
#include "rtire/model.h"
#include "support/csv.h"
#include "support/shared_data.h"
#include "support/tyres.h"
#include "support/step_record.h"

using rtire::test_support::StepRecord;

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
  std::size_t rows = 0, values = 0;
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
      in.kappa *= in.vx_mps;  // the table's running-direction slip, as the ISO slip the law takes
      in = MakeSteadyState(in);
      in.Fz_N = harty::VerticalForce(p, static_cast<float>(t.Num(i, "pen_m")), 0.0f);
      const ForceOutput o = harty::Evaluate(p, in);
      const double scale = std::max(1.0, t.Num(i, "Fz_N"));
      for (const auto& [got, col] : {std::pair<float, const char*>{o.Fx_N, "Fx_N"}, {o.Fy_N, "Fy_N"},
                                     {o.Mz_Nm, "Mz_Nm"}, {o.Mx_Nm, "Mx_Nm"}}) {
        const double err = std::abs(static_cast<double>(got) - t.Num(i, col)) / scale;
        worst = std::max(worst, err);
        ++values;
        ASSERT_LT(err, 1e-4) << f << " row " << i + 2 << " " << col;
      }
      ++rows;
    }
  }
  ReportReference("float-harty-fortran", "4 tables", rows, values, worst, "of max(1, F_z)");
  // docs/conventions.md claims about 3e-7 of F_z: asserted <= 1e-6.
  EXPECT_LE(worst, 1e-6);
}

TEST(FloatBuild, MagicFormulaTablesToFloatAccuracy) {
  RTIRE_REQUIRE_SHARED_DATA();
  // GIVEN the MFeval 4.0 tables of MF 5.2, 6.1 and 6.2 (double reference values)
  double worst = 0.0;
  std::size_t rows = 0, values = 0;
  for (const char* folder : {"mf52", "mf61", "mf62"}) {
    const auto tyre = LoadTyreFile(MfTirPath(folder));
    ASSERT_EQ(tyre->status, Status::kOk) << folder;
    for (const char* file : {"pure_long.csv", "pure_lat.csv", "camber.csv", "load.csv"}) {
      CsvTable t;
      ASSERT_TRUE(ReadCsv(SharedData(std::string("mf/") + folder + "/" + file), t)) << file;
      for (std::size_t i = 0; i < t.rows.size(); ++i) {
        if (std::isnan(t.Num(i, "Mz"))) continue;  // MFeval's 0/0 rows (test_mf_edges.cpp)
        // WHEN the float build evaluates the row
        const MfRow row = ReadMfRow(t, i);
        const ForceOutput o = mf::Evaluate(tyre->model.mf, row.in, row.opt);
        // THEN forces and moments are within 1e-5 of max(1, F_z) (measured 9e-7: float rounding)
        const double scale = std::max(1.0, t.Num(i, "Fz_in"));
        for (const auto& [got, col] : {std::pair<float, const char*>{o.Fx_N, "Fx"}, {o.Fy_N, "Fy"},
                                       {o.Mx_Nm, "Mx"}, {o.My_Nm, "My"}, {o.Mz_Nm, "Mz"}}) {
          const double err = std::abs(static_cast<double>(got) - t.Num(i, col)) / scale;
          worst = std::max(worst, err);
          ++values;
          ASSERT_LT(err, 1e-5) << folder << "/" << file << " line " << i + 2 << " " << col;
        }
        ++rows;
      }
    }
  }
  ReportReference("float-mfeval", "mf52, mf61, mf62: 4 tables each", rows, values, worst, "of max(1, F_z)");
  EXPECT_GT(rows, 100u);
  // docs/conventions.md claims about 1e-6 of F_z for the Magic Formula: asserted <= 2e-6.
  EXPECT_LE(worst, 2e-6);
}

TEST(FloatBuild, EveryShippedTyreFiniteAndFlaggedForAnyInput) {
  // GIVEN every shipped tyre (all seven laws) and wide random inputs with NaN and Inf injected
  const std::vector<std::string> files = ShippedTyreFiles();
  ASSERT_GE(files.size(), 8u);
  for (const std::string& f : files) {
    const auto t = LoadTyreFile(f);
    ASSERT_EQ(t->status, Status::kOk) << f;
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int i = 0; i < 3000; ++i) {
      SlipInput in;
      in.Fz_N = 6000.0f * (u(rng) + 1.0f);
      in.kappa = 1.5f * u(rng);
      in.alpha_rad = 1.2f * u(rng);
      in.gamma_rad = 1.2f * u(rng);
      in.phit_1pm = 0.5f * u(rng);
      in.vx_mps = 40.0f * u(rng);
      in = MakeSteadyState(in);
      const bool poisoned = i % 5 == 0;
      if (i % 10 == 0) in.kappa = std::numeric_limits<float>::infinity();
      if (i % 10 == 5) in.alpha_t_rad = std::numeric_limits<float>::quiet_NaN();
      // WHEN evaluated in float
      const ForceOutput o = Evaluate(t->model, in);
      // THEN every output is finite, and a NaN/Inf input is flagged
      ASSERT_TRUE(std::isfinite(o.Fx_N) && std::isfinite(o.Fy_N) && std::isfinite(o.Fz_N) &&
                  std::isfinite(o.Mx_Nm) && std::isfinite(o.My_Nm) && std::isfinite(o.Mz_Nm))
          << f << " input " << i;
      ASSERT_EQ(o.health.Has(Health::kNonFiniteInput), poisoned) << f << " input " << i;
    }
  }
}

TEST(FloatBuild, TyreStepSettlesToTheHartyLaw) {
  // GIVEN the Harty car and motorcycle tyres held at a constant combined-slip rolling state
  for (const Model& m : {HartyCar(), HartyTg2()}) {
    for (const Rolling r : {Rolling{20, 0.05, 0.03, 0.02, 3000}, Rolling{-12, -0.1, -0.08, 0, 2000}}) {
      Tire tire = MakeTire(m);
      const WheelInput in = RollingInput(m, r);
      // WHEN the float step runs for 30 relaxation lengths of travel (at least 1 s: the motorcycle
      // file has no relaxation length, its deflection states still settle)
      const int steps = std::max(1000, static_cast<int>(std::ceil(30 * m.harty.sigma_m / (std::abs(r.V_mps) * 1e-3))));
      StepRecord o;
      for (int i = 0; i < steps; ++i) EXPECT_EQ(tire.Step(in, o, o), StepStatus::kAccepted);
      // THEN the wrench is the law's steady state to float accuracy: within 2e-5 of F_z (measured
      // up to 2e-6: float rounding of the kinematics' slips, times the slip stiffnesses)
      const ForceOutput ref = SteadyLaw(m, r);
      const double scale = std::max(1.0, static_cast<double>(ref.Fz_N));
      EXPECT_LT(std::abs(o.contact.Fz_N - ref.Fz_N) / scale, 2e-5);
      EXPECT_LT(std::abs(o.contact.Fx_N - ref.Fx_N) / scale, 2e-5) << o.contact.Fx_N << " vs " << ref.Fx_N;
      EXPECT_LT(std::abs(o.contact.Fy_N - ref.Fy_N) / scale, 2e-5) << o.contact.Fy_N << " vs " << ref.Fy_N;
      EXPECT_LT(std::abs(o.contact.Mz_Nm - ref.Mz_Nm) / scale, 2e-5) << o.contact.Mz_Nm << " vs " << ref.Mz_Nm;
      EXPECT_GT(std::abs(ref.Fx_N) + std::abs(ref.Fy_N), 100.0f) << "a case with force";
      EXPECT_FALSE(o.health.Has(Health::kNonFiniteInput));
    }
  }
}

TEST(FloatBuild, TyreStepFiniteForEveryShippedTyreThroughAManoeuvre) {
  // GIVEN every shipped tyre WHEN the float step runs the combined-slip manoeuvre (2 s, 1 kHz)
  for (const std::string& f : ShippedTyreFiles()) {
    const auto t = LoadTyreFile(f);
    ASSERT_EQ(t->status, Status::kOk) << f;
    const Trace tr = RunManoeuvre(t->model, 2.0, 1'000'000, 10);
    // THEN every sample is finite and the tyre makes force
    double peak = 0;
    for (std::size_t i = 0; i < tr.Fy.size(); ++i) {
      ASSERT_TRUE(std::isfinite(tr.Fx[i]) && std::isfinite(tr.Fy[i]) && std::isfinite(tr.Mz[i])) << f << " " << i;
      peak = std::max(peak, std::abs(tr.Fy[i]));
    }
    EXPECT_GT(peak, 100.0) << f;
  }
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

// The float build's own goldens (the replay logs are the double build's): for every shipped tyre,
// an FNV-1a hash of the bits of F_x, F_y, M_z of the combined-slip manoeuvre (2 s at 1 kHz, every
// step), committed in tests/replay/golden/float/manoeuvre_hashes.txt. tools/update-goldens.sh
// rewrites the file (RTIRE_UPDATE_GOLDEN=1).
std::uint64_t TraceHash(const Trace& tr) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const std::vector<double>* v : {&tr.Fx, &tr.Fy, &tr.Mz})
    for (const double d : *v) {
      std::uint64_t b = 0;
      std::memcpy(&b, &d, sizeof b);
      for (int i = 0; i < 8; ++i) {
        h ^= (b >> (8 * i)) & 0xffu;
        h *= 1099511628211ULL;
      }
    }
  return h;
}

TEST(FloatBuild, ManoeuvreBitsMatchTheFloatGoldens) {
  const std::string path = std::string(RTIRE_SOURCE_DIR) + "/tests/replay/golden/float/manoeuvre_hashes.txt";
  std::map<std::string, std::string> now;
  for (const std::string& f : ShippedTyreFiles()) {
    const auto t = LoadTyreFile(f);
    ASSERT_EQ(t->status, Status::kOk) << f;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(TraceHash(RunManoeuvre(t->model, 2.0, 1'000'000, 1))));
    now[f.substr(f.rfind('/') + 1)] = buf;
  }
  ASSERT_GE(now.size(), 8u);
  if (test::UpdateGoldenRequested()) {
    std::ofstream out(path);
    out << "# tyre  FNV-1a of the bits of F_x, F_y, M_z over the float build's 2 s manoeuvre (test_float_build.cpp)\n";
    for (const auto& [tyre, hash] : now) out << tyre << " " << hash << "\n";
    GTEST_SKIP() << "float goldens rewritten: " << path;
  }
  std::ifstream in(path);
  ASSERT_TRUE(in) << path << " missing: run tools/update-goldens.sh";
  std::map<std::string, std::string> golden;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string tyre, hash;
    ls >> tyre >> hash;
    golden[tyre] = hash;
  }
  for (const auto& [tyre, hash] : now)
    EXPECT_EQ(hash, golden[tyre]) << tyre << ": numeric change in the float build: run tools/update-goldens.sh";
  EXPECT_EQ(golden.size(), now.size());
}

}  // namespace
}  // namespace rtire::test
