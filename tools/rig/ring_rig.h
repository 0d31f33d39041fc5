// The rigid ring's rig scenarios (docs/comfort.md): ring-modes (the ring's modes, rim held at the
// loaded height of F_z = FNOMIN, standstill and rolling), cleat-drum (a cleat at fixed axle
// height, point vs envelope, relaxation vs ring), brake-judder (a sinusoidal brake torque, the
// F_x transfer). No I/O here: the command (tools/rtire/rig_ring.cpp) writes.
#pragma once

#include <vector>

#include "rtire/model.h"
#include "rtire/ring.h"
#include "rtire/roads/contact.h"
#include "rtire/roads/surface.h"

namespace rtire::rig {

/// One step at the axle: the tyre's wrench on the rim, W (= E on the flat), N and N m.
struct AxleSample {
  double t_s = 0, x_m = 0;
  double fx_N = 0, fy_N = 0, fz_N = 0, mx_Nm = 0, my_Nm = 0, mz_Nm = 0;
};

/// The rim height over a flat road at z = 0 at which the tyre at rest carries Fz_N: the ring's
/// static equilibrium (residual spring at s_z times the belt penetration, sidewall Fz/c_bz) when
/// `ring` is active, else the law's vertical force; m. False when the law never carries Fz_N.
bool LoadedHeight(const Model& m, const RingPrepared& ring, double Fz_N, double& h_m);

/// The belt displacement that starts the loaded standstill modes: z 0.1 mm, and in plane the sum
/// of the two fore-aft/wind-up eigenvectors of the spec's closed form at the lever r_m (x 0.1 mm
/// in the low mode, 0.3 mm in the high one, which the patch damps faster), the patch deflection
/// following the belt's contact point (it sticks); y 0.1 mm, psi and phi 0.3 mrad.
RingState ModesKick(const RingPrepared& p, double r_m);

/// ring-modes: the rim fixed at h_m over the flat, at speed_mps (rolling freely at omega = V/R_e),
/// first settled for settle_s, then the belt displaced by `kick` and recorded for record_s. `ok`
/// false when a step was rejected or a number was not finite.
std::vector<AxleSample> RingModesRun(const Model& m, double h_m, double speed_mps, double dt_s, double settle_s,
                                     double record_s, const RingState& kick, bool& ok);

/// Amplitude spectrum of x (its mean removed) at f_Hz (direct DFT, Hann window).
std::vector<double> Spectrum(const std::vector<double>& x, double dt_s, const std::vector<double>& f_Hz);
/// The frequency of the largest spectral value within [lo, hi], Hz (0 if none).
double PeakIn(const std::vector<double>& spectrum, const std::vector<double>& f_Hz, double lo_Hz, double hi_Hz);

/// cleat-drum: the rim at h_m moving along +x at speed_mps over `road` (rolling freely), with
/// `contact`, the ring on or off. Returns the samples; `ok` as RingModesRun.
std::vector<AxleSample> CleatDrumRun(const Model& m, RingMode mode, const roads::ContactSetup& contact,
                                     const roads::Road& road, double h_m, double x_from_m, double x_to_m,
                                     double speed_mps, double dt_s, bool& ok);

/// The wheel's spin inertia the brake-judder rig integrates, kg m^2: an MF file's IYY (the
/// tyre's), else 1 kg m^2; on the ring the belt's BELT_IYY is the ring's, so the rim's is IYY
/// minus it (`ring` active), the same wheel in total.
double RimSpinInertia(const Model& m, const RingPrepared& ring);

/// The brake-judder rig's linear model (docs/comfort.md "brake-judder"): the rim (spin inertia
/// I_rim) and the belt (fore-aft x, wind-up phi) on their sidewalls, the patch's residual spring
/// c_rx behind its slip relaxation lambda = |V|/sigma_rx, linearised about steady rolling with
/// the axle held; the sidewall's offsets' levers (z0 F_x, F_z x) included. SI units.
struct JudderModel {
  double m_kg = 0, Ib_kgm2 = 0, Ir_kgm2 = 0;       ///< belt mass, belt and rim spin inertias
  double cbx_Npm = 0, kbx_Nspm = 0, cth_Nmprad = 0, kth_Nmsprad = 0;  ///< sidewalls
  double crx_Npm = 0, lambda_1ps = 0;              ///< residual spring, patch relaxation rate
  double r_m = 0, Re_m = 0, Fz_N = 0, z0_m = 0;    ///< belt lever, rolling radius, load, belt's static z
};
/// The model of the ring `p` under `m` at Fz_N rolling at speed_mps, rim at h_m (rim spin I_rim).
JudderModel JudderModelOf(const Model& m, const RingPrepared& p, double Fz_N, double h_m, double speed_mps,
                          double I_rim_kgm2);
/// |F_x at the axle / brake torque| of the model at f_Hz, N per N m.
double JudderGain(const JudderModel& j, double f_Hz);
/// The frequency of the model's largest gain in [lo_Hz, hi_Hz] (0.01 Hz scan), Hz.
double JudderPeak(const JudderModel& j, double lo_Hz, double hi_Hz);
/// The peak of sampled values: the vertex of the parabola through the largest interior sample
/// and its neighbours (f uniform), Hz; the largest sample's f at an end.
double InterpolatedPeak(const std::vector<double>& f_Hz, const std::vector<double>& y);

/// brake-judder: the rim at h_m moving at speed_mps, its spin integrated with the inertia
/// I_rim (kg m^2) under a brake torque T0 + T1 sin(2 pi f t); returns the amplitude of F_x at f
/// (over the last half of the run) divided by T1, N per N m, for each f. `ok` as RingModesRun.
std::vector<double> BrakeJudderTransfer(const Model& m, RingMode mode, double h_m, double speed_mps, double I_rim_kgm2,
                                        double T0_Nm, double T1_Nm, const std::vector<double>& f_Hz, double dt_s,
                                        bool& ok);

}  // namespace rtire::rig
