// The unit table of the data readers: a unit's name (as TYDEX 1.3 files and the CSV conventions
// write it) to its factor to SI, per dimension. A unit not in the table, or of the wrong
// dimension for its channel, is an error, never a guess.
#pragma once

#include <string>

namespace rtire::fit {

enum class Dimension { kForce, kMoment, kLength, kAngle, kSlip, kSpeed, kAngularSpeed, kPressure, kTime, kRatio };

/// "force", "moment", ... for messages.
const char* DimensionName(Dimension d);

/// SI value = factor * value in `unit` (case-insensitive; blanks trimmed). False if the unit is
/// unknown for dimension d. Slip: "-", "1", "" (a fraction) or "%"; ratio likewise.
bool UnitFactor(const std::string& unit, Dimension d, double& factor);

}  // namespace rtire::fit
