// The staged least-squares fit (Ceres Solver, Levenberg-Marquardt, forward-difference Jacobians
// of rtire's own law evaluation), and the data-derived starting values used when no template
// gives them. docs/fit.md.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "fit/prepare.h"
#include "fit/stages.h"
#include "rtire/model.h"

namespace rtire::fit {

struct FitOptions {
  FitModel model = FitModel::kMf61;
  std::vector<std::string> stages;  ///< empty: every stage the data can feed
  std::set<std::string> fixed;      ///< keys held at their starting values
  bool robust = false;              ///< Huber loss at 3 % of the stage channel's peak
  int max_iterations = 200;         ///< per pass of a stage
};

struct ParamResult {
  std::string key;
  double start = 0;
  double value = 0;
  double std_error = 0;  ///< from the covariance at the solution; NaN if not available
  bool fitted = false;
  std::string note;      ///< why it was not fitted, or "at bound"
};

struct StageResult {
  std::string name, title;
  int points = 0;
  bool ran = false;
  bool converged = false;
  std::string reason;    ///< Ceres' termination message, or why the stage did not run
  int iterations = 0;
  double seconds = 0;    ///< wall time of the stage
  double rms_start = 0;  ///< residual RMS at the starting values (channel unit)
  double rms = 0;        ///< residual RMS at the solution
  std::vector<ParamResult> params;
  std::vector<std::string> warnings;  ///< correlated or poorly determined parameters
};

struct FitResult {
  Model model{};
  std::vector<StageResult> stages;
  std::vector<std::string> warnings;
  bool converged = true;
  double seconds = 0;    ///< wall time of the stages
};

/// Data-derived starting values (peak, slope at zero, asymptote of each sweep) written into
/// `m` for the stages of `model`; one note per value set.
void StartFromData(const Prepared& data, FitModel model, Model& m, std::vector<std::string>& notes);

/// Runs the stages in order, each with the earlier stages' results fixed. False only on bad use
/// (an unknown stage or key, a requested stage without data), with `error`; a stage that does
/// not converge sets result.converged = false and its reason.
bool RunFit(const Prepared& data, const Model& start, const FitOptions& opt, FitResult& result, std::string& error);

/// The model's value of channel c at a sample (the law rtire runs, steady state).
double ModelValue(const Model& m, const Sample& s, Channel c);

}  // namespace rtire::fit
