// rtire bench: per-call cost of every force law (and the tyre step once it exists), on the fixed
// input sets of inputs.h. Three kinds of benchmark per (tyre, regime):
//   .../throughput    batch mean: Google Benchmark's time per iteration = one call, cycling over
//                     the set's 4096 inputs (items_per_second = calls per second).
//   .../latency       every call timed on its own (2^20 calls): counters min/p50/p99/p99.9/max in
//                     ns, each including the timer, and timer_* = the same statistics of an empty
//                     timed region measured just before, so net ~= latency - timer_p50.
//   .../latency_cold  as latency, but the caches are swept (8 MiB written) before each of 4096
//                     calls: the first-call-after-other-work figure a HIL loop sees.
// Plus timer/overhead (the timer alone) and, for wide_random, a two-thread throughput run.
// The full tyre step: step_wheel/... (Tire::Step, wheel motion in) and step_slip/...
// (Tire::StepSlip, slips in), same three kinds, one Tire per benchmark stepping through the set.
//
// Run pinned (rule 18): ./bench_laws --rtire_cpu=1 --benchmark_format=json --benchmark_out=laws.json
// Tyres: every data/tyres/*.tir that loads (so each law with a shipped file is benchmarked), plus
// --rtire_tyre=name=/path/to/file.tir (repeatable). Names: law/<law>/<file stem>/<regime>/<kind>.
#include <sched.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "inputs.h"
#include "rtire/law_load.h"
#include "rtire/model.h"
#include "rtire/port/rt.h"
#include "rtire/tire.h"
#include "timer.h"

