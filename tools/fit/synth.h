// Synthetic measurements from a known model, for the fit's verification and the shipped
// example (data/fit/): pure lateral, pure longitudinal and combined sweeps at every load,
// camber and pressure, with Gaussian noise of a stated fraction of each sweep's peak, from a
// seeded generator (the same seed gives the same data on every run).
#pragma once

#include <cstdint>
#include <vector>

#include "fit/data.h"
#include "fit/tydex.h"
#include "rtire/model.h"

namespace rtire::fit {

struct SynthSpec {
  std::vector<double> loads_N{2500, 4500, 6500};
  std::vector<double> cambers_rad{0.0, 0.035, 0.07};
  std::vector<double> pressures_pa{0.0};  ///< 0: the model's nominal pressure
  std::vector<double> combined_alphas_rad{-0.07, -0.035, 0.035, 0.07};  ///< kappa sweeps at these
  double alpha_max_rad = 0.21;   ///< pure lateral sweep +-alpha_max
  double kappa_max = 0.3;        ///< longitudinal sweeps +-kappa_max
  int points_per_sweep = 101;
  double vx_mps = 16.7;
  double noise = 0.01;           ///< noise sigma as a fraction of each sweep's peak |value|
  std::uint64_t seed = 1;
  double dt_s = 0.01;            ///< time between samples
};

/// The samples (ISO-W, SI; every channel measured), the truth plus noise.
Dataset Synthesize(const Model& truth, const SynthSpec& spec);

/// The same data as a TYDEX 1.3 file: channels in deg, km/h, kPa (converted on reading), the
/// constants NOMWIDTH (mm), ASPRATIO (%), RIMDIAME (inch), INFLPRES (kPa) and FZW (N).
/// width_m, aspect, rim_radius_m, Fz_nom_N, p_nom_pa: the tyre's prerequisites.
TydexFile ToTydex(const Dataset& d, double width_m, double aspect, double rim_radius_m, double Fz_nom_N,
                  double p_nom_pa);

}  // namespace rtire::fit
