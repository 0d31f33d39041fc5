// rtire bench: the per-call timer and latency statistics (bench-only).
//
// On x86-64 the timer reads the TSC fenced on both sides (lfence; rdtsc; lfence), so the timed
// call cannot start before the first read nor finish after the second. The TSC rate is
// calibrated once against CLOCK_MONOTONIC. Elsewhere it falls back to std::chrono::steady_clock.
// Either way the timer has its own cost: every latency figure is reported beside the latency of
// an empty timed region measured the same way (rule 18 of the style guide).
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <vector>

namespace rtire::bench {

#if defined(__x86_64__)
inline constexpr const char* kTimerName = "tsc (lfence; rdtsc; lfence)";
// asm volatile with a memory clobber: the compiler may not move the timed call across it.
inline std::uint64_t Ticks() noexcept {
  std::uint32_t lo = 0, hi = 0;
  asm volatile("lfence\n\trdtsc\n\tlfence" : "=a"(lo), "=d"(hi) : : "memory");
  return (static_cast<std::uint64_t>(hi) << 32) | lo;
}
#else
inline constexpr const char* kTimerName = "std::chrono::steady_clock";
inline std::uint64_t Ticks() noexcept {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(
          std::chrono::steady_clock::now().time_since_epoch())
          .count());
}
#endif

/// Nanoseconds per tick, calibrated over ~20 ms against steady_clock (1.0 for steady_clock).
double NsPerTick();

/// Order statistics of a sample of durations, ns.
struct LatencyStats {
  double min_ns = 0, p50_ns = 0, p99_ns = 0, p999_ns = 0, max_ns = 0, mean_ns = 0;
  std::size_t n = 0;
};

/// Sorts `ticks` in place and converts (nearest-rank percentiles).
LatencyStats Summarise(std::vector<std::uint64_t>& ticks, double ns_per_tick);

/// Latency of an empty timed region (two back-to-back timer reads), `n` samples.
LatencyStats TimerOverhead(std::size_t n);

}  // namespace rtire::bench
