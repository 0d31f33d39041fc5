// A linear tyre for the vehicle tests: constant cornering stiffness C (N/rad), no load
// dependence, no lag; R_0 0.3 m, C_z 2e5 N/m, F_z,nom 4000 N, C_kappa 8e4 N.
#pragma once

#include "rtire/model.h"

namespace rtire::test {

inline Model LinearTyre(double C_Nprad) {
  Model m;
  m.kind = KindOf<linear::Params>();
  m.linear = linear::Params{};
  m.linear.R0_m = 0.3;
  m.linear.width_m = 0.2;
  m.linear.Kz_Npm = 2e5;
  m.linear.Fz_nom_N = 4000;
  m.linear.Ckappa_N = 8e4;
  m.linear.Calpha_Nprad = C_Nprad;
  m.linear.load_law = linear::LoadLaw::kConstant;
  return m;
}

}  // namespace rtire::test
