// rtire vehicle host: the only places the vehicle models step a tyre or a corner, so a change of
// the runtime's step signature touches these two functions and nothing else.
#pragma once

#include "rtire/corner.h"
#include "rtire/tire.h"

namespace rtire::vehicle {

inline const StepOutput& StepTyreSlip(Tire& t, const SlipLevelInput& in) noexcept { return t.StepSlip(in); }

inline const CornerOutput& StepCorner(Corner& c, const CornerInput& in) noexcept { return c.Step(in); }

}  // namespace rtire::vehicle
