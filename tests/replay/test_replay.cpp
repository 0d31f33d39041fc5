// Golden replay traces (runtime.md §7, §9 item 10): the committed logs replay bit for bit in
// this build (GCC and Clang builds both check the same files), recording the scenarios again
// reproduces them byte for byte, and a one-bit change in a log is caught.
// To regenerate after an intended numeric change: RTIRE_UPDATE_GOLDEN=1 ctest -R Replay, and
// commit the new logs with the change.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "rtire/replay_log.h"

namespace rtire::test {
namespace {

std::string GoldenPath(const std::string& name) {
  return std::string(RTIRE_SOURCE_DIR) + "/tests/replay/golden/" + name + "_harty_car_1khz.log";
}

std::string Slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

class Golden : public ::testing::TestWithParam<const char*> {};

TEST_P(Golden, ReplaysBitForBit) {
  // GIVEN the committed log
  const std::string text = Slurp(GoldenPath(GetParam()));
  ASSERT_FALSE(text.empty()) << GoldenPath(GetParam());
  // WHEN its inputs are run through a fresh Tire
  tools::ReplayCheck r;
  std::string error;
  ASSERT_TRUE(tools::CheckLog(text, r, error)) << error;
  // THEN every output of every row is identical to the last bit
  EXPECT_GE(r.rows, 400u);
  EXPECT_EQ(r.mismatches, 0u) << r.first;
}

TEST_P(Golden, RecordingTheScenarioReproducesTheLog) {
  tools::ReplayRecording rec;
  std::string text, error;
  ASSERT_TRUE(tools::RecordScenario(GetParam(), "builtin:harty_car", Dt{}, rec, error)) << error;
  ASSERT_TRUE(tools::FormatLog(rec, text, error)) << error;
  if (const char* up = std::getenv("RTIRE_UPDATE_GOLDEN"); up != nullptr && std::string(up) == "1") {
    std::ofstream(GoldenPath(GetParam()), std::ios::binary) << text;
    GTEST_SKIP() << "golden rewritten: " << GoldenPath(GetParam());
  }
  EXPECT_TRUE(text == Slurp(GoldenPath(GetParam())))
      << "numeric change: rerun with RTIRE_UPDATE_GOLDEN=1 and commit the new golden";
}

INSTANTIATE_TEST_SUITE_P(Traces, Golden, ::testing::Values("manoeuvre", "drop_stop"));

TEST(ReplayCheck, DetectsAOneBitChange) {
  // GIVEN the manoeuvre log with the last hex digit of one F_y value changed
  std::string text = Slurp(GoldenPath("manoeuvre"));
  const std::size_t row = text.find("\nr ", text.size() / 2);
  ASSERT_NE(row, std::string::npos);
  std::size_t pos = row + 1;
  for (int field = 0; field < 1 + 31 + 2; ++field) pos = text.find(' ', pos) + 1;  // to out.Fy_N
  const std::size_t p_exp = text.find('p', pos);
  char& digit = text[p_exp - 1];
  digit = digit == '0' ? '1' : '0';
  tools::ReplayCheck r;
  std::string error;
  ASSERT_TRUE(tools::CheckLog(text, r, error)) << error;
  // THEN the check reports exactly that row
  EXPECT_EQ(r.mismatches, 1u);
  EXPECT_NE(r.first.find("out.Fy_N"), std::string::npos) << r.first;
}

TEST(ReplayCheck, RejectsATruncatedLog) {
  const std::string text = Slurp(GoldenPath("drop_stop"));
  tools::ReplayCheck r;
  std::string error;
  EXPECT_FALSE(tools::CheckLog(text.substr(0, text.size() / 2), r, error));
  EXPECT_FALSE(error.empty());
}

// Inputs the fuzzer target fuzz_replay_log checks (tests/fuzz/corpus/replay_log/regress_*):
// each malformed header gives an error naming the line, never a crash or a silently wrong value.
TEST(ReplayCheck, MalformedHeaderLinesAreErrors) {
  const struct {
    const char* text;
    const char* error;
  } cases[] = {
      {"rtire-replay 1\n \t\r\n", "log has no end line (truncated?)"},  // blanks only: skipped
      {"rtire-replay 1\ndt_ns 1ms\nend 0\n", "line 2: dt_ns is not an integer: 1ms"},
      {"rtire-replay 1\ndt_ns 99999999999999999999\nend 0\n",
       "line 2: dt_ns is not an integer: 99999999999999999999"},
      {"rtire-replay 1\nconfig transient 1 road_mu\nend 0\n",
       "line 2: config expects KEY VALUE pairs; road_mu has no value"},
  };
  for (const auto& c : cases) {
    tools::ReplayCheck r;
    std::string error;
    EXPECT_FALSE(tools::CheckLog(c.text, r, error)) << c.text;
    EXPECT_EQ(error, c.error) << c.text;
  }
}

}  // namespace
}  // namespace rtire::test
