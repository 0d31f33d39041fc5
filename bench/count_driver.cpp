// rtire bench: the driver bench/instructions.sh runs under callgrind to count instructions per
// call. It makes the same fixed input sets as the benchmarks and, for every (tyre, regime):
//   1. runs the whole set once as warm-up (lazy symbol binding, first-touch), then discards those
//      counts with a dump labelled "warmup";
//   2. runs the whole set again and dumps "batch <tyre> <regime> <n>": the per-call mean;
//   3. runs the first --per-call inputs one by one, dumping "call <tyre> <regime> <i>" after each:
//      per-call min and max.
// Callgrind counts only inside the function given to --toggle-collect (the law, or the tyre
// step), so the driver's own loop and the dumps are not counted. Without valgrind the client
// requests are no-ops and the driver just runs.
//
// Usage: count_driver [--per-call K] [--mode law|harty-direct|tire-wheel|tire-slip|mf-direct|c-wheel|c-slip]
//        [--outputs all|wrench] [--list-modes]
// --outputs: what the law modes ask for (model.h Outputs; default all: wrench and extras).
// mf-direct: mf::Evaluate on each shipped MF tyre and, for each MF 6.1 one, its MF 6.2 variant
// (Mf62BenchVariant, named <tyre>_as62): the loaded-radius Newton solve included.
// Tyre-step modes: one Tire (default TireConfig, dt 1 ms) per tyre, reset at each regime, stepping
// through the regime's points converted by ToWheelInputs / ToSlipLevelInputs (inputs.h).
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_DUMP_STATS_AT(label) ((void)(label))  // no valgrind headers: plain run
#endif

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "inputs.h"
#include "rtire/models.h"
#include "rtire/rtire.h"
#include "support/capi_convert.h"

namespace rtire::bench {
namespace {

enum class Mode { kLaw, kHartyDirect, kTireWheel, kTireSlip, kMfDirect, kCWheel, kCSlip };

Outputs g_outputs = Outputs::kAll;  // --outputs, read by CallLaw

// noinline: callgrind toggles on these functions' callees only via the patterns in the script;
// keeping the call sites out of line keeps the driver's loop out of the counted region.
[[gnu::noinline]] ForceOutput CallLaw(Mode mode, const Model& m, const SlipInput& in) {
  if (mode == Mode::kHartyDirect) return harty::Evaluate(m.harty, in, g_outputs);
  if (mode == Mode::kMfDirect) return mf::Evaluate(m.mf, in, m.mf.options, g_outputs);
  return Evaluate(m, in, g_outputs);
}

void Dump(const std::string& label) { CALLGRIND_DUMP_STATS_AT(label.c_str()); }

// The tyre step: one configured Tire per regime stepping through the set (state evolves).
[[gnu::noinline]] double CallStep(Tire& t, const WheelInput* w, const SlipLevelInput* s,
                                  StepOutput& out) {
  const StepStatus status = w != nullptr ? t.Step(*w, out) : t.StepSlip(*s, out);
  return static_cast<double>(out.contact.Fx_N) + static_cast<double>(status);
}

// The same steps through the C ABI (rtire/rtire.h): what a C host pays over the C++ call.
[[gnu::noinline]] double CallCStep(rtire_tyre* t, const rtire_wheel_input* w, const rtire_slip_level_input* s,
                                   rtire_output& out) {
  if (w != nullptr) {
    (void)rtire_tyre_step(t, w, &out);
  } else {
    (void)rtire_tyre_step_slip(t, s, &out);
  }
  return out.contact.Fx_N;
}

using rtire::test_support::ToC;

double RunCStep(Mode mode, const std::string& tyre, const std::string& path, const Model& m, int per_call) {
  double sink = 0;
  rtire_tyre* t = nullptr;
  if (rtire_tyre_create(path.c_str(), nullptr, 1e-3, &t, nullptr) != RTIRE_OK) {
    std::fprintf(stderr, "rtire_tyre_create(%s) failed\n", path.c_str());
    std::exit(2);
  }
  auto out = std::make_unique<rtire_output>();
  const bool wheel = mode == Mode::kCWheel;
  for (const Regime r : kAllRegimes) {
    const InputSet set = MakeInputSet(r, ScalesOf(m));
    std::vector<rtire_wheel_input> wi;
    std::vector<rtire_slip_level_input> si;
    for (const WheelInput& w : ToWheelInputs(set, m)) wi.push_back(ToC(w));
    for (const SlipLevelInput& s : ToSlipLevelInputs(set)) si.push_back(ToC(s));
    auto step = [&](std::size_t i) {
      return CallCStep(t, wheel ? &wi[i] : nullptr, wheel ? nullptr : &si[i], *out);
    };
    (void)rtire_tyre_reset(t);
    for (std::size_t i = 0; i < set.inputs.size(); ++i) sink += step(i);
    Dump("warmup");
    for (std::size_t i = 0; i < set.inputs.size(); ++i) sink += step(i);
    Dump("batch " + tyre + " " + set.name + " " + std::to_string(set.inputs.size()));
    for (int i = 0; i < per_call && static_cast<std::size_t>(i) < set.inputs.size(); ++i) {
      sink += step(static_cast<std::size_t>(i));
      Dump("call " + tyre + " " + set.name + " " + std::to_string(i));
    }
  }
  rtire_tyre_destroy(t);
  return sink;
}

double RunStep(Mode mode, const std::string& tyre, const Model& m, int per_call) {
  double sink = 0;
  auto tire = std::make_unique<Tire>();
  auto out = std::make_unique<StepOutput>();
  if (ConfigureBenchTire(*tire, m) != Status::kOk) {
    std::fprintf(stderr, "Tire::Configure failed\n");
    std::exit(2);
  }
  const bool wheel = mode == Mode::kTireWheel;
  for (const Regime r : kAllRegimes) {
    const InputSet set = MakeInputSet(r, ScalesOf(m));
    const std::vector<WheelInput> wi = ToWheelInputs(set, m);
    const std::vector<SlipLevelInput> si = ToSlipLevelInputs(set);
    auto step = [&](std::size_t i) {
      return CallStep(*tire, wheel ? &wi[i] : nullptr, wheel ? nullptr : &si[i], *out);
    };
    tire->Reset();
    for (std::size_t i = 0; i < set.inputs.size(); ++i) sink += step(i);
    Dump("warmup");
    for (std::size_t i = 0; i < set.inputs.size(); ++i) sink += step(i);
    Dump("batch " + tyre + " " + set.name + " " + std::to_string(set.inputs.size()));
    for (int i = 0; i < per_call && static_cast<std::size_t>(i) < set.inputs.size(); ++i) {
      sink += step(static_cast<std::size_t>(i));
      Dump("call " + tyre + " " + set.name + " " + std::to_string(i));
    }
  }
  return sink;
}

double Run(Mode mode, const std::string& tyre, const Model& m, int per_call) {
  if (mode == Mode::kTireWheel || mode == Mode::kTireSlip) return RunStep(mode, tyre, m, per_call);
  double sink = 0;
  for (const Regime r : kAllRegimes) {
    const InputSet set = MakeInputSet(r, ScalesOf(m));
    for (const SlipInput& in : set.inputs) sink += static_cast<double>(CallLaw(mode, m, in).Fx_N);
    Dump("warmup");
    for (const SlipInput& in : set.inputs) sink += static_cast<double>(CallLaw(mode, m, in).Fx_N);
    Dump("batch " + tyre + " " + set.name + " " + std::to_string(set.inputs.size()));
    for (int i = 0; i < per_call && static_cast<std::size_t>(i) < set.inputs.size(); ++i) {
      sink += static_cast<double>(CallLaw(mode, m, set.inputs[static_cast<std::size_t>(i)]).Fx_N);
      Dump("call " + tyre + " " + set.name + " " + std::to_string(i));
    }
  }
  return sink;
}

}  // namespace
}  // namespace rtire::bench

