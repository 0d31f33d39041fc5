// rtire eval end to end: exact round-trip output, defaults, and one-line errors with file, line
// and column and no partial output.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "rtire/eval_cmd.h"
#include "rtire/tir_cmd.h"
#include "rtire/model.h"
#include "support/csv.h"
#include "support/shared_data.h"
#include "support/tyres.h"

namespace rtire::test {
namespace {

std::string TempPath(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  // per process: several checkouts run these tests at once
  return std::string(dir != nullptr ? dir : "/tmp") + "/rtire_test_eval_" + std::to_string(getpid()) + "_" + name;
}

int Eval(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return tools::RunEval(static_cast<int>(argv.size()), argv.data());
}

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(Eval, OutputRoundTripsExactlyAndMatchesTheLaw) {
  const std::string in = TempPath("in.csv"), out = TempPath("out.csv");
  Write(in, "alpha_rad,fz_n,kappa,gamma_rad,vx_mps\n0.05,1000,0.1,0.02,-5\n-0.3,2500,-0.9,0,12\n");
  std::remove(out.c_str());
  ASSERT_EQ(Eval({"--in", in, "--out", out}), 0);
  CsvTable t;
  ASSERT_TRUE(ReadCsv(out, t));
  ASSERT_EQ(t.header[0], "fx_n");
  ASSERT_EQ(t.rows.size(), 2u);
  const auto tyre = LoadTyreFile(std::string(RTIRE_SOURCE_DIR) + "/data/tyres/harty_tg2.tir");
  ASSERT_EQ(tyre->status, Status::kOk);
  const ForceOutput f = Evaluate(tyre->model, MakeSteadyState(SlipInput{1000, 0.1, 0.05, 0.02, 0, -5}));
  EXPECT_EQ(t.Num(0, "fx_n"), f.Fx_N);  // bit-exact through the text
  EXPECT_EQ(t.Num(0, "fy_n"), f.Fy_N);
  EXPECT_EQ(t.Num(0, "mz_nm"), f.Mz_Nm);
  EXPECT_GT(t.Num(0, "fx_n"), 0.0) << "ISO: kappa > 0 gives F_x > 0 in either direction";
  EXPECT_EQ(t.Str(1, "flags"), "saturated");
}

TEST(Eval, PenetrationInputUsesTheVerticalLaw) {
  const std::string in = TempPath("pen.csv"), out = TempPath("pen_out.csv");
  Write(in, "pen_m,pen_rate_mps\n0.01,0.1\n");
  ASSERT_EQ(Eval({"--in", in, "--out", out, "--tir", "builtin:harty_car", "--extras"}), 0);
  CsvTable t;
  ASSERT_TRUE(ReadCsv(out, t));
  EXPECT_DOUBLE_EQ(t.Num(0, "fz_n"), 210000.0 * 0.01 + 500.0 * 0.1);
  EXPECT_DOUBLE_EQ(t.Num(0, "sigma_y_m"), 0.4);
}

TEST(Eval, BadInputGivesAnErrorAndNoOutput) {
  const std::string out = TempPath("bad_out.csv");
  const struct {
    const char* text;
  } cases[] = {{"fz_n,kapa\n1000,0\n"},        // unknown column
               {"fz_n,kappa\n1000,0.1x\n"},    // malformed number
               {"kappa\n0.1\n"},               // neither fz_n nor pen_m
               {"fz_n,kappa\n1000\n"}};        // short row
  for (const auto& c : cases) {
    const std::string in = TempPath("bad.csv");
    Write(in, c.text);
    std::remove(out.c_str());
    EXPECT_EQ(Eval({"--in", in, "--out", out}), 2) << c.text;
    EXPECT_FALSE(std::ifstream(out).good()) << "no partial output for: " << c.text;
  }
  EXPECT_EQ(Eval({"--in", TempPath("does_not_exist.csv")}), 2);
  EXPECT_EQ(Eval({"--tir", TempPath("missing.tir")}), 2);
  EXPECT_EQ(Eval({"--model", "no_such_model"}), 2);
}

int Tir(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return tools::RunTir(static_cast<int>(argv.size()), argv.data());
}

TEST(TirCheck, PassesTheShippedTyresAndFlagsTheUnstableModel) {
  for (const char* t : {"builtin:harty_tg2", "builtin:harty_car", "builtin:mf61_car"}) EXPECT_EQ(Tir({"check", t}), 0) << t;
  EXPECT_NE(Tir({"check", TempPath("none.tir")}), 0);
  RTIRE_REQUIRE_SHARED_DATA();
  EXPECT_NE(Tir({"check", SharedData("tir/mfeval/Model_Unstable.tir")}), 0);
  EXPECT_EQ(Tir({"check", SharedData("tir/mfeval/MagicFormula61_Parameters.tir")}), 0);
}

TEST(Eval, UseModeSelectsMfevalSwitchesForMagicFormulaOnly) {
  const std::string in = TempPath("um.csv"), a = TempPath("um_a.csv"), b = TempPath("um_b.csv");
  Write(in, "fz_n,kappa,alpha_rad,phit_1pm\n4000,0.05,0.05,0.2\n");
  ASSERT_EQ(Eval({"--tir", "builtin:mf61_car", "--in", in, "--out", a, "--use-mode", "111"}), 0);
  ASSERT_EQ(Eval({"--tir", "builtin:mf61_car", "--in", in, "--out", b, "--use-mode", "112"}), 0);
  CsvTable ta, tb;
  ASSERT_TRUE(ReadCsv(a, ta));
  ASSERT_TRUE(ReadCsv(b, tb));
  EXPECT_NE(ta.Num(0, "mz_nm"), tb.Num(0, "mz_nm")) << "turn slip on changes M_z";
  EXPECT_EQ(Eval({"--in", in, "--out", a, "--use-mode", "111"}), 2) << "Harty has no use modes";
  EXPECT_EQ(Eval({"--tir", "builtin:mf61_car", "--in", in, "--use-mode", "333"}), 2);
}

TEST(Eval, KappaRunningTakesReferenceTablesInTheAdamsAndMfevalConvention) {
  // GIVEN rows forward and reverse with the same kappa column
  const std::string in = TempPath("kr.csv"), iso = TempPath("kr_iso.csv"), run = TempPath("kr_run.csv"),
                    neg = TempPath("kr_neg.csv"), negin = TempPath("kr_negin.csv");
  Write(in, "fz_n,kappa,alpha_rad,vx_mps\n3000,0.08,0.02,15\n3000,0.08,0.02,-15\n");
  Write(negin, "fz_n,kappa,alpha_rad,vx_mps\n3000,0.08,0.02,15\n3000,-0.08,0.02,-15\n");
  for (const char* tyre : {"builtin:harty_car", "builtin:mf61_car", "builtin:fiala_car"}) {
    ASSERT_EQ(Eval({"--tir", tyre, "--in", in, "--out", iso}), 0);
    ASSERT_EQ(Eval({"--tir", tyre, "--in", in, "--out", run, "--kappa", "running"}), 0);
    ASSERT_EQ(Eval({"--tir", tyre, "--in", negin, "--out", neg, "--kappa", "iso"}), 0);
    CsvTable ti, tr, tn;
    ASSERT_TRUE(ReadCsv(iso, ti));
    ASSERT_TRUE(ReadCsv(run, tr));
    ASSERT_TRUE(ReadCsv(neg, tn));
    // THEN forward the conventions agree to the bit; in reverse "running" is the ISO row with
    // kappa negated, to the bit
    EXPECT_EQ(tr.Num(0, "fx_n"), ti.Num(0, "fx_n")) << tyre;
    EXPECT_EQ(tr.Num(1, "fx_n"), tn.Num(1, "fx_n")) << tyre;
    EXPECT_EQ(tr.Num(1, "mz_nm"), tn.Num(1, "mz_nm")) << tyre;
    // a driving running-direction slip pushes along the motion (backwards), the ISO one forwards
    EXPECT_LT(tr.Num(1, "fx_n"), 0.0) << tyre;
    EXPECT_GT(ti.Num(1, "fx_n"), 0.0) << tyre;
  }
  // AND a bad value or an unknown option is an error with exit status 2
  EXPECT_EQ(Eval({"--in", in, "--kappa", "sae"}), 2);
  EXPECT_EQ(Eval({"--in", in, "--kappa"}), 2);
  EXPECT_EQ(Eval({"--in", in, "--use-mode", "11x"}), 2);
  EXPECT_EQ(Eval({"--in", in, "--frobnicate"}), 2);
}

}  // namespace
}  // namespace rtire::test
