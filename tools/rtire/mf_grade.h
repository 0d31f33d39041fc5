// Grading a Magic Formula file's coefficient check (docs/eval.md, "Grades"): which bounds hold,
// which leave their valid region only at the edges of the file's declared ranges (a warning, with
// the region where they hold) and which are violated inside them (an error: the file should not
// be used). `rtire tir check` prints these words; the rig can print the same ones.
//
// The rule: a check that fails somewhere on mf::CheckCoefficients' grid is an error when it still
// fails after every declared range is cut back by a quarter at both ends (each end moved a
// quarter of the way towards the reference point: FNOMIN for the load, 0 for camber, slip angle
// and slip ratio, NOMPRES for the pressure), and a constant coefficient (Cx, Cy, Ct) that fails
// is an error; any other failing check is a warning. A warning names the region where it holds:
// the single range end cut back least far (bisected) that makes it hold, or, when no single end
// does, every end cut back by the same least fraction.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rtire/laws/mf.h"

namespace rtire::tools {

enum class Grade : unsigned char { kWarning, kError };

/// One failing check, graded.
struct GradedCheck {
  mf::Check check = mf::Check::kCxPositive;
  Grade grade = Grade::kError;
  mf::Finding finding{};  ///< the worst value and where, over the file's whole ranges
  /// One line: "Ex <= 1 holds for F_z <= 61.2 kN; violated beyond, up to FZMAX = 78.75 kN (worst
  /// 1.077 at F_z 78.75 kN, kappa < 0; 2 of 22 samples)" or "Dy > 0 violated inside the declared
  /// ranges: ...". No "warning:"/"error:" prefix (GradeWord).
  std::string text;
};

/// Every failing check of a file, graded. Empty when every bound holds.
struct CoefficientGrades {
  std::vector<GradedCheck> checks;
  std::uint32_t points = 0;  ///< operating points of the full grid (mf::CheckReport::points)
  std::size_t count(Grade g) const noexcept;
  /// Errors, or (strict) any failing check: the file is not to be used.
  bool unusable(bool strict) const noexcept { return count(Grade::kError) > 0 || (strict && !checks.empty()); }
};

/// "warning" or "error" (strict: a warning is reported as an error).
const char* GradeWord(Grade g, bool strict) noexcept;

/// Runs mf::CheckCoefficients on p's ranges and grades each failing check by the rule above.
/// Tool-side (allocates the texts); a few hundred restricted checks at most, milliseconds.
CoefficientGrades GradeCoefficients(const mf::Params& p);

}  // namespace rtire::tools
