// Shared parts of the libFuzzer targets (tests/fuzz/README.md): the runtime contract checks
// every target applies to a tyre step, and the built-in tyres, loaded once.
#pragma once

#include <cstddef>
#include <cstdint>

#include "rtire/model.h"
#include "rtire/tire.h"
#include "support/step_record.h"

namespace rtire::fuzz {

using test_support::StepRecord;

/// A contract violation: prints `what` and aborts, so libFuzzer keeps the input as a crash.
[[noreturn]] void Fail(const char* what);
inline void Check(bool ok, const char* what) {
  if (!ok) Fail(what);
}

/// Every number of a law's output (wrench and extras) is finite.
bool Finite(const ForceOutput& f);
/// Every number of a step's output is finite.
bool Finite(const ModelExtras& e);
bool Finite(const StepRecord& o);

/// The built-in tyres (data/tyres/*.tir), parsed and loaded once.
std::size_t BuiltinCount();
const Model& Builtin(std::size_t i);

/// What the checks saw of one step.
struct StepSeen {
  bool accepted = false;  ///< StepStatus::kAccepted: the state advanced (tick + 1)
};

// The only places the targets call Tire::Step and Tire::StepSlip. Each checks the contract:
// every output finite; kAccepted advances the state by exactly one tick; kRejectedHeld (flagged
// kRejected) and kUnconfigured leave it bit for bit; a sample with a non-finite value the step
// reads is rejected and flagged kNonFiniteInput.
StepSeen StepChecked(Tire& t, const WheelInput& in, StepRecord& out);
StepSeen StepSlipChecked(Tire& t, const SlipLevelInput& in, StepRecord& out);

/// A wheel rolling at v_mps along x_E on the default flat road, pressed in by pen_m, at time t_s,
/// with slip angle alpha_rad and longitudinal slip kappa (the spin rate is set from them).
WheelInput Rolling(const ModelGeometry& g, double v_mps, double pen_m, double t_s,
                   double alpha_rad, double kappa);

}  // namespace rtire::fuzz
