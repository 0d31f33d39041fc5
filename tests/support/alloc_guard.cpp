// See alloc_guard.h. The C allocator is interposed by defining its functions in the executable
// (they preempt libc's) and forwarding to glibc's own entry points (__libc_malloc, ...), so no
// dlsym (which itself allocates) is needed. They are defined with default visibility so the
// executable exports them even under -fvisibility=hidden (Clang hides them otherwise): the shared
// libraries a test loads (librtire.so, the FMU) resolve their malloc and free to these
// (ctest alloc_guard_exports checks the dynamic symbols).
#include "alloc_guard.h"

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <new>

#include <Eigen/Core>

#if defined(__SANITIZE_ADDRESS__)
#define RTIRE_ALLOC_GUARD_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RTIRE_ALLOC_GUARD_ASAN 1
#endif
#endif

namespace {

constexpr int kKinds = static_cast<int>(rtire::test::HeapCall::kCount);
std::atomic<std::int64_t> g_calls[kKinds];
std::atomic<std::int64_t> g_total{0};

inline void Count(rtire::test::HeapCall k) noexcept {
  g_calls[static_cast<int>(k)].fetch_add(1, std::memory_order_relaxed);
  g_total.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

using rtire::test::HeapCall;

// ---- the C allocator ---------------------------------------------------------------------------
#if defined(RTIRE_ALLOC_GUARD_ASAN)
// ASan owns malloc and friends; its hooks see every C-side allocation and release.
extern "C" int __sanitizer_install_malloc_and_free_hooks(void (*)(const volatile void*, std::size_t),
                                                         void (*)(const volatile void*));
namespace {
void AsanMallocHook(const volatile void*, std::size_t) { Count(HeapCall::kMalloc); }
void AsanFreeHook(const volatile void*) { Count(HeapCall::kFree); }
[[maybe_unused]] const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(AsanMallocHook, AsanFreeHook);
}  // namespace
#define RTIRE_RAW_MALLOC(n) std::malloc(n)
#define RTIRE_RAW_FREE(p) std::free(p)
#define RTIRE_RAW_MEMALIGN(a, n) std::aligned_alloc(a, n)
#define RTIRE_COUNT_C(k) static_cast<void>(0)
#else
#define RTIRE_EXPORTED __attribute__((visibility("default")))
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
void* __libc_memalign(std::size_t, std::size_t);
void* __libc_valloc(std::size_t);
void* __libc_pvalloc(std::size_t);

RTIRE_EXPORTED void* malloc(std::size_t n) {
  Count(HeapCall::kMalloc);
  return __libc_malloc(n);
}
RTIRE_EXPORTED void* calloc(std::size_t n, std::size_t size) {
  Count(HeapCall::kCalloc);
  return __libc_calloc(n, size);
}
RTIRE_EXPORTED void* realloc(void* p, std::size_t n) {
  Count(HeapCall::kRealloc);
  return __libc_realloc(p, n);
}
RTIRE_EXPORTED void free(void* p) {
  if (p != nullptr) Count(HeapCall::kFree);
  __libc_free(p);
}
RTIRE_EXPORTED void* aligned_alloc(std::size_t alignment, std::size_t n) {
  Count(HeapCall::kAlignedAlloc);
  return __libc_memalign(alignment, n);
}
RTIRE_EXPORTED int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  Count(HeapCall::kPosixMemalign);
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
RTIRE_EXPORTED void* memalign(std::size_t alignment, std::size_t n) {
  Count(HeapCall::kMemalign);
  return __libc_memalign(alignment, n);
}
RTIRE_EXPORTED void* valloc(std::size_t n) {
  Count(HeapCall::kValloc);
  return __libc_valloc(n);
}
RTIRE_EXPORTED void* pvalloc(std::size_t n) {
  Count(HeapCall::kValloc);
  return __libc_pvalloc(n);
}
}  // extern "C"
#define RTIRE_RAW_MALLOC(n) __libc_malloc(n)
#define RTIRE_RAW_FREE(p) __libc_free(p)
#define RTIRE_RAW_MEMALIGN(a, n) __libc_memalign(a, n)
#endif

// ---- operator new / delete: every replaceable form ([new.delete]) -----------------------------
namespace {
void* NewOrNull(std::size_t n) noexcept { return RTIRE_RAW_MALLOC(n == 0 ? 1 : n); }
void* NewAlignedOrNull(std::size_t n, std::align_val_t a) noexcept {
  const std::size_t al = static_cast<std::size_t>(a) < sizeof(void*) ? sizeof(void*) : static_cast<std::size_t>(a);
  return RTIRE_RAW_MEMALIGN(al, ((n == 0 ? 1 : n) + al - 1) / al * al);
}
void* NewOrThrow(void* p) {
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
void Release(void* p, HeapCall k) noexcept {
  if (p == nullptr) return;
  Count(k);
  RTIRE_RAW_FREE(p);
}
}  // namespace

void* operator new(std::size_t n) { Count(HeapCall::kNew); return NewOrThrow(NewOrNull(n)); }
void* operator new[](std::size_t n) { Count(HeapCall::kNewArray); return NewOrThrow(NewOrNull(n)); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  Count(HeapCall::kNewNothrow);
  return NewOrNull(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  Count(HeapCall::kNewArrayNothrow);
  return NewOrNull(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  Count(HeapCall::kNewAligned);
  return NewOrThrow(NewAlignedOrNull(n, a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
  Count(HeapCall::kNewArrayAligned);
  return NewOrThrow(NewAlignedOrNull(n, a));
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  Count(HeapCall::kNewAlignedNothrow);
  return NewAlignedOrNull(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  Count(HeapCall::kNewArrayAlignedNothrow);
  return NewAlignedOrNull(n, a);
}
void operator delete(void* p) noexcept { Release(p, HeapCall::kDelete); }
void operator delete[](void* p) noexcept { Release(p, HeapCall::kDeleteArray); }
void operator delete(void* p, std::size_t) noexcept { Release(p, HeapCall::kDelete); }
void operator delete[](void* p, std::size_t) noexcept { Release(p, HeapCall::kDeleteArray); }
void operator delete(void* p, const std::nothrow_t&) noexcept { Release(p, HeapCall::kDelete); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { Release(p, HeapCall::kDeleteArray); }
void operator delete(void* p, std::align_val_t) noexcept { Release(p, HeapCall::kDelete); }
void operator delete[](void* p, std::align_val_t) noexcept { Release(p, HeapCall::kDeleteArray); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { Release(p, HeapCall::kDelete); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { Release(p, HeapCall::kDeleteArray); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { Release(p, HeapCall::kDelete); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  Release(p, HeapCall::kDeleteArray);
}

namespace rtire::test {

const char* HeapCallName(HeapCall k) noexcept {
  switch (k) {
    case HeapCall::kMalloc: return "malloc";
    case HeapCall::kCalloc: return "calloc";
    case HeapCall::kRealloc: return "realloc";
    case HeapCall::kFree: return "free";
    case HeapCall::kAlignedAlloc: return "aligned_alloc";
    case HeapCall::kPosixMemalign: return "posix_memalign";
    case HeapCall::kMemalign: return "memalign";
    case HeapCall::kValloc: return "valloc/pvalloc";
    case HeapCall::kNew: return "operator new";
    case HeapCall::kNewArray: return "operator new[]";
    case HeapCall::kNewNothrow: return "operator new(nothrow)";
    case HeapCall::kNewArrayNothrow: return "operator new[](nothrow)";
    case HeapCall::kNewAligned: return "operator new(align_val_t)";
    case HeapCall::kNewArrayAligned: return "operator new[](align_val_t)";
    case HeapCall::kNewAlignedNothrow: return "operator new(align_val_t, nothrow)";
    case HeapCall::kNewArrayAlignedNothrow: return "operator new[](align_val_t, nothrow)";
    case HeapCall::kDelete: return "operator delete";
    case HeapCall::kDeleteArray: return "operator delete[]";
    case HeapCall::kEigenNoMallocCheck: return "Eigen no-malloc check";
    case HeapCall::kCount: break;
  }
  return "?";
}

std::int64_t HeapCalls(HeapCall k) noexcept { return g_calls[static_cast<int>(k)].load(std::memory_order_relaxed); }

std::int64_t AllocationCount() noexcept { return g_total.load(std::memory_order_relaxed); }

void EigenAssertFailed(const char* expr) noexcept {
  Count(HeapCall::kEigenNoMallocCheck);
  std::fprintf(stderr, "Eigen check failed inside the test build: %s\n", expr);
}

AllocGuard::AllocGuard() noexcept : start_(AllocationCount()) {
  for (int k = 0; k < kKinds; ++k) start_by_kind_[k] = HeapCalls(static_cast<HeapCall>(k));
  Eigen::internal::set_is_malloc_allowed(false);
}
AllocGuard::~AllocGuard() { Eigen::internal::set_is_malloc_allowed(true); }

std::int64_t AllocGuard::calls(HeapCall k) const noexcept {
  return HeapCalls(k) - start_by_kind_[static_cast<int>(k)];
}

}  // namespace rtire::test
