// rtire bench: a fixed-rate hardware-in-the-loop style loop. Every period (1, 2 or 10 kHz) it
// steps N tyres (4 or 16), split over two threads pinned to the two cores (or one thread on core
// 0), each woken by clock_nanosleep(TIMER_ABSTIME) at the same absolute period start t_k = t_0 + k P.
// Thread 0 waits (spinning) for thread 1's half, as a host would before sending the forces on.
//
// Recorded per period k (after a warm-up of 0.1 s that is not counted):
//   wake     actual wake-up time - t_k           (wake-up jitter / latency)
//   compute  wake -> own tyres done, per thread  (the tyre work itself)
//   critical max over threads of compute         (the period's compute time)
//   response t_k -> all tyres done               (wake + compute + hand-over); fraction = response/P
//   overrun  response > P                        (forces not ready by the next period start)
// Each overrun is attributed, in this order, to: an earlier overrun it carries over (the loop
// never skips a period, so a late period starts the next one late); a stalled compute (the
// period's compute above twice its median: the work of a period varies by about 1 % in
// instructions, bench/hil_instructions.sh, so such a period lost the CPU, it was not given more
// work); a late wake-up (woken later than P minus twice the median compute); else our compute.
//
// Work per tyre (--work): "tire" (default) is the full runtime step, rtire::Tire::Step at wheel
// level (contact kinematics, vertical load, transient deflections, Harty law), one Tire per tyre
// configured with dt = the period, driven by the manoeuvre below as wheel motion (inputs.h
// ToWheelInputs). "standin" is the force law alone plus the original's lagged-slip update
// (backward Euler, kappa_t += h/(tau + h) (kappa - kappa_t), tau = sigma/|vx|), kept for
// comparison with the runs made before the runtime existed.
//
// --spin-us M: hybrid wait, clock_nanosleep to t_k - M us then spin to t_k. Off by default (pure
// clock_nanosleep); on a VM it removes the timer-interrupt/vCPU wake-up part of the latency.
//
// Real-time set-up (reported, never assumed): SCHED_FIFO priority 80 and mlockall when the system
// allows; otherwise the run goes on best-effort and the report says why (errno).
//
// Usage: hil_loop [--rates 1000,2000,10000] [--tyres 4,16] [--seconds S | --periods N]
//                 [--threads 1|2] [--load idle|busy] [--no-rt] [--spin-us M] [--work tire|standin]
//                 [--json out.json] [--md out.md] [--csv out.csv] [--hist hist.csv] [--tyre FILE]
// --tyre FILE: the property file every tyre uses (default data/tyres/harty_car.tir; any law).
// --hist: histograms of wake, critical and response per run (log bins, 10 per decade, from 100 ns).
#include <sys/utsname.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "CLI/CLI.hpp"
#include "inputs.h"
#include "rtire/law_load.h"
#include "rtire/model.h"
#include "rtire/port/clock.h"
#include "rtire/port/rt.h"
#include "rtire/tire.h"

