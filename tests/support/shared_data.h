// Locating ../shared/data (CI has it beside the clone; a user's clone may not).
#pragma once

#include <string>

#include <gtest/gtest.h>

namespace rtire::test {

/// Directory of the shared reference data, or "" when absent. RTIRE_SHARED_DATA (env) overrides
/// the build-time default <source>/../shared/data.
std::string SharedDataDir();

/// Path below the shared data directory.
inline std::string SharedData(const std::string& rel) { return SharedDataDir() + "/" + rel; }

}  // namespace rtire::test

/// Skips the current test with a clear message when ../shared/data is absent.
#define RTIRE_REQUIRE_SHARED_DATA()                                                      \
  do {                                                                                   \
    if (::rtire::test::SharedDataDir().empty())                                          \
      GTEST_SKIP() << "reference data ../shared/data not found (set RTIRE_SHARED_DATA); " \
                      "this test needs the project's shared reference tables";           \
  } while (0)
