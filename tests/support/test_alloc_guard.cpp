// The allocation guard catches what it claims to (alloc_guard.h): one call of each C allocator
// function and of each operator new/delete form inside a guard is counted as that kind, and an
// Eigen heap allocation trips Eigen's no-malloc check (live in the test build despite NDEBUG).
// The calls go through volatile function pointers so that the compiler cannot elide the pairs.
#include <cstdlib>
#include <new>

#include <malloc.h>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "support/alloc_guard.h"

// ASan replaces the allocator: the guard counts through its hooks (alloc_guard.cpp). GCC says so
// with __SANITIZE_ADDRESS__, Clang with __has_feature.
#if defined(__SANITIZE_ADDRESS__)
#define RTIRE_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RTIRE_TEST_ASAN 1
#endif
#endif

namespace rtire::test {
namespace {

template <class F>
F Opaque(F f) {
  F volatile v = f;
  return v;
}

TEST(AllocGuard, CountsEveryCAllocatorFunction) {
  void* p = nullptr;
  const AllocGuard guard;
  p = Opaque(&std::malloc)(24);
  p = Opaque(&std::realloc)(p, 48);
  Opaque(&std::free)(p);
  p = Opaque(&std::calloc)(3, 8);
  Opaque(&std::free)(p);
  p = Opaque(&std::aligned_alloc)(64, 128);
  Opaque(&std::free)(p);
  void* q = nullptr;
  ASSERT_EQ(Opaque(&posix_memalign)(&q, 64, 100), 0);
  Opaque(&std::free)(q);
#if !defined(RTIRE_TEST_ASAN)
  p = Opaque(&memalign)(32, 40);
  Opaque(&std::free)(p);
  p = Opaque(&valloc)(10);
  Opaque(&std::free)(p);
#endif
#if defined(RTIRE_TEST_ASAN)
  // ASan's hooks see allocations and releases, not which function made them.
  EXPECT_GE(guard.calls(HeapCall::kMalloc), 5);
  EXPECT_GE(guard.calls(HeapCall::kFree), 4);
#else
  EXPECT_EQ(guard.calls(HeapCall::kMalloc), 1);
  EXPECT_EQ(guard.calls(HeapCall::kRealloc), 1);
  EXPECT_EQ(guard.calls(HeapCall::kCalloc), 1);
  EXPECT_EQ(guard.calls(HeapCall::kAlignedAlloc), 1);
  EXPECT_EQ(guard.calls(HeapCall::kPosixMemalign), 1);
  EXPECT_EQ(guard.calls(HeapCall::kMemalign), 1);
  EXPECT_EQ(guard.calls(HeapCall::kValloc), 1);
  EXPECT_EQ(guard.calls(HeapCall::kFree), 6);
#endif
  EXPECT_GT(guard.allocations(), 0);
}

struct alignas(64) Wide {
  double v[8];
};

TEST(AllocGuard, CountsEveryOperatorNewAndDeleteForm) {
  const AllocGuard guard;
  using NewFn = void* (*)(std::size_t);
  using NewNothrowFn = void* (*)(std::size_t, const std::nothrow_t&) noexcept;
  using NewAlignedFn = void* (*)(std::size_t, std::align_val_t);
  using NewAlignedNothrowFn = void* (*)(std::size_t, std::align_val_t, const std::nothrow_t&) noexcept;
  using DeleteFn = void (*)(void*) noexcept;
#if defined(__cpp_sized_deallocation)
  using DeleteSizedFn = void (*)(void*, std::size_t) noexcept;
#endif
  using DeleteAlignedFn = void (*)(void*, std::align_val_t) noexcept;
  const std::align_val_t al{64};
  Opaque<DeleteFn>(&::operator delete)(Opaque<NewFn>(&::operator new)(16));
  Opaque<DeleteFn>(&::operator delete[])(Opaque<NewFn>(&::operator new[])(16));
#if defined(__cpp_sized_deallocation)
  Opaque<DeleteSizedFn>(&::operator delete)(Opaque<NewNothrowFn>(&::operator new)(16, std::nothrow), 16);
  Opaque<DeleteSizedFn>(&::operator delete[])(Opaque<NewNothrowFn>(&::operator new[])(16, std::nothrow), 16);
#else  // clang before 19 declares the sized forms only with -fsized-deallocation
  using DeleteNothrowFn = void (*)(void*, const std::nothrow_t&) noexcept;
  Opaque<DeleteNothrowFn>(&::operator delete)(Opaque<NewNothrowFn>(&::operator new)(16, std::nothrow), std::nothrow);
  Opaque<DeleteNothrowFn>(&::operator delete[])(Opaque<NewNothrowFn>(&::operator new[])(16, std::nothrow), std::nothrow);
#endif
  Opaque<DeleteAlignedFn>(&::operator delete)(Opaque<NewAlignedFn>(&::operator new)(64, al), al);
  Opaque<DeleteAlignedFn>(&::operator delete[])(Opaque<NewAlignedFn>(&::operator new[])(64, al), al);
  Opaque<DeleteAlignedFn>(&::operator delete)(Opaque<NewAlignedNothrowFn>(&::operator new)(64, al, std::nothrow), al);
  Opaque<DeleteAlignedFn>(&::operator delete[])(
      Opaque<NewAlignedNothrowFn>(&::operator new[])(64, al, std::nothrow), al);
  // and the forms a new-expression picks for an over-aligned type
  Wide* volatile w = new Wide{};
  delete w;
  EXPECT_EQ(guard.calls(HeapCall::kNew), 1);
  EXPECT_EQ(guard.calls(HeapCall::kNewArray), 1);
  EXPECT_EQ(guard.calls(HeapCall::kNewNothrow), 1);
  EXPECT_EQ(guard.calls(HeapCall::kNewArrayNothrow), 1);
  EXPECT_EQ(guard.calls(HeapCall::kNewAligned), 2);
  EXPECT_EQ(guard.calls(HeapCall::kNewArrayAligned), 1);
  EXPECT_EQ(guard.calls(HeapCall::kNewAlignedNothrow), 1);
  EXPECT_EQ(guard.calls(HeapCall::kNewArrayAlignedNothrow), 1);
  EXPECT_EQ(guard.calls(HeapCall::kDelete), 5);
  EXPECT_EQ(guard.calls(HeapCall::kDeleteArray), 4);
}

TEST(AllocGuard, EigenHeapAllocationTripsTheNoMallocCheck) {
  // GIVEN a guard (Eigen's malloc is forbidden) WHEN a dynamic-size matrix is made
  const AllocGuard guard;
  {
    Eigen::MatrixXd m(Opaque(8), Opaque(8));
    m.setZero();
    EXPECT_EQ(m.sum(), 0.0);
  }
  // THEN Eigen's own check fired (not compiled away by NDEBUG) and the allocation was counted
  EXPECT_EQ(guard.calls(HeapCall::kEigenNoMallocCheck), 1);
  EXPECT_GE(guard.allocations(), 2);
}

TEST(AllocGuard, QuietCodeCountsNothing) {
  double sink = 0;
  const AllocGuard guard;
  for (int i = 0; i < 100; ++i) sink += Eigen::Matrix3d::Identity().trace();
  EXPECT_EQ(guard.allocations(), 0);
  EXPECT_EQ(sink, 300.0);
}

}  // namespace
}  // namespace rtire::test
