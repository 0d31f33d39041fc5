// Shared set-up of the fit tests: the built-in tyres as truth, the shipped example's spec.
#pragma once

#include <memory>
#include <string>

#include "fit/synth.h"
#include "support/tyres.h"

namespace rtire::fit::test {

inline std::unique_ptr<rtire::test::LoadedTyre> BuiltinTyre(const std::string& name) {
  return rtire::test::LoadTyreFile(std::string(RTIRE_SOURCE_DIR) + "/data/tyres/" + name + ".tir");
}

/// The spec of data/fit/mf61_car_sweeps.tdx: 3 loads, 3 cambers, pure and combined sweeps, 1 %
/// noise, seed 31.
inline SynthSpec ExampleSpec() {
  SynthSpec s;
  s.loads_N = {2500, 4500, 6500};
  s.cambers_rad = {0.0, 0.0349065850398866, 0.0698131700797732};  // 0, 2, 4 deg
  s.combined_alphas_rad = {-0.0698131700797732, -0.0349065850398866, 0.0349065850398866, 0.0698131700797732};
  s.points_per_sweep = 41;
  s.noise = 0.01;
  s.seed = 31;
  return s;
}

/// The samples as TYDEX with mf61_car's prerequisites as constants (205 mm, 55 %, rim 0.203 m,
/// 4500 N, 230 kPa).
inline TydexFile ExampleTydex(const Dataset& d) { return ToTydex(d, 0.205, 0.55, 0.203, 4500, 230e3); }

inline const char* ExamplePath() { return RTIRE_SOURCE_DIR "/data/fit/mf61_car_sweeps.tdx"; }

}  // namespace rtire::fit::test
