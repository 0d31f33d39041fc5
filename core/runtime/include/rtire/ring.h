// rtire: the rigid-ring belt (MF-Swift class) between the rim and the contact patch
// (docs/comfort.md, ../shared/specs/comfort.md). Pure: no heap, no I/O, rmath only.
//
// The belt is a rigid ring with six degrees of freedom relative to the rim, expressed in the
// contact frame W of the rim's contact point (x_W forward, y_W left, z_W up along the road
// normal): translations x, y, z of the ring centre, rotations phi (about x_W, camber), theta
// (about y_W, wind-up: > 0 in the sense of forward rolling) and psi (about z_W, yaw). Sidewall
// springs and dampers join it to the rim, one per degree of freedom. Between the ring and the
// road: residual springs in series (so that the series stiffnesses are the tyre's totals) and a
// massless contact patch with its own first-order states u, v, beta (the residual deflections),
// on which the law's steady state acts: F_x = F(kappa_t = u/sigma_rx), F_y = F(tan alpha_t =
// v/sigma_ry), with sigma_r = K/c_r, so that K kappa_t = c_r u in the linear range.
//
// Units: SI; angles rad; every state is relative to the rim.
#pragma once

#include <cstdint>
#include <type_traits>

#include "rtire/model.h"
#include "rtire/status.h"
#include "rtire/types.h"

