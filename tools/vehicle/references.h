// The references of `rtire drive`'s verdicts: what a manoeuvre's result is compared with (the
// linear single-track, the tyre's peak friction and rolling resistance, seed 004's hand
// calculation). PeakSlip, MuTable and HandCalcAccelerate are declared in drive.h.
#pragma once

#include "rtire/model.h"
#include "vehicle/drive.h"

namespace rtire::vehicle {

/// The linear single-track's understeer gradient K (s^2/m) from the tyres' cornering stiffness
/// at the static load (two tyres per axle at half the axle load), and r/delta = V/(L + K V^2).
struct LinearRef {
  double Cf_Nprad, Cr_Nprad, K_s2pm;
  double gain(double V, double L) const { return V / (L + K_s2pm * V * V); }
};
/// The linear reference of the vehicle on its front and rear tyres at speed V (m/s).
LinearRef Linearise(const VehicleParams& p, const Model& front, const Model& rear, double V);

/// The tyre's rolling-resistance coefficient |M_y| / (F_z R_0) at 3 kN, free rolling at 20 m/s
/// (steady state through the runtime); 0 if the tyre does not configure.
double RollingResistanceCoefficient(const Model& tyre);

}  // namespace rtire::vehicle
