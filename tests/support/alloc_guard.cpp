#include "alloc_guard.h"

#include <atomic>
#include <cstdlib>
#include <new>

#include <Eigen/Core>

// Under AddressSanitizer the sanitizer owns malloc and operator new: a second definition here
// would bypass its checks. The count then comes from ASan's allocation hook, which it calls for
// every malloc, calloc, realloc, aligned and operator-new allocation.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RTIRE_ALLOC_GUARD_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define RTIRE_ALLOC_GUARD_ASAN 1
#endif

namespace {
std::atomic<std::int64_t> g_allocations{0};
}

#ifdef RTIRE_ALLOC_GUARD_ASAN
extern "C" void __sanitizer_malloc_hook(const volatile void*, std::size_t) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
}
#else
void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif  // RTIRE_ALLOC_GUARD_ASAN

namespace rtire::test {

std::int64_t AllocationCount() noexcept { return g_allocations.load(std::memory_order_relaxed); }

AllocGuard::AllocGuard() noexcept : start_(AllocationCount()) {
  Eigen::internal::set_is_malloc_allowed(false);
}
AllocGuard::~AllocGuard() { Eigen::internal::set_is_malloc_allowed(true); }

}  // namespace rtire::test
