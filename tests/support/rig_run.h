// Running `rtire rig` in a test and reading back what it wrote (tests/rig): the command with its
// arguments, a file's bytes, a per-process output directory under TMPDIR.
#pragma once

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

#include "rtire/rig_cmd.h"

namespace rtire::test {

/// tools::RunRig with `args` (no program name), its exit status.
inline int Rig(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return tools::RunRig(static_cast<int>(argv.size()), argv.data());
}

/// The bytes of the file at `path` ("" when it cannot be read).
inline std::string Slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// $TMPDIR (or /tmp)/rtire_test_<prefix><name>_<pid>: one directory per test process.
inline std::string RigOutDir(const std::string& prefix, const std::string& name) {
  const char* tmp = std::getenv("TMPDIR");
  return std::string(tmp != nullptr ? tmp : "/tmp") + "/rtire_test_" + prefix + name + "_" + std::to_string(::getpid());
}

}  // namespace rtire::test
