// `rtire eval`: steady-state batch evaluation of a force law, in the spirit of MFeval/dteval.
#pragma once

#include <string>

#include "rtire/model.h"

namespace rtire::tools {

int RunEval(int argc, char** argv);

/// The CSV part of `rtire eval` (docs/eval.md): the header line, then one operating point per
/// line, each evaluated on `model`; `result` gets the output CSV (its header line included).
/// False on the first bad line, with `error` a one-line "NAME:LINE:COL: error: ..." message
/// (NAME = in_name) and `result` incomplete. running_kappa: the kappa columns are the
/// running-direction slip -V_sx/V_x (`--kappa running`), else the ISO slip.
bool EvalCsv(const Model& model, const std::string& text, const std::string& in_name, bool extras,
             bool running_kappa, std::string& result, std::string& error);

}  // namespace rtire::tools
