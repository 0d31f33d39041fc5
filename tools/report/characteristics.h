// A tyre's steady-state characteristics at one load, as `rtire report` tabulates them (seed 002's
// quantities: cornering and camber stiffness and their coefficients, peak friction, aligning
// stiffness and pneumatic trail, radii, vertical stiffness, rolling resistance). Pure functions
// of the law: every number comes from rtire::Evaluate / rtire::VerticalForce at forward running.
//
// Signs: ISO 8855 / TYDEX-W (alpha > 0 gives F_y < 0 and, for a normal tyre, M_z > 0). The
// stiffnesses are stated as positive magnitudes: C_alpha = -dF_y/dalpha, C_gamma = -dF_y/dgamma
// (gamma > 0 leans the top to -y and pushes the tyre to -y), C_kappa = dF_x/dkappa,
// C_Malpha = dM_z/dalpha, all at zero slip and zero camber.
//
// Slip convention: kappa is the ISO slip -V_sx/|V_x| (SlipInput::kappa of every law, law.h);
// every evaluation here runs forward (V_x > 0).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rtire/model.h"

namespace rtire::report {

inline constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;  ///< rad per degree

/// Where a number comes from (the table says it beside the number).
enum class Source : std::uint8_t {
  kLaw,         ///< the law's own extras (ModelExtras) at zero slip
  kDifference,  ///< central finite difference of the steady-state law
  kSearch,      ///< maximum of a dense sweep, refined by golden-section search
  kSweepEnd,    ///< no maximum inside the sweep (still rising): the value at its end
  kDerived,     ///< formed from other rows of the table (ratio, unit change)
  kWrench,      ///< read from the steady-state wrench at zero slip
  kVertical,    ///< from the vertical law (rtire::VerticalForce), solved for the load
};

/// Short text for the table ("law", "central difference", ...).
const char* SourceText(Source s) noexcept;

struct Value {
  double v = 0;
  Source source = Source::kLaw;
};

/// The operating conditions of every evaluation of one tyre.
struct Conditions {
  double vx_mps = 20;  ///< forward speed, m/s (> 0: ISO kappa = the law's kappa)
  double kappa_max = 1;                        ///< end of the longitudinal peak search (-)
  double alpha_max_rad = 0.5235987755982988;   ///< end of the lateral and M_z peak search (30 deg)
};

/// The characteristics at one load (table rows; see Fields() for labels and units).
struct LoadCharacteristics {
  double Fz_N = 0;          ///< the load, N
  Value Calpha_Nprad;       ///< cornering stiffness C_alpha = -dF_y/dalpha, N/rad
  Value Calpha_Npdeg;       ///< the same, N/deg
  Value CS_pdeg;            ///< cornering stiffness coefficient CS = C_alpha/F_z, 1/deg
  Value KCSFV;              ///< load sensitivity of CS: -(F_nom/CS) dCS/dF_z (seed 002 eq. 9), -
  Value Ckappa_N;           ///< longitudinal slip stiffness dF_x/dkappa, N
  Value Cgamma_Nprad;       ///< camber stiffness C_gamma = -dF_y/dgamma, N/rad
  Value CC_pdeg;            ///< camber stiffness coefficient CC = C_gamma/F_z, 1/deg
  Value mu_x_peak;          ///< peak F_x/F_z at driving slip (kappa > 0), -
  Value kappa_at_mu_x;      ///< the slip of that peak, -
  Value mu_y_peak;          ///< peak -F_y/F_z at alpha > 0, -
  Value alpha_at_mu_y_deg;  ///< the slip angle of that peak, deg
  Value CMalpha_Nmprad;     ///< aligning stiffness dM_z/dalpha, N m/rad
  Value trail0_m;           ///< pneumatic trail at zero slip C_Malpha/C_alpha, m
  Value Mz_peak_Nm;         ///< peak M_z at alpha > 0, N m
  Value alpha_at_Mz_peak_deg;  ///< the slip angle of that peak, deg
  Value sigma_x_m;          ///< longitudinal relaxation length, m
  Value sigma_y_m;          ///< lateral relaxation length, m
  Value Re_m;               ///< effective rolling radius, m
  Value Rl_m;               ///< loaded radius, m
  Value contact_length_m;   ///< contact length 2a, m
  Value deflection_m;       ///< vertical deflection under the load, m
  Value Kz_Npm;             ///< vertical stiffness, N/m
  Value rr_lever_m;         ///< rolling-resistance lever -M_y/F_z, m
  Value f_rr;               ///< rolling-resistance coefficient -M_y/(F_z R_l), -
};

/// One table row: key (stable, for tests), label, unit, printf format and the member.
struct Field {
  const char* key;
  const char* label;
  const char* unit;
  const char* format;
  Value LoadCharacteristics::*member;
};
/// Every row of the table, in order.
const std::vector<Field>& Fields();

/// The tyre's nominal load, N, and where it comes from (e.g. "FNOMIN").
struct NominalLoad {
  double Fz_N = 4000;
  std::string source;
};

/// The law's nominal load: MF and linear FNOMIN, HSRI FNOMIN, Harty RATED_LOAD. The Fiala,
/// foundation and brush laws have none: the file's [VERTICAL] FNOMIN if it has one, else 4000 N.
NominalLoad NominalLoadOf(const Model& m, const tir::Document* doc);

/// The default speed of a tyre: the MF file's LONGVL, else 20 m/s.
double DefaultSpeed(const Model& m) noexcept;

/// Steady-state evaluation at forward running (V_x = c.vx_mps), nominal pressure, mu_road 1.
ForceOutput SteadyState(const Model& m, const Conditions& c, double Fz_N, double kappa,
                        double alpha_rad, double gamma_rad);

/// C_alpha at the load (law extras Kya_Nprad, else a central difference), N/rad.
Value CorneringStiffness(const Model& m, const Conditions& c, double Fz_N);

/// Peak F_x/F_z (kappa in [0, kappa_max]) and peak -F_y/F_z (alpha in [0, alpha_max]) with the
/// slip of each peak; `slip` in the sweep's unit (kappa, rad).
struct FrictionPeak {
  Value mu;
  Value slip;
};
FrictionPeak PeakMuX(const Model& m, const Conditions& c, double Fz_N);
FrictionPeak PeakMuY(const Model& m, const Conditions& c, double Fz_N);

/// The penetration (m) at which the vertical law carries Fz_N (bisection), >= 0.
double DeflectionAtLoad(const Model& m, const Conditions& c, double Fz_N);

/// Every characteristic at one load. `Fz_nom_N` is the reference load of KCSFV.
LoadCharacteristics Characterise(const Model& m, const Conditions& c, double Fz_N, double Fz_nom_N);

}  // namespace rtire::report
