// rtire port: monotonic clock for benchmarks and diagnostics only (never used by the core).
#pragma once

#include <cstdint>

namespace rtire::port {

/// Monotonic time, ns since an arbitrary epoch.
std::int64_t MonotonicNs() noexcept;

}  // namespace rtire::port
