// Proof that code under test does not touch the heap. Every test binary links alloc_guard.cpp,
// which interposes the C allocator (malloc, calloc, realloc, free, aligned_alloc, posix_memalign,
// memalign, valloc, pvalloc) and replaces every global operator new/delete form (plain, array,
// nothrow, aligned, sized), counting each call by kind. Under AddressSanitizer, which owns the C
// allocator, the C-side calls are counted through the sanitizer's malloc/free hooks instead.
// Eigen's runtime no-malloc check is live in the test build too: eigen_assert is defined (for the
// test translation units: tests/CMakeLists.txt includes this header first in each) to
// RTIRE_TEST_EIGEN_ASSERT, which counts a failed
// check as a kind of its own, so an Eigen heap allocation inside a guard is reported even where
// NDEBUG would have compiled Eigen's own assert away.
#pragma once

#include <cstdint>

namespace rtire::test {

enum class HeapCall : int {
  kMalloc, kCalloc, kRealloc, kFree, kAlignedAlloc, kPosixMemalign, kMemalign, kValloc,
  kNew, kNewArray, kNewNothrow, kNewArrayNothrow, kNewAligned, kNewArrayAligned,
  kNewAlignedNothrow, kNewArrayAlignedNothrow, kDelete, kDeleteArray, kEigenNoMallocCheck,
  kCount
};

/// Name of a kind ("malloc", "operator new[](align_val_t)", ...).
const char* HeapCallName(HeapCall k) noexcept;

/// Calls of one kind so far in this process.
std::int64_t HeapCalls(HeapCall k) noexcept;

/// Every heap call (allocation or release, of any kind) so far in this process.
std::int64_t AllocationCount() noexcept;

/// Counts what happens between construction and allocations(); switches Eigen's runtime
/// no-malloc check on for its lifetime.
class AllocGuard {
 public:
  AllocGuard() noexcept;
  ~AllocGuard();
  AllocGuard(const AllocGuard&) = delete;
  AllocGuard& operator=(const AllocGuard&) = delete;
  /// Heap calls (any kind, frees included) since construction.
  std::int64_t allocations() const noexcept { return AllocationCount() - start_; }
  /// Calls of kind k since construction.
  std::int64_t calls(HeapCall k) const noexcept;

 private:
  std::int64_t start_;
  std::int64_t start_by_kind_[static_cast<int>(HeapCall::kCount)];
};

/// Records a failed Eigen check (eigen_assert in the test build).
void EigenAssertFailed(const char* expr) noexcept;

}  // namespace rtire::test

#define RTIRE_TEST_EIGEN_ASSERT(x) \
  ((x) ? static_cast<void>(0) : ::rtire::test::EigenAssertFailed(#x))

#ifndef eigen_assert
#define eigen_assert(x) RTIRE_TEST_EIGEN_ASSERT(x)
#endif