namespace rtire::bench {
namespace {

constexpr int kFifoPriority = 80;

enum class Work { kTire, kStandIn };

struct Options {
  std::vector<int> rates_hz{1000, 2000, 10000};
  std::vector<int> tyres{4, 16};
  double seconds = 2.0;
  long long periods = 0;  // > 0 overrides seconds
  int threads = 2;
  Work work = Work::kTire;
  bool busy = false;
  bool rt = true;
  std::int64_t spin_ns = 0;  // > 0: sleep to t_k - spin_ns, then spin to t_k (hybrid wait)
  std::string json, md, csv, hist;
  std::string tyre;  // property file; default data/tyres/harty_car.tir
};

// One tyre of the loop: model, transient state and its phase in the manoeuvre.
struct TyreSlot {
  Model model;
  Real kappa_t = 0;
  Real alpha_t_rad = 0;
  std::size_t phase = 0;
  ForceOutput out;
  Tire tire;           // the runtime (work = tire)
  StepOutput step_out;
};

const char* WorkName(Work w) {
  return w == Work::kTire
             ? "rtire::Tire::Step (wheel level: kinematics + vertical + transient + Harty law), dt = period"
             : "stand-in: Harty force law + lagged-slip update (not the runtime)";
}

// The tyre step: Tire::Step on the manoeuvre's wheel motion. RT-safe (noexcept, no allocation).
inline void StepTire(TyreSlot& t, const std::vector<WheelInput>& man, std::int64_t k) {
  // The manoeuvre is valid wheel motion (every step accepted); the status is not the measurement.
  (void)t.tire.Step(man[HilPoint(static_cast<std::size_t>(k), t.phase)], t.step_out);
}

// The stand-in tyre step (--work standin): one force-law call and the lag update. RT-safe.
inline void StepTyre(TyreSlot& t, const std::vector<SlipInput>& man, std::int64_t k, Real dt_s) {
  SlipInput in = man[HilPoint(static_cast<std::size_t>(k), t.phase)];
  in.kappa_t = t.kappa_t;
  in.alpha_t_rad = t.alpha_t_rad;
  t.out = Evaluate(t.model, in);
  const Real sigma = t.model.harty.sigma_m;
  const Real h_v = dt_s * std::abs(in.vx_mps);
  const Real g = sigma > Real(1e-4) ? h_v / (sigma + h_v) : Real(1);
  t.kappa_t += g * (in.kappa - t.kappa_t);
  t.alpha_t_rad += g * (in.alpha_rad - t.alpha_t_rad);
}

struct Samples {
  std::vector<std::int32_t> wake, compute;  // per period, ns
};

struct Shared {
  std::int64_t t0_ns = 0;
  std::int64_t period_ns = 0;
  std::int64_t periods = 0;  // including warm-up
  std::int64_t spin_ns = 0;
  Real dt_s = 0;
  std::vector<TyreSlot>* tyres = nullptr;
  const std::vector<SlipInput>* man = nullptr;
  const std::vector<WheelInput>* man_wheel = nullptr;
  Work work = Work::kTire;
  std::atomic<std::int64_t> done1{-1};  // last period thread 1 finished
  std::atomic<int> ready{0};
  std::vector<std::int32_t> response;  // thread 0 only
  std::int64_t sync_timeouts = 0;
};

struct ThreadReport {
  int pin_error = 0, fifo_error = 0;
};

void Prefault() {
  volatile unsigned char stack[64 * 1024];
  for (std::size_t i = 0; i < sizeof(stack); i += 4096) stack[i] = 0;
}

void RunThread(Shared& sh, int tid, int cpu, bool rt, std::size_t lo, std::size_t hi, Samples& s,
               ThreadReport& rep) {
  rep.pin_error = port::PinThisThread(cpu).error;
  if (rt) rep.fifo_error = port::SetThisThreadFifo(kFifoPriority).error;
  Prefault();
  sh.ready.fetch_add(1);
  std::vector<TyreSlot>& tyres = *sh.tyres;
  const bool two = tid == 0 && sh.done1.load() != -2;  // -2: single-thread run
  for (std::int64_t k = 0; k < sh.periods; ++k) {
    const std::int64_t tk = sh.t0_ns + k * sh.period_ns;
    if (sh.spin_ns > 0) {
      port::SleepUntilNs(tk - sh.spin_ns);
      while (port::MonotonicNs() < tk) {
      }
    } else {
      port::SleepUntilNs(tk);
    }
    const std::int64_t w = port::MonotonicNs();
    if (sh.work == Work::kTire) {
      for (std::size_t i = lo; i < hi; ++i) StepTire(tyres[i], *sh.man_wheel, k);
    } else {
      for (std::size_t i = lo; i < hi; ++i) StepTyre(tyres[i], *sh.man, k, sh.dt_s);
    }
    const std::int64_t e = port::MonotonicNs();
    s.wake[static_cast<std::size_t>(k)] = static_cast<std::int32_t>(std::min<std::int64_t>(w - tk, INT32_MAX));
    s.compute[static_cast<std::size_t>(k)] = static_cast<std::int32_t>(std::min<std::int64_t>(e - w, INT32_MAX));
    if (tid == 1) {
      sh.done1.store(k, std::memory_order_release);
    } else {
      std::int64_t r = e;
      if (two) {
        // Bounded hand-over wait: give up after 10 periods (counted) rather than spin forever.
        const std::int64_t give_up = tk + 10 * sh.period_ns;
        while (sh.done1.load(std::memory_order_acquire) < k) {
          r = port::MonotonicNs();
          if (r > give_up) {
            ++sh.sync_timeouts;
            break;
          }
        }
        r = port::MonotonicNs();
      }
      sh.response[static_cast<std::size_t>(k)] = static_cast<std::int32_t>(std::min<std::int64_t>(r - tk, INT32_MAX));
    }
  }
}

// Background load: a thread per CPU writing over 16 MiB (cache and memory-bus pollution) at
// normal priority until told to stop.
void LoadThread(int cpu, const std::atomic<bool>& stop) {
  (void)port::PinThisThread(cpu);
  std::vector<unsigned char> buf(std::size_t{16} << 20, 1);
  unsigned x = 1;
  while (!stop.load(std::memory_order_relaxed)) {
    for (std::size_t i = 0; i < buf.size(); i += 64) {
      x = x * 1664525u + 1013904223u;
      buf[i] = static_cast<unsigned char>(buf[i] + x);
    }
  }
}

struct Stat {
  double p50 = 0, p99 = 0, p999 = 0, max = 0, mean = 0;
};

Stat Summ(std::vector<std::int32_t> v) {
  Stat s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    std::size_t i = static_cast<std::size_t>(q * static_cast<double>(v.size()));
    return static_cast<double>(v[std::min(i, v.size() - 1)]);
  };
  double sum = 0;
  for (const std::int32_t x : v) sum += x;
  s.p50 = at(0.5);
  s.p99 = at(0.99);
  s.p999 = at(0.999);
  s.max = static_cast<double>(v.back());
  s.mean = sum / static_cast<double>(v.size());
  return s;
}

// Log-spaced histogram bins (ns): 100 ns .. 100 ms, 10 bins per decade; last bin open-ended.
constexpr int kHistBins = 61;
double HistEdge(int i) { return 100.0 * std::pow(10.0, i / 10.0); }
std::vector<std::int64_t> Histogram(const std::vector<std::int32_t>& v) {
  std::vector<std::int64_t> h(kHistBins, 0);
  for (const std::int32_t x : v) {
    int i = 0;
    while (i + 1 < kHistBins && static_cast<double>(x) >= HistEdge(i + 1)) ++i;
    ++h[static_cast<std::size_t>(i)];
  }
  return h;
}

struct Result {
  int rate_hz = 0, tyres = 0, threads = 0;
  std::vector<std::int64_t> hist_wake, hist_critical, hist_response;
  bool busy = false;
  std::int64_t period_ns = 0, periods = 0;
  Stat wake, compute, critical, response;
  std::int64_t overruns = 0, overrun_events = 0, missed_wakeups = 0, sync_timeouts = 0;
  // Overruns by cause (the header's rule): carried over, stalled compute, late wake-up, ours.
  std::int64_t over_carried = 0, over_stalled = 0, over_late_wake = 0, over_ours = 0;
  int fifo_error = 0, pin_error = 0;
  double wall_s = 0;
};

std::string StatJson(const Stat& s) {
  char b[256];
  std::snprintf(b, sizeof(b), "{\"p50\": %.0f, \"p99\": %.0f, \"p999\": %.0f, \"max\": %.0f, \"mean\": %.1f}",
                s.p50, s.p99, s.p999, s.max, s.mean);
  return b;
}

Result RunConfig(const Options& o, int rate_hz, int n_tyres, const Model& model,
                 const std::vector<SlipInput>& man, const std::vector<WheelInput>& man_wheel) {
  Result res;
  res.rate_hz = rate_hz;
  res.tyres = n_tyres;
  res.threads = o.threads;
  res.busy = o.busy;
  res.period_ns = 1'000'000'000 / rate_hz;
  const std::int64_t warm = std::max<std::int64_t>(rate_hz / 10, 10);
  const std::int64_t measured =
      o.periods > 0 ? o.periods : static_cast<std::int64_t>(o.seconds * rate_hz);
  res.periods = measured;

  std::vector<TyreSlot> tyres(static_cast<std::size_t>(n_tyres));
  Dt dt;
  dt.ns = 1'000'000'000 / rate_hz;
  for (std::size_t i = 0; i < tyres.size(); ++i) {
    tyres[i].model = model;
    tyres[i].phase = HilPhase(i, tyres.size());
    if (tyres[i].tire.Configure(model, TireConfig{}, dt) != Status::kOk) {
      std::fprintf(stderr, "Tire::Configure failed\n");
      std::exit(2);
    }
  }
  Shared sh;
  sh.period_ns = res.period_ns;
  sh.periods = warm + measured;
  sh.dt_s = static_cast<Real>(1.0 / rate_hz);
  sh.spin_ns = o.spin_ns;
  sh.tyres = &tyres;
  sh.man = &man;
  sh.man_wheel = &man_wheel;
  sh.work = o.work;
  sh.response.assign(static_cast<std::size_t>(sh.periods), 0);
  Samples s0, s1;
  for (Samples* s : {&s0, &s1}) {
    s->wake.assign(static_cast<std::size_t>(sh.periods), 0);
    s->compute.assign(static_cast<std::size_t>(sh.periods), 0);
  }
  const bool two = o.threads == 2;
  if (!two) sh.done1.store(-2);
  const std::size_t split = two ? tyres.size() / 2 : tyres.size();
  ThreadReport r0, r1;

  std::atomic<bool> stop_load{false};
  std::vector<std::thread> load;
  if (o.busy)
    for (int c = 0; c < 2; ++c) load.emplace_back(LoadThread, c, std::cref(stop_load));

  sh.t0_ns = port::MonotonicNs() + 50'000'000;  // start 50 ms from now: threads set up first
  const std::int64_t wall0 = port::MonotonicNs();
  std::thread t1;
  if (two)
    t1 = std::thread(RunThread, std::ref(sh), 1, 1, o.rt, split, tyres.size(), std::ref(s1), std::ref(r1));
  std::thread t0(RunThread, std::ref(sh), 0, 0, o.rt, std::size_t{0}, split, std::ref(s0), std::ref(r0));
  t0.join();
  if (two) t1.join();
  res.wall_s = static_cast<double>(port::MonotonicNs() - wall0) * 1e-9;
  stop_load.store(true);
  for (std::thread& t : load) t.join();

  res.fifo_error = r0.fifo_error != 0 ? r0.fifo_error : r1.fifo_error;
  res.pin_error = r0.pin_error != 0 ? r0.pin_error : r1.pin_error;
  res.sync_timeouts = sh.sync_timeouts;
  // Drop the warm-up periods and pool the samples.
  auto tail = [&](const std::vector<std::int32_t>& v) {
    return std::vector<std::int32_t>(v.begin() + warm, v.end());
  };
  std::vector<std::int32_t> wake = tail(s0.wake), comp = tail(s0.compute), crit = tail(s0.compute);
  if (two) {
    const std::vector<std::int32_t> w1 = tail(s1.wake), c1 = tail(s1.compute);
    wake.insert(wake.end(), w1.begin(), w1.end());
    comp.insert(comp.end(), c1.begin(), c1.end());
    for (std::size_t i = 0; i < crit.size(); ++i) crit[i] = std::max(crit[i], c1[i]);
  }
  const std::vector<std::int32_t> resp = tail(sh.response);
  // Overrun periods, and overrun events: runs of consecutive overrun periods (one stall makes the
  // loop late for several periods while it catches up: it never skips a period).
  bool late = false;
  for (const std::int32_t r : resp) {
    const bool over = r > res.period_ns;
    res.overruns += over ? 1 : 0;
    res.overrun_events += over && !late ? 1 : 0;
    late = over;
  }
  for (const std::int32_t w : wake) res.missed_wakeups += w > res.period_ns ? 1 : 0;
  res.critical = Summ(crit);
  const double stalled_ns = 2 * res.critical.p50;
  const std::vector<std::int32_t> wake0 = tail(s0.wake);
  const std::vector<std::int32_t> wake1 = two ? tail(s1.wake) : wake0;
  for (std::size_t k = 0; k < resp.size(); ++k) {
    if (resp[k] <= res.period_ns) continue;
    const double woke_ns = std::max(wake0[k], wake1[k]);
    if (k > 0 && resp[k - 1] > res.period_ns) ++res.over_carried;
    else if (crit[k] > stalled_ns) ++res.over_stalled;
    else if (woke_ns > static_cast<double>(res.period_ns) - stalled_ns) ++res.over_late_wake;
    else ++res.over_ours;
  }
  res.hist_wake = Histogram(wake);
  res.hist_critical = Histogram(crit);
  res.hist_response = Histogram(resp);
  res.wake = Summ(wake);
  res.compute = Summ(comp);
  res.response = Summ(resp);
  return res;
}

std::string ReadFirstLine(const char* path, const char* prefix) {
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line))
    if (prefix == nullptr || line.rfind(prefix, 0) == 0) return line;
  return "";
}

}  // namespace
}  // namespace rtire::bench

