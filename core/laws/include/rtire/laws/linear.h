// rtire: the linear tyre law (seed 001 §3.1, seed 002 eqs. 4-16; ../shared/specs/models.md §1).
//     F_x = g(F_z)·C_κ·κ + F'_x0
//     F_y = -g(F_z)·(C_α·s_α + C_γ·γ) + F'_y0          s_α = α, or tan α (operating-point form)
//     M_z =  g(F_z)·(C_Mα·s_α + C_Mγ·γ)
//     M_y = -c_rr·F_z·d                                 d: smooth running direction
// with the load law g = 1 (CONSTANT), F_z/F_N (LOAD_PROPORTIONAL: C_α = C_S·F_z with
// C_S = C_α/F_N) or (F_z/F_N)·exp(-K·(F_z/F_N - 1)) (EXPONENTIAL, seed 002 eq. 9, maximum at
// F_z = F_N/K). No saturation and no friction bound: the linear law is what it is (a
// small-slip reference and a linearisation), and docs/models.md says so.
// File: PROPERTY_FILE_FORMAT = 'RTIRE_LINEAR' (docs/models.md §1).
#pragma once

#include <cstdint>

#include "rtire/load_error.h"
#include "rtire/law.h"

namespace rtire::linear {

enum class LoadLaw : std::uint8_t { kConstant, kLoadProportional, kExponential };

struct Params {
  Real R0_m = 0;             ///< UNLOADED_RADIUS, m (> 0)
  Real width_m = 0;          ///< WIDTH, m (> 0)
  Real Kz_Npm = 0;           ///< VERTICAL_STIFFNESS, N/m (> 0)
  Real Cz_Nspm = 0;          ///< VERTICAL_DAMPING, N s/m (>= 0)
  Real Fz_nom_N = 0;         ///< FNOMIN, reference load F_N of the load law, N (> 0)
  Real Ckappa_N = 0;         ///< LONGITUDINAL_STIFFNESS C_κ at F_N, N per unit slip (>= 0)
  Real Calpha_Nprad = 0;     ///< CORNERING_STIFFNESS C_α at F_N, N/rad (>= 0; ISO F_y = -C_α α)
  Real Cgamma_Nprad = 0;     ///< CAMBER_STIFFNESS C_γ at F_N, N/rad (ISO F_y = -C_γ γ)
  Real CMalpha_Nmprad = 0;   ///< ALIGNING_STIFFNESS C_Mα at F_N, N m/rad (ISO M_z = C_Mα α)
  Real CMgamma_Nmprad = 0;   ///< CAMBER_ALIGNING_STIFFNESS C_Mγ at F_N, N m/rad
  Real K_load = 0;           ///< LOAD_SENSITIVITY K of the exponential law (-), >= 0
  Real Fx0_N = 0;            ///< FX0, operating-point offset F'_x0, N
  Real Fy0_N = 0;            ///< FY0, operating-point offset F'_y0, N (ISO)
  Real crr_m = 0;            ///< ROLLING_RESISTANCE lever c_rr, m (M_y = -c_rr F_z)
  Real sigma_x_m = 0;        ///< RELAX_LENGTH_X, m (< 1e-4: no lag)
  Real sigma_y_m = 0;        ///< RELAX_LENGTH_Y, m
  LoadLaw load_law = LoadLaw::kConstant;  ///< [MODEL] STIFFNESS_LAW
  bool use_tan_alpha = false;             ///< USE_TAN_ALPHA: s_α = tan α (seed 001 operating point)
};

/// Every field of Params, in order: the model blob's layout hash (rtire/layout_hash.h).
#define RTIRE_LINEAR_FIELDS(X) \
  X(R0_m) X(width_m) X(Kz_Npm) X(Cz_Nspm) X(Fz_nom_N) X(Ckappa_N) X(Calpha_Nprad) \
  X(Cgamma_Nprad) X(CMalpha_Nmprad) X(CMgamma_Nmprad) X(K_load) X(Fx0_N) X(Fy0_N) X(crr_m) \
  X(sigma_x_m) X(sigma_y_m) X(load_law) X(use_tan_alpha)
RTIRE_PARAMS_LAYOUT(RTIRE_LINEAR_FIELDS)

/// The law derives nothing from its parameters: a Model holds them as they are (rtire/law.h,
/// "Prepared").
using Prepared = Params;
inline void PrepareInPlace(Prepared&) noexcept {}  // nothing to derive
inline Prepared Prepare(const Params& p) noexcept { return p; }

/// What its reader (rtire/law_load.h Load) can be asked beyond reading: nothing.
struct LoadOptions {};

Status Validate(const Params& p, LoadError& err) noexcept;
/// F_z = max(0, Kz·pen + Cz·pen_rate), N.
Real VerticalForce(const Params& p, Real pen_m, Real pen_rate_mps) noexcept;
/// Load factor g(F_z) of the stiffnesses (1 at F_z = F_N for every law), >= 0.
Real LoadFactor(const Params& p, Real Fz_N) noexcept;
/// The linear law, ISO-W. Effective rolling radius: the loaded radius R0 - F_z/Kz.
/// Outputs::kWrench leaves the extras that equal ZeroSlipProperties (K_xk, K_ya, sigma_x,
/// sigma_y, the saturation slips) at 0; the others are computed either way.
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
  t.bound = FrictionBound::kNone;
  t.no_bound_why = "the linear law has no friction bound (docs/models.md section 1)";
  t.flags_saturation = false;
  return t;
}

}  // namespace rtire::linear
