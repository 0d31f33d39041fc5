#include "rtire/port/rt.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <ctime>

namespace rtire::port {

int AvailableCpus() noexcept {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) != 0) return 1;
  return CPU_COUNT(&set);
}

RtResult PinThisThread(int cpu) noexcept {
  if (cpu < 0 || cpu >= CPU_SETSIZE) return RtResult{EINVAL};
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(static_cast<std::size_t>(cpu), &set);
  return RtResult{pthread_setaffinity_np(pthread_self(), sizeof(set), &set)};
}

RtResult SetThisThreadFifo(int priority) noexcept {
  sched_param sp{};
  sp.sched_priority = priority;
  return RtResult{pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp)};
}

RtResult LockAllMemory() noexcept {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) return RtResult{errno};
  return RtResult{};
}

void SleepUntilNs(std::int64_t t_ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(t_ns / 1'000'000'000);
  ts.tv_nsec = static_cast<long>(t_ns % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace rtire::port