namespace rtire::bench {
namespace {

constexpr int kHotStartCalls = 5000;
constexpr std::int64_t kLatencyCalls = 1 << 20;
constexpr std::int64_t kColdCalls = 4096;
constexpr std::size_t kSweepBytes = std::size_t{8} << 20;  // > L2 per core, a good part of L3

struct Tyre {
  std::string name;
  Model model;
  std::vector<InputSet> sets;
};

// Kept alive for the whole run: the registered benchmarks point into it.
std::vector<Tyre>& Tyres() {
  static std::vector<Tyre> t;
  return t;
}

void AddCoverageCounters(benchmark::State& st, const Model& m, const InputSet& set) {
  if (m.kind != KindOf<harty::Params>()) return;
  const HartyCoverage c = CoverageHarty(m.harty, set.inputs);
  st.counters["cov_saturated"] = c.saturated;
  st.counters["cov_deep_blend"] = c.deep_blend;
  st.counters["cov_coulomb"] = c.coulomb;
  st.counters["cov_camber_clip"] = c.camber_clip;
  st.counters["cov_airborne"] = c.airborne;
  st.counters["cov_reverse"] = c.reverse;
}

// One timed unit of work: `call(i)` performs call number i (the caller cycles its inputs).
template <class Call>
void HotStart(Call& call) {
  for (int i = 0; i < kHotStartCalls; ++i) call(static_cast<std::size_t>(i));
}

template <class Call>
void ThroughputT(benchmark::State& st, Call call) {
  // Multi-threaded runs: thread i on CPU i (the process-wide --rtire_cpu pin would put both
  // threads on one core).
  if (st.threads() > 1) (void)port::PinThisThread(st.thread_index());
  HotStart(call);
  // Threads start at different offsets so two threads do not walk the same inputs in lockstep.
  std::size_t i = static_cast<std::size_t>(st.thread_index()) * 1021u;
  for (auto _ : st) call(i++);
  st.SetItemsProcessed(st.iterations());
}

void SweepCaches(std::vector<unsigned char>& buf) {
  for (std::size_t i = 0; i < buf.size(); i += 64) buf[i] = static_cast<unsigned char>(buf[i] + 1);
  benchmark::ClobberMemory();
}

template <class Call>
void LatencyT(benchmark::State& st, bool cold, Call call) {
  std::vector<std::uint64_t> ticks(static_cast<std::size_t>(st.max_iterations));
  std::vector<unsigned char> sweep(cold ? kSweepBytes : 0);
  const LatencyStats timer = TimerOverhead(1 << 16);
  HotStart(call);
  std::size_t i = 0;
  for (auto _ : st) {
    if (cold) {
      st.PauseTiming();
      SweepCaches(sweep);
      st.ResumeTiming();
    }
    const std::uint64_t t0 = Ticks();
    call(i);
    const std::uint64_t t1 = Ticks();
    if (i < ticks.size()) ticks[i] = t1 - t0;
    ++i;
  }
  ticks.resize(std::min(i, ticks.size()));
  const LatencyStats s = Summarise(ticks, NsPerTick());
  st.counters["min_ns"] = s.min_ns;
  st.counters["p50_ns"] = s.p50_ns;
  st.counters["p99_ns"] = s.p99_ns;
  st.counters["p999_ns"] = s.p999_ns;
  st.counters["max_ns"] = s.max_ns;
  st.counters["timer_p50_ns"] = timer.p50_ns;
  st.counters["timer_p999_ns"] = timer.p999_ns;
  st.counters["net_p50_ns"] = s.p50_ns - timer.p50_ns;
  st.counters["calls"] = static_cast<double>(s.n);
  st.SetItemsProcessed(st.iterations());
}

// The force law through the Model dispatch, as the runtime and tools call it.
struct LawCall {
  const Model* m;
  const std::vector<SlipInput>* in;
  void operator()(std::size_t i) const {
    ForceOutput o = Evaluate(*m, (*in)[i & (in->size() - 1)]);
    benchmark::DoNotOptimize(o);
  }
};

void Throughput(benchmark::State& st, const Tyre* tyre, const InputSet* set) {
  ThroughputT(st, LawCall{&tyre->model, &set->inputs});
  if (st.thread_index() == 0) AddCoverageCounters(st, tyre->model, *set);
}

void Latency(benchmark::State& st, const Tyre* tyre, const InputSet* set, bool cold) {
  LatencyT(st, cold, LawCall{&tyre->model, &set->inputs});
}

// The full tyre step (kinematics + vertical + transient + law) on one configured Tire, wheel
// level (Step) or slip level (StepSlip). The state evolves from call to call as in a loop.
struct StepCall {
  Tire* tire;
  const std::vector<WheelInput>* wheel;      // wheel level when non-null
  const std::vector<SlipLevelInput>* slip;   // else slip level
  StepOutput* out;
  void operator()(std::size_t i) const {
    const StepStatus status = wheel != nullptr ? tire->Step((*wheel)[i & (wheel->size() - 1)], *out)
                                               : tire->StepSlip((*slip)[i & (slip->size() - 1)], *out);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(*out);
  }
};

void AddStepCounters(benchmark::State& st, const StepCall& c, std::size_t n) {
  double sat = 0, air = 0, low = 0;
  for (std::size_t i = 0; i < n; ++i) {
    c(i);
    sat += c.out->health.Has(Health::kSaturated) ? 1 : 0;
    air += c.out->health.Has(Health::kAirborne) ? 1 : 0;
    low += c.out->health.Has(Health::kLowSpeed) ? 1 : 0;
  }
  st.counters["cov_saturated"] = sat / static_cast<double>(n);
  st.counters["cov_airborne"] = air / static_cast<double>(n);
  st.counters["cov_low_speed"] = low / static_cast<double>(n);
}

void StepBench(benchmark::State& st, const Tyre* tyre, const InputSet* set, bool wheel_level,
               int kind) {  // kind 0 throughput, 1 latency, 2 cold latency
  auto tire = std::make_unique<Tire>();
  if (ConfigureBenchTire(*tire, tyre->model) != Status::kOk) {
    st.SkipWithError("Tire::Configure failed");
    return;
  }
  const std::vector<WheelInput> wheel = ToWheelInputs(*set, tyre->model);
  const std::vector<SlipLevelInput> slip = ToSlipLevelInputs(*set);
  StepOutput out;
  const StepCall call{tire.get(), wheel_level ? &wheel : nullptr, &slip, &out};
  if (kind == 0) {
    ThroughputT(st, call);
    AddStepCounters(st, call, set->inputs.size());
  } else {
    LatencyT(st, kind == 2, call);
  }
}

void TimerOnly(benchmark::State& st) {
  std::vector<std::uint64_t> ticks(static_cast<std::size_t>(st.max_iterations));
  std::size_t i = 0;
  for (auto _ : st) {
    const std::uint64_t t0 = Ticks();
    const std::uint64_t t1 = Ticks();
    if (i < ticks.size()) ticks[i] = t1 - t0;
    ++i;
  }
  ticks.resize(std::min(i, ticks.size()));
  const LatencyStats s = Summarise(ticks, NsPerTick());
  st.counters["min_ns"] = s.min_ns;
  st.counters["p50_ns"] = s.p50_ns;
  st.counters["p99_ns"] = s.p99_ns;
  st.counters["p999_ns"] = s.p999_ns;
  st.counters["max_ns"] = s.max_ns;
}

// A shipped file whose law this build does not have is skipped with a note, not an error.
void AddTyre(const std::string& name, const std::string& path) {
  Tyre t;
  t.name = name;
  if (!LoadModelFile(path, t.model)) {
    std::fprintf(stderr, "rtire bench: skipping %s\n", name.c_str());
    return;
  }
  const Scales sc = ScalesOf(t.model);
  for (const Regime r : kAllRegimes) t.sets.push_back(MakeInputSet(r, sc));
  Tyres().push_back(std::move(t));
}

void RegisterAll() {
  benchmark::RegisterBenchmark("timer/overhead", TimerOnly)->Iterations(kLatencyCalls);
  for (const Tyre& t : Tyres()) {
    const std::string law = std::string("law/") + ModelName(t.model.kind) + "/" + t.name + "/";
    for (const InputSet& s : t.sets) {
      const std::string base = law + s.name;
      auto* b = benchmark::RegisterBenchmark((base + "/throughput").c_str(), Throughput, &t, &s);
      if (s.regime == Regime::kWideRandom) b->Threads(1)->Threads(2)->UseRealTime();
      benchmark::RegisterBenchmark((base + "/latency").c_str(), Latency, &t, &s, false)
          ->Iterations(kLatencyCalls);
      benchmark::RegisterBenchmark((base + "/latency_cold").c_str(), Latency, &t, &s, true)
          ->Iterations(kColdCalls);
    }
    // The full tyre step with this law, wheel level and slip level.
    for (const InputSet& s : t.sets) {
      for (const bool wheel : {true, false}) {
        const std::string base = std::string("step_") + (wheel ? "wheel" : "slip") + "/" +
                                 ModelName(t.model.kind) + "/" + t.name + "/" + s.name;
        benchmark::RegisterBenchmark((base + "/throughput").c_str(), StepBench, &t, &s, wheel, 0);
        benchmark::RegisterBenchmark((base + "/latency").c_str(), StepBench, &t, &s, wheel, 1)
            ->Iterations(kLatencyCalls);
        benchmark::RegisterBenchmark((base + "/latency_cold").c_str(), StepBench, &t, &s, wheel, 2)
            ->Iterations(kColdCalls);
      }
    }
  }
}

// Pins the process to one CPU (rule 18: benchmark on pinned cores). Returns false on failure.
bool PinToCpu(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(static_cast<std::size_t>(cpu), &set);
  if (sched_setaffinity(0, sizeof(set), &set) != 0) {
    std::perror("rtire bench: sched_setaffinity");
    return false;
  }
  return true;
}

}  // namespace
}  // namespace rtire::bench

