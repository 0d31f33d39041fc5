// The Debug build (the asan preset: Debug at -O1, no NDEBUG) keeps assert and Eigen's own checks
// live: index bounds and the EIGEN_RUNTIME_NO_MALLOC heap check. Release builds compile them out.
#include <cassert>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "rtire/types.h"
#include "support/alloc_guard.h"

namespace rtire::test {
namespace {

TEST(DebugChecks, AssertAndEigenChecksAreLive) {
#ifdef NDEBUG
  GTEST_SKIP() << "release build (NDEBUG): asserts are compiled out; the asan preset runs this";
#else
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(assert(false && "assert is live"), "assert is live");
  Vec3 v = Vec3::Zero();
  volatile int i = 3;  // not a constant: the bound is checked at run time
  EXPECT_DEATH(v(i) = 1, "index");
  // Eigen's heap check fires: the test build routes it to the allocation guard's count
  // (support/alloc_guard.h), which every allocation test reads.
  {
    const AllocGuard guard;  // switches Eigen's heap check on
    Eigen::MatrixXd m(3, 3);
    m.setZero();
    EXPECT_GE(guard.calls(HeapCall::kEigenNoMallocCheck), 1);
  }
#endif
}

}  // namespace
}  // namespace rtire::test
