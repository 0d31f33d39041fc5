// The fit's report: fit.md and a self-contained fit.html (the same tables; the SVG overlays of
// data and fit inline), one SVG per bin, and the fitted tyre's characteristics.
#pragma once

#include <string>
#include <vector>

#include "fit/prepare.h"
#include "fit/solver.h"
#include "plot/svg.h"

namespace rtire::fit {

/// A tyre's small-slip and peak characteristics at one load (camber 0, nominal pressure),
/// steady state, ISO-W.
struct Characteristics {
  double C_alpha_Nprad = 0;  ///< -dF_y/dalpha at alpha = 0, N/rad
  double C_kappa_N = 0;      ///< dF_x/dkappa at kappa = 0, N
  double mu_y_peak = 0;      ///< max |F_y|/F_z over alpha in [-0.35, 0.35] rad
  double mu_x_peak = 0;      ///< max |F_x|/F_z over kappa in [-0.5, 0.5]
};
Characteristics Characterise(const Model& m, double Fz_N, double vx_mps);

/// RMS of (model - data) of channel c over the samples of `idx`, and the count.
double ResidualRms(const Model& m, const Prepared& d, const std::vector<std::size_t>& idx, Channel c, int& count);

/// Everything the report shows beyond the fit result.
struct ReportInput {
  std::string model_name;                 ///< "mf61", ...
  std::vector<std::string> data_files;
  std::string template_name;              ///< "" = starting values from the data
  std::vector<std::pair<std::string, std::string>> prerequisites;  ///< key, "value (source)"
  std::vector<std::string> start_notes;
  std::vector<std::string> check_findings;  ///< mf::CheckCoefficients failures
  std::string tir_path;
  double skip_seconds = 0;
};

struct Report {
  std::string markdown, html;
  std::vector<std::pair<std::string, std::string>> svgs;  ///< file name, SVG text
};

Report BuildReport(const Prepared& d, const FitResult& r, const ReportInput& in);

}  // namespace rtire::fit
