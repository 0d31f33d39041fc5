// Proof that code under test does not touch the heap: this test binary replaces the global
// operator new/delete with counting versions, and the guard also switches Eigen's runtime
// no-malloc check on (EIGEN_RUNTIME_NO_MALLOC is a PUBLIC definition of rtire::core).
#pragma once

#include <cstdint>

namespace rtire::test {

/// Number of operator new calls so far in this process.
std::int64_t AllocationCount() noexcept;

class AllocGuard {
 public:
  AllocGuard() noexcept;
  ~AllocGuard();
  AllocGuard(const AllocGuard&) = delete;
  AllocGuard& operator=(const AllocGuard&) = delete;
  /// Allocations since construction.
  std::int64_t allocations() const noexcept { return AllocationCount() - start_; }

 private:
  std::int64_t start_;
};

}  // namespace rtire::test
