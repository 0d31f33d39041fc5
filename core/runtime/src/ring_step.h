// The rigid ring's step (ring.cpp), private to the runtime: Tire::Step calls it after the rim's
// contact kinematics when the ring is active (docs/comfort.md "Equations", "Integrator").
#pragma once

#include "rtire/law.h"
#include "rtire/model.h"
#include "rtire/ring.h"
#include "rtire/types.h"

namespace rtire::detail {

/// What the ring step reads of the rim and the runtime, one step.
struct RingRim {
  Real rho_m = 0;            ///< rim penetration R0 - R_l, m (> 0 in contact)
  Real rho_dot_mps = 0;      ///< its rate, m/s (> 0 compressing)
  Vec3 lever_W_m = Vec3::Zero();  ///< contact point P minus the rim centre, in W, m
  Real gamma_rad = 0;        ///< inclination, rad
  Real vx_mps = 0;           ///< rim contact-point velocity along x_W, m/s
  Real vy_mps = 0;           ///< along y_W, m/s
  Real yaw_rate_radps = 0;   ///< carrier angular velocity about the road normal, rad/s
  Real omega_radps = 0;      ///< rim spin rate, rad/s
  Real p_pa = 0;             ///< pressure, Pa (<= 0: nominal)
  Real mu_road = 1;          ///< road friction scale
  /// The rim's velocity change since the last step: its centre's, in W (m/s), and its spin's
  /// (rad/s). The belt keeps its absolute velocity across it: its rates relative to the rim
  /// change by minus these at the step's start (the rim's acceleration loads the belt).
  Vec3 dv_W_mps = Vec3::Zero();
  Real domega_radps = 0;
};

struct RingSettings {
  Real dt_s = 0;
  Real v_low_mps = 1;        ///< low-speed threshold, m/s
  Real v_eps_mps = Real(1e-3);  ///< slip denominator floor, m/s
  Real Fz_max_N = 0;         ///< the laws' load bound, N
  bool continuous_touchdown = true;
  /// Also the rim moment's derivative with respect to the rim's spin rate (RingResult::dM_rim_domega_W)
  bool spin_linearisation = false;
  /// The relaxation runtime's low-speed damping on the rim's slip velocity (TireConfig's fields):
  /// zeta times critical against F_z/g on the tyre's total stiffness K/sigma, or fixed when > 0
  Real lowspeed_zeta = 1;
  Real lowspeed_damping_Nspm = 0;  ///< N s/m
  Real gravity_mps2 = Real(9.80665);  ///< m/s^2
};

/// One step's result. `next` is the state after the step; the patch wrench is the law's at the
/// state the step started from (with this step's rim input) plus the rim's low-speed damper's
/// force (below V_low); the rim wrench is the sidewalls' at `next` and that damper's, at the rim
/// centre, in W.
struct RingResult {
  RingState next{};
  ForceOutput patch{};       ///< the law's wrench at the patch, W (F_z the residual spring's)
  LawInput slips{};          ///< the slips given to the law (tangents of the angles)
  Vec3 F_rim_W_N = Vec3::Zero();   ///< force of the tyre on the rim, W, N
  Vec3 M_rim_W_Nm = Vec3::Zero();  ///< moment of the tyre on the rim about its centre, W, N m
  Real Re_m = 0;             ///< effective rolling radius, m
  /// d(M_rim_W_Nm)/d(omega) of this step at its state (RingSettings::spin_linearisation), N m s/rad:
  /// the step's own linear map (the law's wrench held), the patch's wind-up limit not applied
  Vec3 dM_rim_domega_W = Vec3::Zero();
  Real low_speed_weight = 0;
  bool in_contact = false;   ///< the residual vertical spring carries load
  bool limited = false;      ///< a patch deflection was held at its wind-up limit
  bool clamped = false;      ///< the load or the formed slips were clamped to the law's bounds
};

void RingStep(const RingPrepared& p, const Model& m, const RingSettings& s, const RingRim& rim,
              const RingState& st, Outputs outputs, RingResult& out) noexcept;

}  // namespace rtire::detail
