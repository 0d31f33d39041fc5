#include "timer.h"

#include <thread>

namespace rtire::bench {

double NsPerTick() {
#if defined(__x86_64__)
  static const double ns_per_tick = [] {
    using Clock = std::chrono::steady_clock;
    const auto c0 = Clock::now();
    const std::uint64_t t0 = Ticks();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const auto c1 = Clock::now();
    const std::uint64_t t1 = Ticks();
    const double ns = static_cast<double>(
        std::chrono::duration_cast<std::chrono::nanoseconds>(c1 - c0).count());
    return ns / static_cast<double>(t1 - t0);
  }();
  return ns_per_tick;
#else
  return 1.0;
#endif
}

LatencyStats Summarise(std::vector<std::uint64_t>& ticks, double ns_per_tick) {
  LatencyStats s;
  s.n = ticks.size();
  if (ticks.empty()) return s;
  std::sort(ticks.begin(), ticks.end());
  auto at = [&](double q) {
    // Nearest rank: the smallest sample with at least q of the samples at or below it.
    std::size_t i = static_cast<std::size_t>(q * static_cast<double>(ticks.size()));
    if (i >= ticks.size()) i = ticks.size() - 1;
    return static_cast<double>(ticks[i]) * ns_per_tick;
  };
  double sum = 0;
  for (const std::uint64_t t : ticks) sum += static_cast<double>(t);
  s.min_ns = static_cast<double>(ticks.front()) * ns_per_tick;
  s.p50_ns = at(0.50);
  s.p99_ns = at(0.99);
  s.p999_ns = at(0.999);
  s.max_ns = static_cast<double>(ticks.back()) * ns_per_tick;
  s.mean_ns = sum / static_cast<double>(ticks.size()) * ns_per_tick;
  return s;
}

LatencyStats TimerOverhead(std::size_t n) {
  std::vector<std::uint64_t> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint64_t a = Ticks();
    const std::uint64_t b = Ticks();
    t[i] = b - a;
  }
  return Summarise(t, NsPerTick());
}

}  // namespace rtire::bench
