// Locating ../shared/data (CI has it beside the clone; a user's clone may not), and reporting
// what each reference test compared.
#pragma once

#include <cstddef>
#include <string>

#include <gtest/gtest.h>

namespace rtire::test {

/// Directory of the shared reference data, or "" when absent. RTIRE_SHARED_DATA (env) overrides
/// the build-time default <source>/../shared/data.
std::string SharedDataDir();

/// The directory SharedDataDir() looks in (for messages).
std::string SharedDataCandidate();

/// Path below the shared data directory.
inline std::string SharedData(const std::string& rel) { return SharedDataDir() + "/" + rel; }

/// True when CI=true, the one definition of CI in every script and test (tools/run-tests.sh,
/// tests/downstream/run.sh, tests/target/missing_data.cmake, bench/*.sh, tools/update-goldens.sh):
/// reference data must exist, guards must run, goldens are never rewritten.
bool UnderCi();

/// True when RTIRE_UPDATE_GOLDEN=1 asks the calling test to rewrite its golden file. Under CI=true
/// it records a test failure and returns false (the test then compares with the committed file):
/// CI never rewrites a golden and skips the comparison.
bool UpdateGoldenRequested();

/// One reference test's tally: prints "[reference] <suite> <what>: N rows, M values, worst error E
/// (<unit>)" and, when RTIRE_REFERENCE_COUNTS names a file, appends "<suite> <values>" to it
/// (tools/run-tests.sh sums the file per suite after each preset's ctest).
void ReportReference(const std::string& suite, const std::string& what, std::size_t rows,
                     std::size_t values, double worst_error, const std::string& unit);

}  // namespace rtire::test

/// Without ../shared/data: fails under CI=true (a reference test must not vanish in CI), and
/// skips with a clear message in a user's clone.
#define RTIRE_REQUIRE_SHARED_DATA()                                                            \
  do {                                                                                         \
    if (::rtire::test::SharedDataDir().empty()) {                                              \
      if (::rtire::test::UnderCi())                                                            \
        FAIL() << "CI is set and the reference data is missing (looked in "                    \
               << ::rtire::test::SharedDataCandidate()                                         \
               << "; set RTIRE_SHARED_DATA): reference tests must not skip in CI";             \
      GTEST_SKIP() << "reference data not found in " << ::rtire::test::SharedDataCandidate()   \
                   << " (set RTIRE_SHARED_DATA); this test needs the project's shared "        \
                      "reference tables";                                                      \
    }                                                                                          \
  } while (0)
