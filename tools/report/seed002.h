// Seed 002's typical values ("Understanding Tire Modeling", FSAE) beside the report's rows, and
// the note when a tyre falls outside them. Only the quantities the seed gives numbers for.
#pragma once

#include <string>

#include "report/characteristics.h"

namespace rtire::report {

struct Typical {
  std::string text;      ///< what the seed says, e.g. "0.12 (bias-ply) to 0.16 (radial)"
  bool has_range = false;
  double lo = 0, hi = 0;  ///< the range a note is given outside of (unit of the row)
};

/// The seed's typical value for the row `key` (Fields()); text "" when it gives none.
Typical TypicalFor(const std::string& key);

/// "" inside the typical range (or without one), else "below ..." / "above ...".
std::string OutsideNote(const Typical& t, double v);

}  // namespace rtire::report
