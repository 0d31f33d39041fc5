// Golden replay traces (runtime.md §7, §9 item 10): for every built-in tyre (data/tyres/*.tir)
// and every replay scenario, the committed log replays bit for bit in this build (the gcc, clang
// and aarch64 presets all check the same files; the float preset checks its own hashes,
// tests/float/test_float_build.cpp), recording the
// scenario again reproduces it byte for byte, and a one-bit change in a log is caught.
// To regenerate every golden after an intended numeric change: tools/update-goldens.sh (see
// docs/verification.md), and commit the new logs with the reason.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "rtire/builtin_tyres.h"
#include "replay/replay_log.h"
#include "rtire/replay_cmd.h"
#include "rtire/tyre_source.h"
#include "support/alloc_guard.h"
#include "support/shared_data.h"
#include "support/step_record.h"

using rtire::test_support::StepRecord;

namespace rtire::test {
namespace {

constexpr const char* kGoldenDir = "/tests/replay/golden/";

std::string GoldenPath(const std::string& scenario, const std::string& tyre = "harty_car") {
  return std::string(RTIRE_SOURCE_DIR) + kGoldenDir + scenario + "_" + tyre + "_1khz.log";
}

std::string Slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::vector<std::string> BuiltinNames() {
  std::vector<std::string> v;
  for (std::size_t i = 0; i < kBuiltinTyreCount; ++i) v.emplace_back(kBuiltinTyres[i].name);
  return v;
}

using GoldenCase = std::tuple<std::string, std::string>;  // scenario, built-in tyre

class Golden : public ::testing::TestWithParam<GoldenCase> {
 protected:
  std::string scenario() const { return std::get<0>(GetParam()); }
  std::string tyre() const { return std::get<1>(GetParam()); }
  std::string path() const { return GoldenPath(scenario(), tyre()); }
};

TEST_P(Golden, ReplaysBitForBit) {
  // GIVEN the committed log
  const std::string text = Slurp(path());
  ASSERT_FALSE(text.empty()) << path() << " missing: run tools/update-goldens.sh";
  // WHEN its inputs are run through a fresh Tire
  tools::ReplayCheck r;
  std::string error;
  ASSERT_TRUE(tools::CheckLog(text, r, error)) << error;
  // THEN every output of every row is identical to the last bit
  EXPECT_GE(r.rows, 400u);
  EXPECT_EQ(r.mismatches, 0u) << path() << ": " << r.first;
}

TEST_P(Golden, RecordingTheScenarioReproducesTheLog) {
  tools::ReplayRecording rec;
  std::string text, error;
  ASSERT_TRUE(tools::RecordScenario(scenario(), "builtin:" + tyre(), Dt{}, rec, error)) << error;
  ASSERT_TRUE(tools::FormatLog(rec, text, error)) << error;
  if (test::UpdateGoldenRequested()) {
    std::ofstream(path(), std::ios::binary) << text;
    GTEST_SKIP() << "golden rewritten: " << path();
  }
  EXPECT_TRUE(text == Slurp(path()))
      << path() << ": numeric change: run tools/update-goldens.sh and commit the new goldens";
}

TEST_P(Golden, ReplayStepsDoNotAllocate) {
  // GIVEN the scenario's logged inputs and a fresh Tire built as `rtire replay check` builds it
  tools::ReplayRecording rec;
  std::string error;
  ASSERT_TRUE(tools::RecordScenario(scenario(), "builtin:" + tyre(), Dt{}, rec, error)) << error;
  tools::LoadedTyre loaded;
  ASSERT_TRUE(tools::LoadTyre(rec.header.tyre, ModelKind::kNone, loaded, error)) << error;
  Tire tire;
  ASSERT_EQ(tire.Configure(loaded.model, rec.header.config, rec.header.dt), Status::kOk);
  StepRecord o;
  // WHEN the replay's step loop runs under the guard
  const AllocGuard guard;
  for (const WheelInput& in : rec.inputs) (void)tire.Step(in, o, o);  // outputs: ReplaysBitForBit
  // THEN it makes no heap call
  EXPECT_EQ(guard.allocations(), 0);
  EXPECT_EQ(guard.calls(HeapCall::kEigenNoMallocCheck), 0);
}

INSTANTIATE_TEST_SUITE_P(Traces, Golden,
                         ::testing::Combine(::testing::ValuesIn(tools::ReplayScenarioNames()),
                                            ::testing::ValuesIn(BuiltinNames())),
                         [](const ::testing::TestParamInfo<GoldenCase>& param_info) {
                           return std::get<0>(param_info.param) + "_" + std::get<1>(param_info.param);
                         });

TEST(Golden, EveryBuiltinTyreAndScenarioIsCovered) {
  // The parameter lists come from the tool's own tables, so a new tyre or scenario is covered
  // (and fails until its golden is committed); here: both lists are the expected size.
  EXPECT_GE(BuiltinNames().size(), 8u);
  EXPECT_GE(tools::ReplayScenarioNames().size(), 2u);
}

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

TEST(ReplayCheck, UsesTheCallersResolverForTheTyre) {
  // GIVEN the manoeuvre log and a resolver that serves one model it loaded itself
  const std::string text = Slurp(GoldenPath("manoeuvre"));
  tools::LoadedTyre loaded;
  std::string error;
  ASSERT_TRUE(tools::LoadTyre("builtin:harty_car", ModelKind::kNone, loaded, error)) << error;
  int calls = 0;
  std::string asked;
  const tools::TyreResolver serve = [&](const std::string& spec, std::string&) {
    ++calls;
    asked = spec;
    return &loaded.model;
  };
  // WHEN the log is checked through it
  tools::ReplayCheck r;
  ASSERT_TRUE(tools::CheckLog(text, serve, r, error)) << error;
  // THEN the resolver was asked once, for the log's tyre, and its model replays the log
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(asked, "builtin:harty_car");
  EXPECT_GE(r.rows, 400u);
  EXPECT_EQ(r.mismatches, 0u) << r.first;
  // AND a resolver's refusal is the check's error, with the line of the columns line
  const tools::TyreResolver refuse = [](const std::string&, std::string& why) -> const Model* {
    why = "refused";
    return nullptr;
  };
  EXPECT_FALSE(tools::CheckLog(text, refuse, r, error));
  EXPECT_NE(error.find("refused"), std::string::npos) << error;
  EXPECT_EQ(error.rfind("line ", 0), 0u) << error;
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

int Replay(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return tools::RunReplay(static_cast<int>(argv.size()), argv.data());
}

// `rtire replay` parses with CLI11 (tools/rtire/cli_parse.h): help 0, bad usage 2, a recorded
// log checks identical.
TEST(ReplayCommand, RecordsAndChecksThroughCli11) {
  EXPECT_EQ(Replay({"record", "--help"}), 0);
  EXPECT_EQ(Replay({"check", "--help"}), 0);
  EXPECT_EQ(Replay({"record", "--scenario", "manoeuvre", "--dt-ns", "0"}), 2);
  EXPECT_EQ(Replay({"record", "--scenario", "manoeuvre", "--dt-ns", "1ms"}), 2);
  EXPECT_EQ(Replay({"record", "--dt-ns", "1000000"}), 2) << "--scenario is required";
  EXPECT_EQ(Replay({"check"}), 2) << "LOG is required";
  EXPECT_EQ(Replay({"frobnicate"}), 2);
  const char* tmp = std::getenv("TMPDIR");
  const std::string log = std::string(tmp != nullptr ? tmp : "/tmp") + "/rtire_test_replay_cmd_" +
                          std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".log";
  ASSERT_EQ(Replay({"record", "--scenario", "drop_stop", "--out", log}), 0);
  EXPECT_EQ(Slurp(log), Slurp(GoldenPath("drop_stop"))) << "the golden is today's recording";
  EXPECT_EQ(Replay({"check", log}), 0);
  std::remove(log.c_str());
}

// ---- CI guards (support/shared_data.h): CI means CI=true and nothing else, and a golden is never
// rewritten under it.

/// Sets an environment variable for its lifetime (restores the old value or its absence).
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) {
      old_ = old;
      had_ = true;
    }
    Set(value);
  }
  ~ScopedEnv() { Set(had_ ? old_.c_str() : nullptr); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  void Set(const char* value) {
    if (value != nullptr) {
      setenv(name_, value, 1);
    } else {
      unsetenv(name_);
    }
  }
  const char* name_;
  std::string old_;
  bool had_ = false;
};

TEST(CiGuards, CiIsExactlyTrue) {
  for (const char* v : {"1", "yes", "TRUE", "", "false"}) {
    ScopedEnv ci("CI", v);
    EXPECT_FALSE(UnderCi()) << "CI=" << v;
  }
  ScopedEnv ci("CI", "true");
  EXPECT_TRUE(UnderCi());
}

TEST(CiGuards, AGoldenUpdateUnderCiFailsAndIsRefused) {
  ScopedEnv up("RTIRE_UPDATE_GOLDEN", "1");
  {
    ScopedEnv ci("CI", nullptr);
    EXPECT_TRUE(UpdateGoldenRequested());
  }
  ScopedEnv ci("CI", "true");
  bool requested = true;
  EXPECT_NONFATAL_FAILURE(requested = UpdateGoldenRequested(), "RTIRE_UPDATE_GOLDEN=1 under CI=true");
  EXPECT_FALSE(requested);
}

}  // namespace
}  // namespace rtire::test
