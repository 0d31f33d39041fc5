// The float goldens (tests/replay/golden/float/): the inputs of every double golden log stepped
// by the float build, every output written as a hex float. This host float build writes them
// (RTIRE_UPDATE_GOLDEN=1) and checks them; the Cortex-M4F target build replays the same files
// and must match them bit for bit (tests/target/test_replay.cpp). The replay code is the
// target's own (tests/target/replay.cpp), so host and target parse and step identically.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "../target/replay.h"
#include "support/shared_data.h"

namespace rtire::test {
namespace {

std::string Slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

const char* TyreText(std::string_view name) {
  static std::map<std::string, std::string> texts;
  std::string& t = texts[std::string(name)];
  if (t.empty()) t = Slurp(std::string(RTIRE_SOURCE_DIR) + "/data/tyres/" + std::string(name) + ".tir");
  return t.empty() ? nullptr : t.c_str();
}

std::string GoldenDir() { return std::string(RTIRE_SOURCE_DIR) + "/tests/replay/golden/"; }

struct Writer {
  std::string rows;
};

void WriteRow(void* context, std::string_view inputs, const StepOutput& out, const StepDiagnostics& diag,
              const TireState& state) {
  Writer& w = *static_cast<Writer*>(context);
  double v[target::kLogOutputs];
  target::OutputValues(out, diag, state, v);
  w.rows += "r ";
  w.rows += inputs;
  char buf[64];
  for (std::size_t i = 0; i < target::kLogOutputs; ++i) {
    const bool integer = i == 0 || i == 33 || i == 36;  // health, tick, in_contact
    if (integer) std::snprintf(buf, sizeof buf, " %llu", static_cast<unsigned long long>(v[i]));
    else std::snprintf(buf, sizeof buf, " %a", v[i]);
    w.rows += buf;
  }
  w.rows += "\n";
}

// The float log of a double log: its header, the float build's rows, the end line.
std::string FloatLog(const std::string& name, const std::string& text) {
  static target::ReplayWorkspace ws;
  Writer w;
  target::ReplayResult r;
  EXPECT_TRUE(target::Replay(text, TyreText, ws, r, false, WriteRow, &w)) << r.error;
  const std::size_t first_row = text.find("\nr ") + 1;
  return "# the float build's (RTIRE_REAL=float) outputs for the inputs of tests/replay/golden/" +
         name + "\n" + text.substr(0, first_row) + w.rows + "end " + std::to_string(r.rows) + "\n";
}

class FloatGolden : public ::testing::TestWithParam<const char*> {};

TEST_P(FloatGolden, TheFloatBuildReproducesItsGolden) {
  // GIVEN a double golden log and its committed float counterpart
  const std::string name = GetParam();
  const std::string text = Slurp(GoldenDir() + name);
  ASSERT_FALSE(text.empty()) << GoldenDir() + name;
  // WHEN its inputs are stepped by this float build
  const std::string got = FloatLog(name, text);
  const std::string path = GoldenDir() + "float/" + name;
  if (test::UpdateGoldenRequested()) {
    std::ofstream(path, std::ios::binary) << got;
    GTEST_SKIP() << "float golden rewritten: " << path;
  }
  // THEN the log is the committed one byte for byte, and replaying it matches every bit
  const std::string committed = Slurp(path);
  EXPECT_TRUE(got == committed) << "numeric change: rerun with RTIRE_UPDATE_GOLDEN=1 and commit " << path;
  static target::ReplayWorkspace ws;
  target::ReplayResult r;
  ASSERT_TRUE(target::Replay(committed, TyreText, ws, r)) << r.error << " line " << r.error_line;
  EXPECT_GE(r.rows, 400u);
  EXPECT_EQ(r.mismatches, 0u) << "row " << r.first_row << " column " << r.first_column;
}

TEST(FloatGoldenCheck, ADoubleGoldenDoesNotMatchTheFloatBuild) {
  // The comparison can fail: the double build's outputs differ from this build's.
  const std::string text = Slurp(GoldenDir() + "manoeuvre_harty_car_1khz.log");
  static target::ReplayWorkspace ws;
  target::ReplayResult r;
  ASSERT_TRUE(target::Replay(text, TyreText, ws, r)) << r.error;
  EXPECT_GT(r.mismatches, r.rows / 2);
}

INSTANTIATE_TEST_SUITE_P(
    Logs, FloatGolden,
    ::testing::Values("manoeuvre_harty_car_1khz.log", "drop_stop_harty_car_1khz.log",
                      "manoeuvre_mf61_car_1khz.log", "drop_stop_mf61_car_1khz.log",
                      "manoeuvre_linear_car_1khz.log", "drop_stop_linear_car_1khz.log"));

}  // namespace
}  // namespace rtire::test
