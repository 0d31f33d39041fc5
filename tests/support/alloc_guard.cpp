#include "alloc_guard.h"

#include <atomic>
#include <cstdlib>
#include <new>

#include <Eigen/Core>

namespace {
std::atomic<std::int64_t> g_allocations{0};
}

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

namespace rtire::test {

std::int64_t AllocationCount() noexcept { return g_allocations.load(std::memory_order_relaxed); }

AllocGuard::AllocGuard() noexcept : start_(AllocationCount()) {
  Eigen::internal::set_is_malloc_allowed(false);
}
AllocGuard::~AllocGuard() { Eigen::internal::set_is_malloc_allowed(true); }

}  // namespace rtire::test
