// Measured data as CSV with a header row, in one of two stated conventions (docs/fit.md):
//   sae: TTC-style names ET V N SA IA RL RE P FX FY FZ MX MZ SL SR; SAE J670 signs (y right,
//        z down: F_z < 0 under load), angles in deg, V in km/h, P in kPa, RL/RE in cm, N in rpm;
//        the slip is SL (ratio based on the effective radius). Converted to ISO-W: alpha = -SA,
//        F_y = -FY, F_z = -FZ, M_z = -MZ (ecosystem-notes.md §1.2).
//   iso: rtire's own names (those of `rtire eval`): t_s fz_n kappa alpha_rad gamma_rad vx_mps
//        p_pa fx_n fy_n mx_nm my_nm mz_nm; ISO-W signs, SI.
#pragma once

#include <string>

#include "fit/data.h"

namespace rtire::fit {

enum class CsvConvention { kSae, kIso };

/// Appends the samples of a CSV file's text. False with `err` (file, line, column name) on an
/// unknown or repeated column, a missing one (load, slips, speed; one force or moment), a
/// malformed, non-finite or absurd number, or a row with the wrong number of cells.
bool AppendCsvSamples(const std::string& text, const std::string& file, CsvConvention conv, Dataset& data,
                      DataError& err);

}  // namespace rtire::fit
