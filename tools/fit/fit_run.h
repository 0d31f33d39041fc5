// `rtire fit` as a library call (the CLI11 front end is tools/rtire/fit_cmd.cpp): read the data,
// choose the starting model, run the stages, write the .tir and the report. docs/fit.md.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace rtire::fit {

struct RunOptions {
  std::string model = "mf61";           ///< mf61|mf62|mf52|fiala|linear|harty
  std::vector<std::string> data;        ///< TYDEX files, or CSV with csv set
  std::string csv;                      ///< "" (TYDEX), "sae" or "iso"
  std::string template_tir;             ///< path or builtin:NAME; "" = start from the data
  std::vector<std::string> stages;      ///< empty: all the data can feed
  std::vector<std::string> fix;         ///< keys held at their start
  double skip_seconds = 0;
  bool robust = false;
  int max_iterations = 200;             ///< per pass of a stage (Levenberg-Marquardt iterations)
  std::string out_tir;
  std::string report_dir;               ///< "" = no report
};

/// Exit status: 0 written, 1 a stage did not converge (reason printed; the .tir is written all
/// the same, marked), 2 bad use or bad data (file:line and channel printed to err).
int RunFitCommand(const RunOptions& o, std::ostream& out, std::ostream& err);

}  // namespace rtire::fit