int main(int argc, char** argv) {
  using namespace rtire::bench;
  int per_call = 64;
  Mode mode = Mode::kLaw;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--per-call") == 0 && i + 1 < argc) {
      per_call = std::atoi(argv[++i]);
    } else if (std::strcmp(argv[i], "--mode") == 0 && i + 1 < argc) {
      const char* m = argv[++i];
      if (std::strcmp(m, "law") == 0) {
        mode = Mode::kLaw;
      } else if (std::strcmp(m, "harty-direct") == 0) {
        mode = Mode::kHartyDirect;
      } else if (std::strcmp(m, "c-wheel") == 0) {
        mode = Mode::kCWheel;
      } else if (std::strcmp(m, "c-slip") == 0) {
        mode = Mode::kCSlip;
      } else if (std::strcmp(m, "tire-wheel") == 0) {
        mode = Mode::kTireWheel;
      } else if (std::strcmp(m, "tire-slip") == 0) {
        mode = Mode::kTireSlip;
      } else if (std::strcmp(m, "mf-direct") == 0) {
        mode = Mode::kMfDirect;
      } else {
        std::fprintf(stderr, "unknown mode %s\n", m);
        return 2;
      }
    } else if (std::strcmp(argv[i], "--outputs") == 0 && i + 1 < argc) {
      const char* o = argv[++i];
      if (std::strcmp(o, "all") == 0) {
        g_outputs = rtire::Outputs::kAll;
      } else if (std::strcmp(o, "wrench") == 0) {
        g_outputs = rtire::Outputs::kWrench;
      } else {
        std::fprintf(stderr, "unknown outputs %s (all|wrench)\n", o);
        return 2;
      }
    } else if (std::strcmp(argv[i], "--list-modes") == 0) {
      std::printf("law\nharty-direct\ntire-wheel\ntire-slip\nmf-direct\nc-wheel\nc-slip\n");
      return 0;
    } else {
      std::fprintf(stderr, "usage: count_driver [--per-call K] [--mode M] [--outputs all|wrench] [--list-modes]\n");
      return 2;
    }
  }
  // Every shipped tyre whose law this build has; harty-direct only the Harty ones.
  double sink = 0;
  for (const auto& [name, path] : ShippedTyres()) {
    rtire::Model m;
    if (!LoadModelFile(path, m)) {
      std::fprintf(stderr, "count_driver: skipping %s\n", name.c_str());
      continue;
    }
    if (mode == Mode::kHartyDirect && m.kind != rtire::ModelKind::kHarty) continue;
    if (mode == Mode::kMfDirect && m.kind != rtire::ModelKind::kMagicFormula) continue;
    if (mode == Mode::kCWheel || mode == Mode::kCSlip) {
      sink += RunCStep(mode, name, path, m, per_call);
      continue;
    }
    sink += Run(mode, name, m, per_call);
    if (mode == Mode::kMfDirect && m.mf.version == rtire::mf::Version::kMf61) {
      m.mf = Mf62BenchVariant(m.mf);
      sink += Run(mode, name + "_as62", m, per_call);
    }
  }
  std::printf("count_driver done (checksum %.6g)\n", sink);
  return 0;
}
