#include "shared_data.h"

#include <cstdio>
#include <cstdlib>
#include <sys/stat.h>

namespace rtire::test {

std::string SharedDataCandidate() {
  const char* env = std::getenv("RTIRE_SHARED_DATA");
  return (env != nullptr && *env != '\0') ? std::string(env) : std::string(RTIRE_SHARED_DATA_DEFAULT);
}

std::string SharedDataDir() {
  const std::string dir = SharedDataCandidate();
  struct stat st {};
  if (stat((dir + "/harty").c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) return {};
  return dir;
}

bool UnderCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string(ci) == "true";
}

bool UpdateGoldenRequested() {
  const char* up = std::getenv("RTIRE_UPDATE_GOLDEN");
  if (up == nullptr || std::string(up) != "1") return false;
  if (UnderCi()) {
    ADD_FAILURE() << "RTIRE_UPDATE_GOLDEN=1 under CI=true: CI never rewrites a golden; the test "
                     "compares with the committed file";
    return false;
  }
  return true;
}

void ReportReference(const std::string& suite, const std::string& what, std::size_t rows,
                     std::size_t values, double worst_error, const std::string& unit) {
  std::printf("[reference] %s %s: %zu rows, %zu values, worst error %.3g (%s)\n", suite.c_str(),
              what.c_str(), rows, values, worst_error, unit.c_str());
  ::testing::Test::RecordProperty("reference_values", std::to_string(values));
  const char* path = std::getenv("RTIRE_REFERENCE_COUNTS");
  if (path == nullptr || *path == '\0') return;
  // One short line per test in append mode: ctest -j runs tests as separate processes, and
  // O_APPEND writes of this size are not interleaved.
  if (std::FILE* f = std::fopen(path, "a")) {
    std::fprintf(f, "%s %zu\n", suite.c_str(), values);
    std::fclose(f);
  }
}

}  // namespace rtire::test
