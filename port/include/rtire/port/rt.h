// rtire port: real-time thread set-up and absolute-deadline sleeping for host loops (HIL rigs,
// examples, bench/hil_loop). Never used by the core. Each call reports what the system allowed,
// so a host can say "SCHED_FIFO refused (EPERM)" instead of silently running best-effort.
// Backends: port/posix/rt.cpp (Linux: sched_setaffinity, SCHED_FIFO, mlockall, clock_nanosleep).
#pragma once

#include <cstdint>

namespace rtire::port {

/// Result of an RT set-up call: 0 on success, else the errno the system gave.
struct RtResult {
  int error = 0;
  constexpr bool ok() const noexcept { return error == 0; }
};

/// Number of CPUs this process may run on.
int AvailableCpus() noexcept;

/// Pins the calling thread to one CPU.
RtResult PinThisThread(int cpu) noexcept;

/// Gives the calling thread SCHED_FIFO at `priority` (1..99). EPERM without CAP_SYS_NICE or an
/// RLIMIT_RTPRIO allowance.
RtResult SetThisThreadFifo(int priority) noexcept;

/// Locks current and future pages in RAM (mlockall MCL_CURRENT | MCL_FUTURE): no page faults in
/// the loop once its memory has been touched.
RtResult LockAllMemory() noexcept;

/// Sleeps until the absolute CLOCK_MONOTONIC time t_ns (clock_nanosleep TIMER_ABSTIME); returns
/// at once if t_ns has passed. Retries on EINTR. RT-safe: one system call, no allocation.
void SleepUntilNs(std::int64_t t_ns) noexcept;

}  // namespace rtire::port
