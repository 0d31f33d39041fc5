// rtire: the brush tyre model (Pacejka, Tyre and Vehicle Dynamics, ch. 3 incl. camber and turn
// slip; seed 003; ../shared/specs/models.md §5). Rigid carcass, tread elements of stiffness
// c_px, c_py per unit length (per unit area times the width), contact half-length a, half-width
// b, friction μ. Derived in the ISO-W frame (the book's adapted-SAE derivations differ in signs):
//     σ_x = κ/(1+κ_r), σ_y = tan α/(1+κ_r)                  theoretical slips (1+κ_r floored)
//     σ_φ = d φ_t/(1+κ_r) - (1 - ε_γ) sin γ / R_e           spin per rolled distance, 1/m
// with κ, α, φ_t in ISO (-V_sx/|V_x|, ...) and 1 + κ_r = 1 + d κ = V_r/V_x in the running
// direction d = sign(V_x) (see Slips): a locked wheel slides fully forward and in reverse.
// so that α > 0, γ > 0 (top to -y) and turning left (φ_t < 0) all give F_y < 0. In adhesion an
// element at (x, y) entering at x = a carries
//     u = (σ_x - σ_φ y)(a - x),   v = -σ_y (a - x) + ½ σ_φ (a² - x²)
// and it slides (force μ q_z, directed against its sliding velocity) where c|e| would exceed
// μ q_z, q_z = (3F_z/4a)(1 - x²/a²) (parabolic). Two solvers:
//  * ANALYTIC, single row (b = 0), parabolic pressure, θ = 2 c_p a²/(3 μ F_z):
//      combined slip on λ = |(θ_x σ_x, θ_y σ_y)| (exact for c_px = c_py; Pacejka's approximation
//      otherwise): F = μF_z(3λ - 3λ² + λ³), M_z = μF_z a λ(1-λ)³ θ_yσ_y/λ (λ < 1);
//      pure spin (3.62-3.71), spin with side slip small (3.72-3.76, θ* = θ/(1 + p sgn σ_y)) and
//      large (3.77-3.87: exact piecewise integration of the single-row deflection between its
//      adhesion and two sliding zones). Spin with longitudinal slip has no single-row formula:
//      the numerical solver (one row) is used.
//  * NUMERICAL: the tread-element model, a fixed number of elements per row and rows across
//    2b, no allocation: each row's element is followed from the leading to the trailing edge
//    (exact adhesion increments, return mapping onto the friction circle when sliding). Combined
//    slip, camber, turn slip, contact width, parabolic or uniform pressure. It is the oracle of
//    the analytic formulas and the general real-time brush model.
// File: PROPERTY_FILE_FORMAT = 'RTIRE_BRUSH' (docs/models.md §5).
#pragma once

#include <cstdint>

#include "rtire/load_error.h"
#include "rtire/law.h"

