// The one place the target tests call Tire::Step: adapting to a change of its signature (a
// returned status, say) is a change here only.
#pragma once

#include "rtire/tire.h"

namespace rtire::target {

inline void StepTire(Tire& tire, const WheelInput& in, StepOutput& out) noexcept {
  static_cast<void>(tire.Step(in, out));
}

}  // namespace rtire::target
