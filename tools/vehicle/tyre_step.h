// rtire vehicle host: the only places the vehicle models step a tyre or a corner.
#pragma once

#include "rtire/corner.h"
#include "rtire/tire.h"

namespace rtire::vehicle {

/// The tyre's output after one slip-level step. A rejected input (StepStatus::kRejectedHeld)
/// repeats the last accepted output with Health::kRejected raised, which the models' checks read.
inline const StepOutput& StepTyreSlip(Tire& t, const SlipLevelInput& in) noexcept {
  (void)t.StepSlip(in);  // the status is also in output().health
  return t.output();
}

/// The corner's output after one step (a rejection likewise shows in its health).
inline const CornerOutput& StepCorner(Corner& c, const CornerInput& in) noexcept {
  (void)c.Step(in);
  return c.output();
}

}  // namespace rtire::vehicle
