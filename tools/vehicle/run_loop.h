// The fixed-step loop every manoeuvre runs: the history, the per-step compute time and, with
// --realtime, the pacing at the wall clock.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "rtire/port/clock.h"
#include "rtire/port/rt.h"
#include "vehicle/drive.h"

namespace rtire::vehicle {

/// The q-quantile (0 ... 1) of the samples (nearest rank below), 0 when there are none.
double Percentile(std::vector<std::int64_t> v, double q);

/// Runs `sim` for `duration_s`; `driver(t, pose, last_output)` gives each step's input.
template <typename Driver>
void Loop(Sim& sim, double duration_s, double dt_s, bool realtime, Driver&& driver, DriveResult& out) {
  const auto n = static_cast<std::size_t>(std::llround(duration_s / dt_s));
  out.rows.clear();
  out.rows.reserve(n + 1);
  std::vector<std::int64_t> compute_ns;
  compute_ns.reserve(n + 1);
  const auto dt_ns = static_cast<std::int64_t>(std::llround(dt_s * 1e9));
  std::int64_t deadline_ns = 0;
  if (realtime) {
    const port::RtResult lock = port::LockAllMemory();
    const port::RtResult fifo = port::SetThisThreadFifo(80);
    out.timing.rt_setup = std::string("mlockall ") + (lock.ok() ? "ok" : "refused (errno " + std::to_string(lock.error) + ")") +
                          ", SCHED_FIFO 80 " + (fifo.ok() ? "ok" : "refused (errno " + std::to_string(fifo.error) + ")");
    deadline_ns = port::MonotonicNs() + dt_ns;
  }
  VehicleOutput last{};
  for (std::size_t i = 0; i <= n; ++i) {
    Row row;
    row.t_s = sim.time_s();
    row.pose = sim.pose();
    row.in = driver(row.t_s, row.pose, last);
    const std::int64_t t0 = port::MonotonicNs();
    last = sim.Step(row.in);
    const std::int64_t t1 = port::MonotonicNs();
    compute_ns.push_back(t1 - t0);
    row.out = last;
    out.rows.push_back(row);
    if (out.record_states) out.states.push_back(sim.StateBytes());
    if (realtime) {
      if (t1 > deadline_ns) ++out.timing.overruns;
      port::SleepUntilNs(deadline_ns);
      deadline_ns += dt_ns;
    }
  }
  out.timing.p50_us = Percentile(compute_ns, 0.5) * 1e-3;
  out.timing.p999_us = Percentile(compute_ns, 0.999) * 1e-3;
  out.timing.max_us = Percentile(compute_ns, 1.0) * 1e-3;
}

}  // namespace rtire::vehicle
