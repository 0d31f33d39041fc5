// Shared helpers for the MF tests: loading the MFeval sample files and turning a row of the MFeval
// reference tables (../shared/data/mf/README.md) into rtire inputs.
#pragma once

#include <cmath>
#include <memory>
#include <string>

#include "rtire/model.h"
#include "support/csv.h"
#include "support/shared_data.h"
#include "support/tyres.h"

namespace rtire::test {

/// Property file of a reference folder ("mf52", "mf61", "mf62").
inline std::string MfTirPath(const std::string& folder) {
  if (folder == "mf52") return SharedData("tir/mfeval/MagicFormula52_Parameters.tir");
  if (folder == "mf61") return SharedData("tir/mfeval/MagicFormula61_Parameters.tir");
  return SharedData("tir/mfeval/MagicFormula62_Parameters.tir");
}

/// One MFeval call as rtire inputs.
struct MfRow {
  SlipInput in{};
  mf::Options opt{};
  int use_mode = 111;
};

inline MfRow ReadMfRow(const CsvTable& t, std::size_t i) {
  MfRow r;
  r.use_mode = static_cast<int>(std::lround(t.Num(i, "use_mode")));
  (void)mf::OptionsFromUseMode(r.use_mode, r.opt);
  SlipInput in;
  in.Fz_N = t.Num(i, "Fz_in");
  in.kappa = t.Num(i, "kappa_in");
  in.alpha_rad = t.Num(i, "alpha_in");
  in.gamma_rad = t.Num(i, "gamma_in");
  in.phit_1pm = t.Num(i, "phit_in");
  in.vx_mps = t.Num(i, "Vx_in");
  if (in.vx_mps < 0) in.kappa = -in.kappa;  // MFeval's running-direction slip, as ISO
  in.p_pa = t.Num(i, "P_in");
  in.omega_radps = t.Num(i, "omega_in");
  in.omega_given = in.omega_radps != 0.0;
  r.in = MakeSteadyState(in);
  return r;
}

/// Relative error with scale max(1, |ref|).
inline double RelErr(double got, double ref) {
  return std::abs(got - ref) / std::max(1.0, std::abs(ref));
}

}  // namespace rtire::test