namespace rtire {

/// How a Tire chooses its dynamics (TireConfig::ring).
enum class RingMode : std::uint8_t {
  kAsModel = 0,  ///< the rigid ring when the model asks for it (MF: USE_MODE tens digit 3), else relaxation
  kOff = 1,      ///< relaxation (contact deflections) whatever the model says
  kOn = 2,       ///< the rigid ring for any law (parameters: RingStructureOf the model, or TireConfig::ring_structure)
};

/// The ring's parameters as the property file gives them, SI (docs/comfort.md "Parameters").
/// The defaults are MFeval's placeholders.
struct RingStructure {
  Real belt_mass_kg = Real(7);         ///< BELT_MASS m_b, kg (> 0)
  Real belt_Ixx_kgm2 = Real(0.34);     ///< BELT_IXX, kg m^2 (> 0): yaw and camber of the ring
  Real belt_Iyy_kgm2 = Real(0.6);      ///< BELT_IYY, kg m^2 (> 0): wind-up of the ring
  Real freq_long_Hz = Real(80);        ///< FREQ_LONG: fore-aft and vertical free-ring mode, Hz (> 0)
  Real freq_lat_Hz = Real(40);         ///< FREQ_LAT: lateral free-ring mode, Hz (> 0)
  Real freq_yaw_Hz = Real(50);         ///< FREQ_YAW: yaw and camber free-ring mode, Hz (> 0)
  Real freq_windup_Hz = Real(70);      ///< FREQ_WINDUP: wind-up free-ring mode, Hz (> 0)
  Real damp_long = Real(0.04);         ///< DAMP_LONG: damping ratio of x and z, in [0, 1]
  Real damp_lat = Real(0.04);          ///< DAMP_LAT: damping ratio of y, in [0, 1]
  Real damp_yaw = Real(0.04);          ///< DAMP_YAW: damping ratio of psi and phi, in [0, 1]
  Real damp_windup = Real(0.04);       ///< DAMP_WINDUP: damping ratio of theta, in [0, 1]
  Real damp_residual_s = Real(0.002);  ///< DAMP_RESIDUAL: residual vertical damping / c_rz, s (>= 0)
  Real damp_vlow_s = Real(0.001);      ///< DAMP_VLOW: the patch's low-speed damping / c_r, s (>= 0)
  /// Total stiffnesses the series sidewall + residual springs give (> 0). Longitudinal and lateral
  /// <= 0: the law's K/sigma at its rated load (Configure); vertical: always the law's.
  Real long_stiffness_Npm = 0;         ///< LONGITUDINAL_STIFFNESS, N/m
  Real lat_stiffness_Npm = 0;          ///< LATERAL_STIFFNESS, N/m
  Real yaw_stiffness_Nmprad = Real(5000);  ///< YAW_STIFFNESS, N m/rad (> 0)
};

/// What PrepareRing derives (fixed at Configure; not state).
struct RingPrepared {
  bool active = false;    ///< the Tire steps the ring
  Real m_kg = 0;          ///< belt mass
  Real Ixx_kgm2 = 0;      ///< belt diametral inertia (phi, psi)
  Real Iyy_kgm2 = 0;      ///< belt polar inertia (theta)
  // Sidewall stiffnesses (N/m, N m/rad) and dampings (N s/m, N m s/rad): c = I (2 pi f)^2,
  // k = 2 zeta sqrt(c I).
  Real c_bx = 0, c_by = 0, c_bz = 0, c_bphi = 0, c_btheta = 0, c_bpsi = 0;
  Real k_bx = 0, k_by = 0, k_bz = 0, k_bphi = 0, k_btheta = 0, k_bpsi = 0;
  // Residual stiffnesses 1/c_r = 1/C_total - 1/c_b (N/m, N m/rad).
  Real c_rx = 0, c_ry = 0, c_rz = 0, c_rpsi = 0;
  Real k_rz_Nspm = 0;     ///< residual vertical damping DAMP_RESIDUAL c_rz, N s/m
  Real kv_low_x_Nspm = 0; ///< the patch's low-speed damping DAMP_VLOW c_rx, N s/m
  Real kv_low_y_Nspm = 0; ///< the same laterally, DAMP_VLOW c_ry, N s/m
  /// The residual lateral spring holds the belt's camber compliance in series, so the contact
  /// point's lateral stiffness is the total; false: the belt alone is softer than that, and
  /// 1/c_ry = 1/C_y - 1/c_by (the spec's mapping) is used.
  bool lateral_total_met = false;
  Real Cz_Npm = 0;        ///< the law's vertical stiffness at its rated load, N/m
  /// c_rz / Cz: the residual spring's force is the law's at s_z times the residual deflection,
  /// so that its tangent at the rated load is c_rz (docs/comfort.md "Vertical").
  Real s_z = 1;
  /// The sidewall side's compliance in series with the residual springs, m/N: 1/c_bx, and
  /// laterally 1/c_by (+ lever^2/c_bphi where lateral_total_met). The step completes the law's
  /// totals at its load and pressure with them (docs/comfort.md "Parameters").
  Real inv_side_x = 0, inv_side_y = 0;
};

/// The ring's mutable state, relative to the rim (part of TireState: snapshot and replay keep it).
struct RingState {
  Real x_m = 0, vx_mps = 0;            ///< fore-aft displacement and rate, along x_W
  Real theta_rad = 0, wtheta_radps = 0;  ///< wind-up rotation about y_W and its rate
  Real u_m = 0;                        ///< patch longitudinal residual deflection (kappa_t = u/sigma_rx)
  Real z_m = 0, vz_mps = 0;            ///< vertical displacement (> 0 up) and rate, along z_W
  Real y_m = 0, vy_mps = 0;            ///< lateral displacement and rate, along y_W
  Real phi_rad = 0, wphi_radps = 0;    ///< camber rotation about x_W and its rate
  Real psi_rad = 0, wpsi_radps = 0;    ///< yaw rotation about z_W and its rate
  Real v_m = 0;                        ///< patch lateral residual deflection (tan alpha_t = v/sigma_ry)
  // The rim's motion at the last step: the belt keeps its absolute velocity across the rim's
  // velocity change from one step to the next (docs/comfort.md "The rim's motion").
  Real rim_vx_E_mps = 0, rim_vy_E_mps = 0, rim_vz_E_mps = 0;  ///< rim centre velocity, E, m/s
  Real rim_omega_radps = 0;            ///< rim spin rate, rad/s (> 0 forward rolling)
  Real rim_known = 0;                  ///< 1 once a step has recorded the rim's motion (0 after Reset)
  /// The patch's yaw relative to the belt about z_W, rad (> 0 counter-clockwise seen from above):
  /// the residual yaw spring's deflection, c_rpsi beta -> M_z at steady state (docs/comfort.md "Yaw").
  Real beta_rad = 0;
};
static_assert(std::is_trivially_copyable_v<RingState>, "snapshot/replay copy the state");

/// The sidewall stiffnesses and the residual springs from the structure and the totals
/// (vertical Cz from the law, longitudinal/lateral from `s` or, where <= 0 there, Cx/Cy given):
/// 1/c_r = 1/C - 1/c_b, laterally 1/c_ry = 1/C_y - 1/c_by - lever^2/c_bphi (the belt's camber
/// under F_y at the lever `lever_m`, the loaded radius at the rated load, m, is in series) where
/// that is > 0, else 1/C_y - 1/c_by (RingPrepared::lateral_total_met).
/// kInvalidParameter when a value is out of domain (masses, frequencies, totals, lever <= 0,
/// damping outside [0, 1]) or a sidewall is not stiffer than its total (the residual spring would
/// be negative); kInvalidArgument when a loaded mode is not below the Nyquist frequency 1/(2 dt).
Status PrepareRing(const RingStructure& s, Real Cz_Npm, Real Cx_Npm, Real Cy_Npm, Real lever_m, Real dt_s,
                   RingPrepared& out) noexcept;

/// The ring's free (rim fixed, in the air) frequencies, Hz: FREQ_* as mapped (for tests, tools).
/// The loaded standstill closed forms of the spec: f_z = sqrt((c_bz + c_rz)/m)/(2 pi) and the
/// two eigenfrequencies of K = [[c_bx + c_rx, c_rx r], [c_rx r, c_btheta + c_rx r^2]],
/// M = diag(m, I_yy), at the lever r (the loaded radius), Hz (f_low <= f_high).
struct RingLoadedModes {
  Real vertical_Hz = 0;
  Real fore_aft_low_Hz = 0;
  Real fore_aft_high_Hz = 0;
};
RingLoadedModes LoadedStandstillModes(const RingPrepared& p, Real r_m) noexcept;

/// The ring's structure of a model: an MF model's [STRUCTURAL] and [INERTIA] keys (mf.h), for
/// every other law `given`.
RingStructure RingStructureOf(const Model& m, const RingStructure& given) noexcept;
/// True when the model's file carries the ring's structure (an MF model: its [STRUCTURAL] and
/// [INERTIA] keys, MFeval's placeholders where absent); false when RingStructureOf gives `given`.
bool ModelCarriesRingStructure(const Model& m) noexcept;

/// True when the model asks for the ring: an MF file whose USE_MODE tens digit is 3.
bool ModelAsksForRing(const Model& m) noexcept;

}  // namespace rtire
