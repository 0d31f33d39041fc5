// rtire tir export-model end to end: the same bytes on every run for every built-in tyre, the
// bin output is the core writer's blob and loads, the c output is the same bytes as a source that
// compiles as C11 (exported at build time by the tool: tests/CMakeLists.txt), and bad use exits 2.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "rtire/builtin_tyres.h"
#include "rtire/law_load.h"
#include "rtire/model_blob.h"
#include "rtire/tir_cmd.h"
#include "support/tyres.h"

#if defined(RTIRE_HAVE_CLI_EXPORT)
extern "C" {
extern const unsigned char rtire_test_cli_harty_car[];
extern const std::size_t rtire_test_cli_harty_car_size;
}
#endif

namespace rtire::test {
namespace {

std::string TempPath(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir != nullptr ? dir : "/tmp") + "/rtire_test_export_" + std::to_string(getpid()) + "_" + name;
}

int Tir(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return tools::RunTir(static_cast<int>(argv.size()), argv.data());
}

std::string ReadFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

bool WriterAvailable() {
  auto t = LoadTyreText(FindBuiltinTyre("harty_car")->text);
  unsigned char buf[4096];
  std::size_t n = 0;
  return WriteModelBlob(t->model, buf, sizeof buf, n) != BlobStatus::kUnsupported;
}

TEST(ExportModel, WritesTheSameLoadableBytesTwiceForEveryBuiltinTyre) {
  if (!WriterAvailable()) GTEST_SKIP() << "this compiler has no __builtin_clear_padding (docs/embedded.md)";
  ASSERT_GE(kBuiltinTyreCount, 8u);
  for (std::size_t i = 0; i < kBuiltinTyreCount; ++i) {
    const std::string name = kBuiltinTyres[i].name;
    const std::string a = TempPath(name + "_a.bin"), b = TempPath(name + "_b.bin");
    const std::string ca = TempPath(name + "_a.c"), cb = TempPath(name + "_b.c");
    ASSERT_EQ(Tir({"export-model", "builtin:" + name, "-o", a}), 0) << name;
    ASSERT_EQ(Tir({"export-model", "builtin:" + name, "--output", b, "--format", "bin"}), 0) << name;
    ASSERT_EQ(Tir({"export-model", "builtin:" + name, "-o", ca, "--format", "c"}), 0) << name;
    ASSERT_EQ(Tir({"export-model", "builtin:" + name, "-o", cb, "--format", "c"}), 0) << name;
    const std::string bytes = ReadFile(a);
    EXPECT_EQ(bytes, ReadFile(b)) << name << ": two runs differ";
    EXPECT_EQ(ReadFile(ca), ReadFile(cb)) << name << ": two runs differ";
    EXPECT_NE(ReadFile(ca).find("rtire_model_" + name + "["), std::string::npos) << name;
    // The bytes are the core writer's blob of the parsed tyre, and they load.
    auto t = LoadTyreText(kBuiltinTyres[i].text);
    ASSERT_EQ(t->status, Status::kOk) << name;
    std::vector<unsigned char> want(ModelBlobSize(t->model.kind));
    std::size_t n = 0;
    ASSERT_EQ(WriteModelBlob(t->model, want.data(), want.size(), n), BlobStatus::kOk);
    EXPECT_EQ(bytes, std::string(want.begin(), want.end())) << name;
    Model m;
    EXPECT_EQ(LoadModelBlob(bytes.data(), bytes.size(), m), BlobStatus::kOk) << name;
    for (const std::string& p : {a, b, ca, cb}) std::remove(p.c_str());
  }
}

// tests/CMakeLists.txt runs `rtire tir export-model builtin:harty_car --format c --name
// rtire_test_cli_harty_car` at build time and compiles the output as C11 into this test.
TEST(ExportModel, GeneratedCSourceCompilesAndHoldsTheBlob) {
#if !defined(RTIRE_HAVE_CLI_EXPORT)
  GTEST_SKIP() << "this compiler's tool cannot export (no __builtin_clear_padding)";
#else
  const std::string got(reinterpret_cast<const char*>(rtire_test_cli_harty_car), rtire_test_cli_harty_car_size);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(rtire_test_cli_harty_car) % 8, 0u) << "8-byte aligned";
  Model m;
  ASSERT_EQ(LoadModelBlob(rtire_test_cli_harty_car, rtire_test_cli_harty_car_size, m), BlobStatus::kOk);
  EXPECT_EQ(m.kind, KindOf<harty::Params>());
  const std::string bin = TempPath("cli.bin");
  ASSERT_EQ(Tir({"export-model", "builtin:harty_car", "-o", bin}), 0);
  EXPECT_EQ(ReadFile(bin), got);
  std::remove(bin.c_str());
#endif
}

TEST(ExportModel, BadUseExitsTwo) {
  const std::string out = TempPath("bad.bin");
  EXPECT_EQ(Tir({"export-model"}), 2);                                    // no FILE
  EXPECT_EQ(Tir({"export-model", "builtin:harty_car"}), 2);               // no -o
  EXPECT_EQ(Tir({"export-model", "builtin:harty_car", "-o", out, "--format", "xml"}), 2);
  EXPECT_EQ(Tir({"export-model", "builtin:harty_car", "-o", out, "--name", "9lives"}), 2);
  EXPECT_EQ(Tir({"export-model", "builtin:harty_car", "-o", out, "--name", "a-b"}), 2);
  EXPECT_EQ(Tir({"export-model", "builtin:harty_car", "-o", out, "--frobnicate"}), 2);
  EXPECT_EQ(Tir({"export-model", "builtin:no_such_tyre", "-o", out}), 2);
  EXPECT_EQ(Tir({"export-model", TempPath("missing.tir"), "-o", out}), 2);
  EXPECT_EQ(Tir({"export-model", "builtin:harty_car", "-o", out, "--model", "nonsense"}), 2);
  EXPECT_EQ(Tir({"export-model", "builtin:harty_car", "-o", "/nonexistent_dir/x.bin"}), 2);
  EXPECT_EQ(Tir({"export-model", "--help"}), 0);
  // rtire tir check parses its command line with CLI11 too.
  EXPECT_EQ(Tir({"check", "builtin:harty_car", "--model", "nonsense"}), 2);
  EXPECT_EQ(Tir({"check", "builtin:harty_car", "--frobnicate"}), 2);
  EXPECT_EQ(Tir({"check"}), 2);
  EXPECT_EQ(Tir({"check", "builtin:harty_car", "--model", "harty"}), 0);
  EXPECT_EQ(Tir({"frobnicate"}), 2);
  EXPECT_EQ(Tir({"--help"}), 0);
  std::ifstream f(out);
  EXPECT_FALSE(f.good()) << "no output on bad use";
}

}  // namespace
}  // namespace rtire::test