int main(int argc, char** argv) {
  using namespace rtire::bench;
  Options o;
  std::string load = "idle", work = "tire";
  double spin_us = 0;
  CLI::App app{"hil_loop: a fixed-rate HIL-style loop stepping tyres on two pinned threads"};
  app.add_option("--rates", o.rates_hz, "loop rates, Hz (comma-separated)")
      ->delimiter(',')->check(CLI::Range(1, 1000000));
  app.add_option("--tyres", o.tyres, "tyres per loop (comma-separated)")->delimiter(',')->check(CLI::Range(1, 1024));
  app.add_option("--seconds", o.seconds, "measured time per run, s")->check(CLI::PositiveNumber);
  app.add_option("--periods", o.periods, "measured periods per run (overrides --seconds)")->check(CLI::PositiveNumber);
  app.add_option("--threads", o.threads, "1 or 2")->check(CLI::IsMember({1, 2}));
  app.add_option("--load", load, "idle or busy (a cache-thrashing thread per core)")->check(CLI::IsMember({"idle", "busy"}));
  app.add_flag("!--no-rt", o.rt, "no SCHED_FIFO, no mlockall");
  app.add_option("--work", work, "tire (the runtime step) or standin")->check(CLI::IsMember({"tire", "standin"}));
  app.add_option("--spin-us", spin_us, "sleep to t_k - M us, then spin")->check(CLI::Range(0.0, 1e6));
  app.add_option("--json", o.json, "write the runs as JSON");
  app.add_option("--md", o.md, "write the runs as Markdown");
  app.add_option("--csv", o.csv, "write the runs as CSV");
  app.add_option("--hist", o.hist, "write the histograms as CSV");
  app.add_option("--tyre", o.tyre, "property file of every tyre (default data/tyres/harty_car.tir)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  o.busy = load == "busy";
  o.work = work == "standin" ? Work::kStandIn : Work::kTire;
  o.spin_ns = static_cast<std::int64_t>(spin_us * 1e3);
  if (o.threads != 1 && o.threads != 2) {
    std::fprintf(stderr, "--threads 1 or 2\n");
    return 2;
  }
  if (rtire::port::AvailableCpus() < o.threads)
    std::fprintf(stderr, "note: fewer CPUs (%d) than threads (%d); threads share a core\n",
                 rtire::port::AvailableCpus(), o.threads);

  rtire::Model model;
  const std::string tyre_path = o.tyre.empty() ? ShippedTyre("harty_car.tir") : o.tyre;
  if (!LoadModelFile(tyre_path, model)) return 2;
  if (o.work == Work::kStandIn && model.kind != rtire::KindOf<rtire::harty::Params>()) {
    std::fprintf(stderr, "--work standin needs a Harty tyre\n");
    return 2;
  }
  InputSet man_set;
  man_set.inputs = MakeHilManoeuvre();
  const std::vector<rtire::SlipInput>& man = man_set.inputs;
  const std::vector<rtire::WheelInput> man_wheel = ToWheelInputs(man_set, model);

  // Memory lock before the loops: every buffer below is allocated and touched before t_0.
  int mlock_error = 0;
  if (o.rt) mlock_error = rtire::port::LockAllMemory().error;

  utsname un{};
  uname(&un);
  std::string cpu = ReadFirstLine("/proc/cpuinfo", "model name");
  cpu = cpu.find(": ") == std::string::npos ? std::string("unknown CPU") : cpu.substr(cpu.find(": ") + 2);
  const std::string loadavg = ReadFirstLine("/proc/loadavg", nullptr);

  std::vector<Result> results;
  for (const int rate : o.rates_hz)
    for (const int n : o.tyres) {
      results.push_back(RunConfig(o, rate, n, model, man, man_wheel));
      const Result& r = results.back();
      std::printf("%6d Hz %3d tyres %d thr %-4s: critical p50 %6.0f p99.9 %6.0f max %7.0f ns | "
                  "wake p99.9 %6.0f max %7.0f ns | response max %7.0f ns (%.1f %% of P) | "
                  "overruns %lld / %lld (%lld events; carried %lld, stalled %lld, late wake %lld, ours %lld)\n",
                  r.rate_hz, r.tyres, r.threads, r.busy ? "busy" : "idle", r.critical.p50,
                  r.critical.p999, r.critical.max, r.wake.p999, r.wake.max, r.response.max,
                  100.0 * r.response.max / static_cast<double>(r.period_ns),
                  static_cast<long long>(r.overruns), static_cast<long long>(r.periods),
                  static_cast<long long>(r.overrun_events), static_cast<long long>(r.over_carried),
                  static_cast<long long>(r.over_stalled), static_cast<long long>(r.over_late_wake),
                  static_cast<long long>(r.over_ours));
      std::fflush(stdout);
    }

  const int fifo_error = results.empty() ? 0 : results.front().fifo_error;
  auto rt_note = [&](int err, const char* what) {
    if (!o.rt) return std::string(what) + ": not requested (--no-rt)";
    if (err == 0) return std::string(what) + ": ok";
    return std::string(what) + ": refused (" + std::strerror(err) + "), ran best-effort";
  };
  const std::string fifo_note = rt_note(fifo_error, "SCHED_FIFO 80");
  const std::string mlock_note = rt_note(mlock_error, "mlockall");
  const std::string wait_note =
      o.spin_ns > 0 ? "wait: clock_nanosleep(TIMER_ABSTIME) to t_k - " + std::to_string(o.spin_ns / 1000) +
                          " us, then spin"
                    : std::string("wait: clock_nanosleep(TIMER_ABSTIME) to t_k");
  std::printf("%s; %s; %s; work: %s\n", fifo_note.c_str(), mlock_note.c_str(), wait_note.c_str(),
              WorkName(o.work));

  if (!o.json.empty()) {
    std::ofstream f(o.json);
    f << "{\n  \"machine\": {\"cpu\": \"" << cpu << "\", \"kernel\": \""
      << un.sysname << " " << un.release << "\", \"cpus\": " << rtire::port::AvailableCpus()
      << ", \"loadavg_at_start\": \"" << loadavg << "\"},\n  \"rt\": {\"fifo\": \"" << fifo_note
      << "\", \"mlock\": \"" << mlock_note << "\", \"wait\": \"" << wait_note << "\"},\n  \"work\": \"" << WorkName(o.work)
      << "\",\n  \"units\": \"ns\",\n  \"runs\": [\n";
    for (std::size_t i = 0; i < results.size(); ++i) {
      const Result& r = results[i];
      f << "    {\"rate_hz\": " << r.rate_hz << ", \"period_ns\": " << r.period_ns
        << ", \"tyres\": " << r.tyres << ", \"threads\": " << r.threads << ", \"other_load\": \""
        << (r.busy ? "busy" : "idle") << "\", \"periods\": " << r.periods
        << ", \"overruns\": " << r.overruns << ", \"overrun_events\": " << r.overrun_events
        << ", \"missed_wakeups\": " << r.missed_wakeups
        << ", \"overruns_by_cause\": {\"carried_over\": " << r.over_carried << ", \"stalled_compute\": "
        << r.over_stalled << ", \"late_wakeup\": " << r.over_late_wake << ", \"our_compute\": "
        << r.over_ours << "}"
        << ", \"sync_timeouts\": " << r.sync_timeouts << ", \"wall_s\": " << r.wall_s
        << ",\n     \"wake\": " << StatJson(r.wake) << ",\n     \"compute_per_thread\": "
        << StatJson(r.compute) << ",\n     \"critical\": " << StatJson(r.critical)
        << ",\n     \"response\": " << StatJson(r.response)
        << ",\n     \"fraction_of_period\": {\"critical_p999\": "
        << r.critical.p999 / static_cast<double>(r.period_ns)
        << ", \"response_p999\": " << r.response.p999 / static_cast<double>(r.period_ns)
        << ", \"response_max\": " << r.response.max / static_cast<double>(r.period_ns) << "}}"
        << (i + 1 < results.size() ? ",\n" : "\n");
    }
    f << "  ]\n}\n";
  }
  if (!o.md.empty()) {
    std::ofstream f(o.md);
    f << "HIL loop, " << cpu << ", " << un.sysname << " " << un.release
      << ", load average at start " << loadavg << ".  \n" << fifo_note << "; " << mlock_note << "; " << wait_note
      << ".  \nWork per tyre: " << WorkName(o.work) << ". Times in microseconds.\n\n"
      << "| rate | tyres | threads | other load | periods | critical p50 | p99 | p99.9 | max | "
         "p99.9 / P | wake p50 | wake p99.9 | wake max | response max | overruns (events) |\n"
      << "|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    char b[512];
    for (const Result& r : results) {
      std::snprintf(b, sizeof(b),
                    "| %d Hz | %d | %d | %s | %lld | %.2f | %.2f | %.2f | %.2f | %.2f %% | %.1f | %.1f | "
                    "%.1f | %.1f | %lld (%lld) |\n",
                    r.rate_hz, r.tyres, r.threads, r.busy ? "busy" : "idle",
                    static_cast<long long>(r.periods), r.critical.p50 / 1e3, r.critical.p99 / 1e3,
                    r.critical.p999 / 1e3, r.critical.max / 1e3,
                    100.0 * r.critical.p999 / static_cast<double>(r.period_ns), r.wake.p50 / 1e3,
                    r.wake.p999 / 1e3, r.wake.max / 1e3, r.response.max / 1e3,
                    static_cast<long long>(r.overruns), static_cast<long long>(r.overrun_events));
      f << b;
    }
    f << "\nOverruns by cause (bench/hil_loop.cpp's header): carried over from an earlier overrun / "
         "stalled compute (> 2 x the median) / late wake-up / our compute.\n\n";
    for (const Result& r : results) {
      std::snprintf(b, sizeof(b), "- %d Hz, %d tyres, %s: %lld = %lld / %lld / %lld / %lld\n", r.rate_hz,
                    r.tyres, r.busy ? "busy" : "idle", static_cast<long long>(r.overruns),
                    static_cast<long long>(r.over_carried), static_cast<long long>(r.over_stalled),
                    static_cast<long long>(r.over_late_wake), static_cast<long long>(r.over_ours));
      f << b;
    }
  }
  if (!o.csv.empty()) {
    std::ofstream f(o.csv);
    f << std::fixed << std::setprecision(0);
    f << "rate_hz,tyres,threads,other_load,periods,critical_p50_ns,critical_p99_ns,critical_p999_ns,"
         "critical_max_ns,wake_p50_ns,wake_p999_ns,wake_max_ns,response_p999_ns,response_max_ns,"
         "overruns,overrun_events,missed_wakeups,fifo,mlock\n";
    for (const Result& r : results)
      f << r.rate_hz << "," << r.tyres << "," << r.threads << "," << (r.busy ? "busy" : "idle")
        << "," << r.periods << "," << r.critical.p50 << "," << r.critical.p99 << ","
        << r.critical.p999 << "," << r.critical.max << "," << r.wake.p50 << "," << r.wake.p999
        << "," << r.wake.max << "," << r.response.p999 << "," << r.response.max << ","
        << r.overruns << "," << r.overrun_events << "," << r.missed_wakeups << "," << (fifo_error == 0 && o.rt ? "ok" : "no")
        << "," << (mlock_error == 0 && o.rt ? "ok" : "no") << "\n";
  }
  if (!o.hist.empty()) {
    std::ofstream f(o.hist);
    f << std::fixed << std::setprecision(0);
    f << "rate_hz,tyres,threads,other_load,bin_lo_ns,bin_hi_ns,wake,critical,response\n";
    for (const Result& r : results)
      for (int i = 0; i < kHistBins; ++i) {
        const std::size_t b = static_cast<std::size_t>(i);
        if (r.hist_wake[b] == 0 && r.hist_critical[b] == 0 && r.hist_response[b] == 0) continue;
        f << r.rate_hz << "," << r.tyres << "," << r.threads << "," << (r.busy ? "busy" : "idle") << ","
          << HistEdge(i) << "," << (i + 1 < kHistBins ? HistEdge(i + 1) : 0.0) << "," << r.hist_wake[b]
          << "," << r.hist_critical[b] << "," << r.hist_response[b] << "\n";
      }
  }
  return 0;
}
