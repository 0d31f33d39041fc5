// The tools' input limit (tools/rtire/text_file.h): every file a tool reads (property file,
// `rtire eval` CSV, replay log) is refused beyond kMaxInputBytes with a clear error and exit
// status 2, never read whole into memory; /dev/zero, which never ends, stands for a huge file.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "rtire/builtin_tyres.h"
#include "rtire/eval_cmd.h"
#include "rtire/replay_cmd.h"
#include "rtire/text_file.h"
#include "rtire/tyre_source.h"

namespace rtire::test {
namespace {

std::string TempPath(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir != nullptr ? dir : "/tmp") + "/rtire_test_limits_" + std::to_string(getpid()) +
         "_" + name;
}

int RunCommand(int (*cmd)(int, char**), std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return cmd(static_cast<int>(argv.size()), argv.data());
}

TEST(InputLimits, TheLimitIs64MiB) { EXPECT_EQ(tools::kMaxInputBytes, std::size_t{64} * 1024 * 1024); }

TEST(InputLimits, AFileAtTheLimitIsReadAndOneByteMoreIsRefused) {
  const std::string path = TempPath("at_limit.txt");
  const std::size_t limit = 100000;  // the same code path as the 64 MiB default, at test size
  std::ofstream(path, std::ios::binary) << std::string(limit, 'x');
  std::string text, error;
  ASSERT_TRUE(tools::ReadTextFile(path, text, error, limit)) << error;
  EXPECT_EQ(text.size(), limit);
  std::ofstream(path, std::ios::binary) << std::string(limit + 1, 'x');
  EXPECT_FALSE(tools::ReadTextFile(path, text, error, limit));
  EXPECT_EQ(error, path + ": error: larger than 100000 bytes, the tools' input limit");
  EXPECT_TRUE(text.empty());
  std::remove(path.c_str());
  EXPECT_FALSE(tools::ReadTextFile(TempPath("missing.txt"), text, error));
  EXPECT_NE(error.find("cannot open file"), std::string::npos);
}

TEST(InputLimits, EveryToolRefusesAnEndlessFile) {
  if (access("/dev/zero", R_OK) != 0) GTEST_SKIP() << "no /dev/zero";
  tools::LoadedTyre t;
  std::string error;
  EXPECT_FALSE(tools::LoadTyre("/dev/zero", ModelKind::kNone, t, error));
  EXPECT_EQ(error, "/dev/zero: error: larger than 67108864 bytes, the tools' input limit");
  EXPECT_EQ(RunCommand(tools::RunEval, {"--tir", "/dev/zero"}), 2);
  EXPECT_EQ(RunCommand(tools::RunEval, {"--in", "/dev/zero"}), 2);
  EXPECT_EQ(RunCommand(tools::RunReplay, {"check", "/dev/zero"}), 2);
}

TEST(InputLimits, WarningsPastTheDocumentCapacityAreReportedAsAndNMore) {
  // A shipped tyre plus 80 repeats of one key: 79 duplicate-key warnings, more than the 64 kept.
  const BuiltinTyre* linear = FindBuiltinTyre("linear_car");
  ASSERT_NE(linear, nullptr);
  std::string text = linear->text;
  text += "\n[EXTRA_NOTES]\n";
  for (int i = 0; i < 80; ++i) text += "NOTE = " + std::to_string(i) + "\n";
  const std::string path = TempPath("many_warnings.tir");
  std::ofstream(path, std::ios::binary) << text;
  tools::LoadedTyre t;
  std::string error;
  ASSERT_TRUE(tools::LoadTyre(path, ModelKind::kNone, t, error)) << error;
  std::remove(path.c_str());
  ASSERT_EQ(t.doc->warning_count(), tir::Document::kMaxWarnings);
  const std::size_t dropped = t.doc->dropped_warning_count();
  EXPECT_GE(dropped, 79u - tir::Document::kMaxWarnings);
  const std::string w = tools::FormatWarnings(t);
  EXPECT_NE(w.find(path + ": warning: and " + std::to_string(dropped) +
                   " more warnings (the first 64 are shown)\n"),
            std::string::npos)
      << w;
}

}  // namespace
}  // namespace rtire::test
