// Deliberately forbidden references, one per program (RTIRE_PROBE_*): each must fail to link
// against the bare-metal port (port/baremetal/CMakeLists.txt, --wrap with no __wrap_ symbol).
// tests/target/CMakeLists.txt builds them in ctest and expects the named undefined reference:
// the proof that the link of the real programs would catch the same reference from the core.
#include <cstdio>
#include <cstdlib>

namespace rtire::target {
namespace {
void* volatile g_sink = nullptr;  // keeps the compiler from removing the allocation
volatile int g_value = 3;
#if defined(RTIRE_PROBE_THROW)
void Throw() {
  if (g_value == 3) throw static_cast<int>(g_value);
}
#endif
}  // namespace

int TargetTest() noexcept {
#if defined(RTIRE_PROBE_MALLOC)
  g_sink = std::malloc(static_cast<std::size_t>(g_value));
#elif defined(RTIRE_PROBE_NEW)
  g_sink = new int(g_value);
#elif defined(RTIRE_PROBE_THROW)
  Throw();
#elif defined(RTIRE_PROBE_PRINTF)
  static char buf[16];
  std::snprintf(buf, sizeof buf, "%d", g_value);
  g_sink = buf;
#endif
  return g_sink != nullptr ? 0 : 1;
}

}  // namespace rtire::target