namespace rtire::brush {

enum class Solver : std::uint8_t { kAnalytic, kNumerical };
enum class Pressure : std::uint8_t { kParabolic, kUniform };

inline constexpr std::int32_t kMaxElements = 4000;  ///< per row
inline constexpr std::int32_t kMaxRows = 16;

struct Params {
  Real R0_m = 0;          ///< UNLOADED_RADIUS, m (> 0)
  Real width_m = 0;       ///< WIDTH, m (> 0)
  Real Kz_Npm = 0;        ///< VERTICAL_STIFFNESS, N/m (> 0)
  Real Cz_Nspm = 0;       ///< VERTICAL_DAMPING, N s/m (>= 0)
  Real cpx_Npm2 = 0;      ///< TREAD_STIFFNESS_X c_px, N/m per m of contact length (> 0)
  Real cpy_Npm2 = 0;      ///< TREAD_STIFFNESS_Y c_py, N/m per m of contact length (> 0)
  Real mu = 0;            ///< FRICTION μ (-), > 0 (times mu_road)
  Real a_m = 0;           ///< CONTACT_HALF_LENGTH a, m (0: half the chord at ρ = F_z/K_z)
  Real b_m = 0;           ///< CONTACT_HALF_WIDTH b, m (default WIDTH/2; numerical rows span 2b)
  Real eps_gamma = 0;     ///< CAMBER_REDUCTION ε_γ (-), in [0, 1] (1: camber gives no spin)
  Real crr_m = 0;         ///< ROLLING_RESISTANCE lever, m
  Real sigma_x_m = 0;     ///< RELAX_LENGTH_X, m (absent: a)
  Real sigma_y_m = 0;     ///< RELAX_LENGTH_Y, m (absent: a)
  bool sigma_given = false;
  Solver solver = Solver::kAnalytic;        ///< [MODEL] SOLVER = 'ANALYTIC' | 'NUMERICAL'
  Pressure pressure = Pressure::kParabolic; ///< [NUMERICAL] PRESSURE = 'PARABOLIC' | 'UNIFORM'
  std::int32_t elements = 200;  ///< [NUMERICAL] ELEMENTS per row, [2, kMaxElements]
  std::int32_t rows = 1;        ///< [NUMERICAL] ROWS across the width, [1, kMaxRows]
};

/// Every field of Params, in order: the model blob's layout hash (rtire/layout_hash.h).
#define RTIRE_BRUSH_FIELDS(X) \
  X(R0_m) X(width_m) X(Kz_Npm) X(Cz_Nspm) X(cpx_Npm2) X(cpy_Npm2) X(mu) X(a_m) X(b_m) \
  X(eps_gamma) X(crr_m) X(sigma_x_m) X(sigma_y_m) X(sigma_given) X(solver) X(pressure) \
  X(elements) X(rows)
RTIRE_PARAMS_LAYOUT(RTIRE_BRUSH_FIELDS)

/// The law derives nothing from its parameters: a Model holds them as they are (rtire/law.h,
/// "Prepared").
using Prepared = Params;
inline void PrepareInPlace(Prepared&) noexcept {}  // nothing to derive
inline Prepared Prepare(const Params& p) noexcept { return p; }

/// What its reader (rtire/law_load.h Load) can be asked beyond reading: nothing.
struct LoadOptions {};

Status Validate(const Params& p, LoadError& err) noexcept;
Real VerticalForce(const Params& p, Real pen_m, Real pen_rate_mps) noexcept;
/// Contact half-length a at load F_z, m.
Real HalfLength(const Params& p, Real Fz_N) noexcept;

/// Analytic single-row results, normalised: f = F/(μF_z) (ISO sign), m = M_z/(μF_z a).
struct Normalized {
  Real fx = 0;
  Real fy = 0;
  Real mz = 0;
  bool full_sliding = false;
};

/// Pure slip magnitude law for λ = θσ >= 0: f = 3λ - 3λ² + λ³, m = λ(1 - λ)³ (λ < 1),
/// else f = 1, m = 0. (Pacejka 3.11-3.12; Fiala's (1 - H³) and (1 - H)H³ with H = 1 - λ.)
Normalized PureSlip(Real lambda) noexcept;
/// Combined slip on tx = θ_x σ_x, ty = θ_y σ_y: ISO fx, fy, mz.
Normalized CombinedSlip(Real tx, Real ty) noexcept;
/// Pure spin, p = θ_y a σ_φ: |p| <= 1 full adhesion f_y = p, m = 0 (3.62); else
/// f_y = sgn p sqrt(2/(1 + |p|)), m = (3/8) sgn p (|p| - 1)/(|p| + 1) (3.69-3.70).
Normalized PureSpin(Real p) noexcept;
/// Spin and side slip, small spin |p| < 1 (3.72-3.76), s = θ_y σ_y.
Normalized SmallSpinSideSlip(Real s, Real p) noexcept;
/// Spin and side slip, any s and p: exact piecewise integration of the single-row deflection
/// (adhesion and up to two sliding zones; the large-spin case 3.77-3.87).
Normalized SingleRowLateral(Real s, Real p) noexcept;

/// Slip state the brush sees (after flooring 1 + κ_r).
struct TheoreticalSlip {
  Real sx = 0;      ///< σ_x (-), ISO sign (the sign of F_x)
  Real sy = 0;      ///< σ_y (-), ISO sign (σ_y > 0 gives F_y < 0)
  Real sphi_1pm = 0;  ///< σ_φ, 1/m
};
/// Running direction d of the brush's slips, in [-1, 1]: sign(V_x), blended to 0 below
/// |V_x| = 0.5 m/s (laws::kRollingBlend_mps) so the law is continuous through standstill.
Real RunningDirection(Real vx_mps) noexcept;
/// σ_x = κ/(1 + κ_r), σ_y = tan α/(1 + κ_r), σ_φ = d φ_t/(1 + κ_r) − (1 − ε_γ) sin γ/R_e with the
/// ISO inputs κ = −V_sx/|V_x|, α, γ, φ_t = −ψ̇/|V_x| and the running-direction slip κ_r = d κ
/// (−1 locked in either direction): slip velocity per rolling speed |V_r|, spin per signed V_r.
TheoreticalSlip Slips(const Params& p, const SlipInput& in, Real Re_m) noexcept;

/// The numerical tread-element model at load F_z, friction mu (already times mu_road), contact
/// a, b; rows and elements as given (clamped to their maxima). Fx, Fy, Mz in ISO, N and N m.
struct NumericalResult {
  Real Fx_N = 0;
  Real Fy_N = 0;
  Real Mz_Nm = 0;
  bool all_sliding = false;
};
NumericalResult Numerical(const Params& p, Real Fz_N, Real mu, Real a_m, Real b_m,
                          const TheoreticalSlip& s, std::int32_t elements,
                          std::int32_t rows) noexcept;

ForceOutput Evaluate(const Params& p, const SlipInput& in) noexcept;
/// The geometry and vertical properties the runtime needs (model.h ModelGeometry).
ModelGeometry Geometry(const Params& p) noexcept;
/// The runtime's zero-slip properties at z (model.h RuntimeProperties): the extras Evaluate
/// reports at zero slip, bit for bit, without the forces.
RuntimeProperties ZeroSlipProperties(const Params& p, const ZeroSlipPoint& z) noexcept;
/// The vertical law in the registry's form (the slips are not used).
inline Real VerticalForce(const Params& p, Real pen_m, Real pen_rate_mps, const SlipInput&) noexcept {
  return VerticalForce(p, pen_m, pen_rate_mps);
}
/// Evaluate in the registry's form: this law computes its extras either way.
inline ForceOutput Evaluate(const Params& p, const SlipInput& in, Outputs) noexcept { return Evaluate(p, in); }

/// The law's physical facts the rig checks (rtire/law.h LawTraits).
constexpr LawTraits Traits(const Params&) noexcept { return SimpleLawTraits(); }

}  // namespace rtire::brush
