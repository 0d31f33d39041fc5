// Reference rows embedded at configure time (reference_rows.cmake): the inputs and reference
// outputs of a subset of ../shared/data's Harty (original Fortran) and MF 6.1 (MFeval 4.0) tables.
#pragma once

#include <cstddef>

namespace rtire::target {

struct HartyReferenceRow {
  double set;  ///< 0 car (harty_car_205_60R15.tir), 1 motorcycle (harty_tg2_motorcycle.tir)
  double kappa, alpha_rad_sae, gamma_rad, surf, dir, pen_m, pen_rate_mps;
  double Fx_N, Fy_N, Fz_N, Mx_Nm, My_Nm, Mz_Nm;
};
struct MfReferenceRow {
  double use_mode, Fz_N, kappa, alpha_rad, gamma_rad, phit_1pm, vx_mps, p_pa, omega_radps;
  double Fx_N, Fy_N, Mx_Nm, My_Nm, Mz_Nm;
};

extern const HartyReferenceRow kHartyRows[];
extern const std::size_t kHartyRowCount;
extern const MfReferenceRow kMfRows[];
extern const std::size_t kMfRowCount;

}  // namespace rtire::target
