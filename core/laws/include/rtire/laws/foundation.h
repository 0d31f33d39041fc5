// rtire: the elastic foundation tyre law (seed 002 eqs. 1-23; ../shared/specs/models.md §4).
// A single row of foundation springs, stiffness c per unit length of contact, under uniform
// pressure F_z/l over the contact length l; slip s = |tan α| (lateral) or |κ| (longitudinal):
//     no sliding while c l² s <= μ F_z:  |F| = ½ c l² s,               |M_z| = c l³ s / 12 (trail l/6)
//     sliding:                           |F| = μF_z - (μF_z)²/(2 c l² s),
//                                        |M_z| = (μF_z)²/(4 c l s) - (μF_z)³/(6 c² l³ s²)
// Combined slip and camber act on the resultant "stiffness-slip" vector
//     S = (c_x l² κ,  c_y l² tan α + 2 C_C F_z γ)
// with the law above applied to |S| (the pure cases are exactly the seed's) and the force
// directed along (S_x, -S_y) (ISO: α > 0 gives F_y < 0; in adhesion F_y = -½c_y l² tan α - C_C F_z γ).
// M_z takes the slip-angle share S_α/|S| of the resultant moment. Contact length: LENGTH if
// given, else the chord 2 sqrt(R0² - (R0 - ρ)²) at the deflection ρ = F_z/K_z. docs/models.md §4.
// File: PROPERTY_FILE_FORMAT = 'RTIRE_FOUNDATION'.
#pragma once

#include "rtire/load_error.h"
#include "rtire/law.h"

namespace rtire::foundation {

struct Params {
  Real R0_m = 0;            ///< UNLOADED_RADIUS, m (> 0)
  Real width_m = 0;         ///< WIDTH, m (> 0)
  Real Kz_Npm = 0;          ///< VERTICAL_STIFFNESS, N/m (> 0)
  Real Cz_Nspm = 0;         ///< VERTICAL_DAMPING, N s/m (>= 0)
  Real cx_Npm2 = 0;         ///< FOUNDATION_STIFFNESS_X c_x, N/m per m of contact (> 0)
  Real cy_Npm2 = 0;         ///< FOUNDATION_STIFFNESS_Y c_y, N/m per m of contact (> 0)
  Real mu = 0;              ///< FRICTION μ (-), > 0 (times mu_road)
  Real CC_prad = 0;         ///< CAMBER_STIFFNESS_COEFF C_C, 1/rad (camber force C_C F_z γ)
  Real length_m = 0;        ///< CONTACT_LENGTH l, m (0: from the deflection)
  Real crr_m = 0;           ///< ROLLING_RESISTANCE lever, m
  Real sigma_x_m = 0;       ///< RELAX_LENGTH_X, m (absent: l/2)
  Real sigma_y_m = 0;       ///< RELAX_LENGTH_Y, m (absent: l/2)
  bool sigma_given = false;
};

/// Every field of Params, in order: the model blob's layout hash (rtire/layout_hash.h).
#define RTIRE_FOUNDATION_FIELDS(X) \
  X(R0_m) X(width_m) X(Kz_Npm) X(Cz_Nspm) X(cx_Npm2) X(cy_Npm2) X(mu) X(CC_prad) X(length_m) \
  X(crr_m) X(sigma_x_m) X(sigma_y_m) X(sigma_given)
RTIRE_PARAMS_LAYOUT(RTIRE_FOUNDATION_FIELDS)

/// The law derives nothing from its parameters: a Model holds them as they are (rtire/law.h,
/// "Prepared").
using Prepared = Params;
inline void PrepareInPlace(Prepared&) noexcept {}  // nothing to derive
inline Prepared Prepare(const Params& p) noexcept { return p; }

/// What its reader (rtire/law_load.h Load) can be asked beyond reading: nothing.
struct LoadOptions {};

Status Validate(const Params& p, LoadError& err) noexcept;
Real VerticalForce(const Params& p, Real pen_m, Real pen_rate_mps) noexcept;
/// Contact length l at load F_z, m.
Real ContactLength(const Params& p, Real Fz_N) noexcept;

/// The seed's single-direction law on S = c l² s >= 0 (stiffness times slip, N): force magnitude
/// and moment magnitude (the latter for the lateral direction), N and N m.
struct Magnitudes {
  Real F_N = 0;
  Real M_Nm = 0;
  bool sliding = false;
};
Magnitudes Law(Real S_N, Real l_m, Real muFz_N) noexcept;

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
  t.flags_saturation = false;  // approaches mu F_z asymptotically (docs/models.md section 4)
  return t;
}

}  // namespace rtire::foundation
