// The one place the target tests call Tire::Step: adapting to a change of its signature is a
// change here only.
#pragma once

#include "rtire/tire.h"

namespace rtire::target {

inline StepStatus StepTire(Tire& tire, const WheelInput& in, StepOutput& out) noexcept {
  return tire.Step(in, out);
}

/// The same with the diagnostics the tyre's configuration asks for into `diag`.
inline StepStatus StepTire(Tire& tire, const WheelInput& in, StepOutput& out, StepDiagnostics& diag) noexcept {
  return tire.Step(in, out, diag);
}

}  // namespace rtire::target
