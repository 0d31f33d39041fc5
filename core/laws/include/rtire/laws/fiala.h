// rtire: the Fiala tyre model as ADAMS defines it (../shared/specs/models.md §3,
// ecosystem-notes.md §2.4). ISO-W signs:
//     S_α = min(1, sqrt(κ² + tan²α))             comprehensive slip
//     U   = μ_road·(U_MAX - (U_MAX - U_MIN)·S_α)
//     S*  = U·F_z / (2·C_slip);   F_x = C_slip·κ (|κ| <= S*),
//                                 sgn κ·(U F_z - (U F_z)²/(4|κ| C_slip)) otherwise
//     α*  = atan(3·U·F_z / C_α);  H = 1 - C_α|tan α|/(3 U F_z)
//     F_y = -U F_z (1 - H³) sgn α (|α| <= α*),  -U F_z sgn α otherwise
//     M_z =  U F_z W (1 - H) H³ sgn α (|α| <= α*), 0 otherwise
//     M_y = -C_rr F_z d   (d: running direction, smooth through zero speed)
// F_y is exactly the parabolic-pressure brush law with C_Fα = CALPHA, μ = U (tested against
// brush::PureSlip). Fiala has no camber force: CGAMMA is read and not used (ADAMS: "camber has
// no effect"). The rolling radius for κ is the loaded radius R0 - F_z/K_z (as Chrono).
// File: PROPERTY_FILE_FORMAT = 'FIALA' with the modern keys, or the classic ten parameters
// R1 R2 CNORMAL CSLIP CALPHA CGAMMA CRR RDR U0 U1 (docs/models.md §3).
#pragma once

#include <cstdint>

#include "rtire/load_error.h"
#include "rtire/law.h"

namespace rtire::fiala {

struct Params {
  Real R0_m = 0;            ///< UNLOADED_RADIUS (R1), m (> 0)
  Real width_m = 0;         ///< WIDTH (R2), m (> 0): the M_z lever of Fiala
  Real Kz_Npm = 0;          ///< VERTICAL_STIFFNESS (CNORMAL), N/m (> 0)
  Real Cz_Nspm = 0;         ///< VERTICAL_DAMPING, N s/m (>= 0); classic: 2·RDR·sqrt(m·CNORMAL)
  Real crr_m = 0;           ///< ROLLING_RESISTANCE (CRR), lever, m (M_y = -CRR F_z)
  Real Cslip_N = 0;         ///< CSLIP, dF_x/dκ at zero slip, N (> 0)
  Real Calpha_Nprad = 0;    ///< CALPHA, |dF_y/dα| at zero slip, N/rad (> 0; file unit N/ANGLE)
  Real Cgamma_Nprad = 0;    ///< CGAMMA, N/rad: read, not used (Fiala has no camber force)
  Real mu_min = 0;          ///< UMIN (U1), friction at full slip S_α = 1 (-)
  Real mu_max = 0;          ///< UMAX (U0), friction at zero slip (-)
  Real sigma_x_m = 0;       ///< RELAX_LENGTH_X, m (< 1e-4: no lag)
  Real sigma_y_m = 0;       ///< RELAX_LENGTH_Y, m
  std::int32_t use_mode = 0;  ///< USE_MODE (informative)
  bool classic = false;       ///< the file used the classic ten parameters
};

/// Every field of Params, in order: the model blob's layout hash (rtire/layout_hash.h).
#define RTIRE_FIALA_FIELDS(X) \
  X(R0_m) X(width_m) X(Kz_Npm) X(Cz_Nspm) X(crr_m) X(Cslip_N) X(Calpha_Nprad) X(Cgamma_Nprad) \
  X(mu_min) X(mu_max) X(sigma_x_m) X(sigma_y_m) X(use_mode) X(classic)
RTIRE_PARAMS_LAYOUT(RTIRE_FIALA_FIELDS)

/// The law derives nothing from its parameters: a Model holds them as they are (rtire/law.h,
/// "Prepared").
using Prepared = Params;
inline void PrepareInPlace(Prepared&) noexcept {}  // nothing to derive
inline Prepared Prepare(const Params& p) noexcept { return p; }

/// What its reader (rtire/law_load.h Load) can be asked beyond reading: nothing.
struct LoadOptions {};

Status Validate(const Params& p, LoadError& err) noexcept;
Real VerticalForce(const Params& p, Real pen_m, Real pen_rate_mps) noexcept;
/// Friction U of the comprehensive slip (before any floor), times mu_road.
Real Friction(const Params& p, Real kappa, Real alpha_rad, Real mu_road) noexcept;
ForceOutput Evaluate(const Params& p, const SlipInput& in, Outputs outputs = Outputs::kAll) noexcept;
/// The geometry and vertical properties the runtime needs (model.h ModelGeometry).
ModelGeometry Geometry(const Params& p) noexcept;
/// The runtime's zero-slip properties at z (model.h RuntimeProperties): the extras Evaluate
/// reports at zero slip, bit for bit, without the forces.
RuntimeProperties ZeroSlipProperties(const Params& p, const ZeroSlipPoint& z) noexcept;
/// The vertical law in the registry's form (the slips are not used).
inline Real VerticalForce(const Params& p, Real pen_m, Real pen_rate_mps, const SlipInput&) noexcept {
  return VerticalForce(p, pen_m, pen_rate_mps);
}

/// The law's physical facts the rig checks (rtire/law.h LawTraits).
constexpr LawTraits Traits(const Params&) noexcept {
  LawTraits t = SimpleLawTraits();
  t.camber_force = false;
  t.no_camber_why = "Fiala has no camber force: CGAMMA is read and not used (docs/models.md section 3)";
  t.bound = FrictionBound::kPerAxis;  // no friction circle: |F_x|, |F_y| each <= U F_z
  t.flags_saturation = false;         // it flags only lateral full sliding (|alpha| > alpha*)
  return t;
}

}  // namespace rtire::fiala
