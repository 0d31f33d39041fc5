// rtire: the HSRI (Dugoff) tyre law with the extensions of seed 001 §3.2
// (../shared/specs/models.md §2). ISO-W signs; κ is clamped to [-1, 1] (flagged).
//     S_x = C_κ κ,   S_y = C_α tan α + C_γ γ (1 - |κ|)
//     s_R = |S| / (μ F_z (1 - |κ|))                      usage of the sticking limit
//     s_R <= 1/2:  (F_x, F_y) = (S_x, -S_y) / (1 - |κ|)
//     s_R >  1/2:  the same times (s_R - 1/4)/s_R²       (Dugoff's f(λ) = (2 - λ)λ, λ = 1/(2 s_R))
// computed with r = 1/s_R = μ F_z (1 - |κ|)/|S| so the locked wheel (|κ| = 1) gives the finite
// sliding force μ F_z (S_x, -S_y)/|S|. In sticking F_y = -C_α tan α/(1-|κ|) - C_γ γ exactly.
// Extensions: load-dependent cornering stiffness C_α = (c_α1 - c_α2 F_z/F_N) F_z (floored at 0);
// castor n_R = n_R0 F_z/F_z0 (or a/3 from the contact half-length a if n_R0 = 0);
//     M_z = -F_y n_y - F_x y_c + C_Mγ γ
//     n_y = n_R·h(r)·r/(r + C_Kor (1 - r/2)),   y_c = -(4/3) a tan α h(r) + F_y / c_y
// with h(r) = r(3 - r)/(4 - r) (= 1 while sticking, r >= 2): the seed's partial-sliding trail
// and lateral lever rewritten in r; the C_Kor factor is rtire's reading of the illegible
// correction (continuous at s_R = 1/2, n_y -> 0 as s_R -> ∞). docs/models.md §2.
// File: PROPERTY_FILE_FORMAT = 'RTIRE_HSRI'.
#pragma once

#include "rtire/load_error.h"
#include "rtire/law.h"

namespace rtire::hsri {

struct Params {
  Real R0_m = 0;             ///< UNLOADED_RADIUS R_0, m (> 0)
  Real width_m = 0;          ///< WIDTH, m (> 0)
  Real c1_Npm = 0;           ///< VERTICAL_STIFFNESS c_1 (initial slope), N/m (> 0)
  Real Cz_Nspm = 0;          ///< VERTICAL_DAMPING, N s/m (>= 0)
  Real s1_m = 0;             ///< SUB_TANGENT s_1 of the load-deflection curve, m (0: linear;
                             ///< else F_z = c_1 s_1 (exp(ρ/s_1) - 1), constant subtangent s_1)
  Real mu = 0;               ///< FRICTION μ (-), > 0 (times mu_road)
  Real Ckappa_N = 0;         ///< LONGITUDINAL_STIFFNESS C_κ, N per unit slip (> 0)
  Real Calpha_Nprad = 0;     ///< CORNERING_STIFFNESS C_α, N/rad (used when c_α1 = 0)
  Real calpha1_prad = 0;     ///< CORNERING_COEFF_1 c_α1, 1/rad (0: constant C_α)
  Real calpha2_prad = 0;     ///< CORNERING_COEFF_2 c_α2, 1/rad
  Real FzN_N = 0;            ///< FNOMIN F_N of the cornering-stiffness law, N (> 0)
  Real Cgamma_Nprad = 0;     ///< CAMBER_STIFFNESS C_γ, N/rad (ISO: F_y = -C_γ γ)
  Real CMgamma_Nmprad = 0;   ///< CAMBER_ALIGNING_STIFFNESS C_Mγ, N m/rad (M_z += C_Mγ γ)
  Real nR0_m = 0;            ///< CASTOR n_R0 at load F_z0, m (0: castor a/3 from the contact)
  Real Fz0_N = 0;            ///< CASTOR_LOAD F_z0, N (> 0 if n_R0 > 0)
  Real cy_Npm = 0;           ///< CARCASS_LATERAL_STIFFNESS c_y, N/m (default 0.5 c_1, seed)
  Real C_kor = 0;            ///< TRAIL_CORRECTION C_Kor (-), >= 0 (0: the seed's bare trail)
  Real crr_m = 0;            ///< ROLLING_RESISTANCE lever, m
  Real sigma_x_m = 0;        ///< RELAX_LENGTH_X, m
  Real sigma_y_m = 0;        ///< RELAX_LENGTH_Y, m (absent: C_α/c_y at the load)
  bool sigma_y_given = false;
};

/// Every field of Params, in order: the model blob's layout hash (rtire/layout_hash.h).
#define RTIRE_HSRI_FIELDS(X) \
  X(R0_m) X(width_m) X(c1_Npm) X(Cz_Nspm) X(s1_m) X(mu) X(Ckappa_N) X(Calpha_Nprad) \
  X(calpha1_prad) X(calpha2_prad) X(FzN_N) X(Cgamma_Nprad) X(CMgamma_Nmprad) X(nR0_m) X(Fz0_N) \
  X(cy_Npm) X(C_kor) X(crr_m) X(sigma_x_m) X(sigma_y_m) X(sigma_y_given)
RTIRE_PARAMS_LAYOUT(RTIRE_HSRI_FIELDS)

/// The law derives nothing from its parameters: a Model holds them as they are (rtire/law.h,
/// "Prepared").
using Prepared = Params;
inline void PrepareInPlace(Prepared&) noexcept {}  // nothing to derive
inline Prepared Prepare(const Params& p) noexcept { return p; }

/// What its reader (rtire/law_load.h Load) can be asked beyond reading: nothing.
struct LoadOptions {};

Status Validate(const Params& p, LoadError& err) noexcept;
/// F_z(ρ) + C_z ρ̇, never tensile, N.
Real VerticalForce(const Params& p, Real pen_m, Real pen_rate_mps) noexcept;
/// Deflection at load F_z (inverse of the spring law), clamped to [0, R_0], m.
Real DeflectionAt(const Params& p, Real Fz_N) noexcept;
/// Cornering stiffness at load F_z, N/rad, >= 0.
Real CorneringStiffness(const Params& p, Real Fz_N) noexcept;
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
  t.flags_saturation = false;  // approaches mu F_z asymptotically (docs/models.md section 2)
  return t;
}

}  // namespace rtire::hsri