int main(int argc, char** argv) {
  using namespace rtire::bench;
  int cpu = -1;
  std::vector<std::pair<std::string, std::string>> extra;
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--rtire_cpu=", 12) == 0) {
      cpu = std::atoi(argv[i] + 12);
    } else if (std::strncmp(argv[i], "--rtire_tyre=", 13) == 0) {
      const std::string spec = argv[i] + 13;
      const std::size_t eq = spec.find('=');
      if (eq == std::string::npos) {
        std::fprintf(stderr, "--rtire_tyre=name=path expected\n");
        return 2;
      }
      extra.emplace_back(spec.substr(0, eq), spec.substr(eq + 1));
    } else {
      argv[out++] = argv[i];
    }
  }
  argc = out;
  if (cpu >= 0 && !PinToCpu(cpu)) return 2;
  for (const auto& [name, path] : ShippedTyres()) AddTyre(name, path);
  for (const auto& [name, path] : extra) AddTyre(name, path);
  RegisterAll();
  benchmark::AddCustomContext("rtire_timer", kTimerName);
  benchmark::AddCustomContext("rtire_ns_per_tick", std::to_string(NsPerTick()));
  benchmark::AddCustomContext("rtire_pinned_cpu", cpu >= 0 ? std::to_string(cpu) : "not pinned");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
