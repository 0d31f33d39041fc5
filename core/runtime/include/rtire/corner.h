// rtire: Corner, a wheel with spin inertia (and optionally a vertical DOF) around a Tire, for
// hosts without wheel dynamics of their own: the virtual test rig, a quarter car, a bicycle
// model (runtime.md §6). Same fixed step as the Tire; one trivially copyable state.
//
// Spin:      I_w domega/dt = T_drive - T_brake - T_tyre, with T_tyre the tyre's moment about the
//            spin axis -y_C at the wheel centre (≈ R_l F_x), integrated semi-implicitly
//            (linearised in omega with the Tire's dF_x/domega), so it is stable at any speed
//            at 1 kHz, including standstill where the law's slip is stiffest.
// Brake:     Coulomb friction with static hold; the rolling-resistance moment M_y of the law acts
//            as Coulomb resistance too (it opposes the spin, never drives it). A braked wheel at
//            rest stays exactly at omega = 0 while the friction capacity can hold it.
// Vertical:  optional: m z'' = F_susp + F_z,E - m g on the world z of the wheel centre
//            (semi-implicit Euler), F_susp = susp_force_N - k_s (z - z_mount) - c_s (z' - z'_mount),
//            with the mount the host's wheel-centre z and z' of CornerInput.
#pragma once

#include <cstdint>
#include <type_traits>

#include "rtire/status.h"
#include "rtire/tire.h"
#include "rtire/types.h"

namespace rtire {

struct CornerParams {
  Real spin_inertia_kgm2 = 1;     ///< wheel spin inertia I_w, kg m^2 (> 0)
  bool vertical_dof = false;      ///< integrate the wheel centre's world z
  Real mass_kg = 0;               ///< mass on the vertical DOF, kg (> 0 if vertical_dof)
  Real susp_stiffness_Npm = 0;    ///< spring from the mount to the wheel centre, N/m (>= 0)
  Real susp_damping_Nspm = 0;     ///< damper from the mount to the wheel centre, N s/m (>= 0)
  Real gravity_mps2 = Real(9.80665);  ///< g, m/s^2 (>= 0), along -z_E
};

struct CornerInput {
  /// Carrier pose and motion and the road. wheel.omega_radps is ignored (the corner's state).
  /// With vertical_dof, wheel.carrier.centre_pos_E_m.z() / centre_vel_E_mps.z() are the mount's
  /// and the corner's own z, z' replace them for the tyre.
  WheelInput wheel{};
  Real drive_torque_Nm = 0;       ///< drive torque about +y_C, N m (> 0 accelerates forward)
  Real brake_torque_Nm = 0;       ///< brake friction capacity, N m (>= 0; negative taken as 0)
  Real susp_force_N = 0;          ///< extra force on the vertical DOF along +z_E, N
};

/// All mutable corner state (including the tyre's). Trivially copyable.
struct CornerState {
  TireState tire{};
  Real omega_radps = 0;   ///< spin rate about +y_C, rad/s
  Real z_m = 0;           ///< wheel-centre world z (vertical DOF), m
  Real vz_mps = 0;        ///< wheel-centre world z velocity (vertical DOF), m/s
};
static_assert(std::is_trivially_copyable_v<CornerState>, "snapshot/replay copy the state");

struct CornerOutput {
  WheelInput tire_input{};     ///< the input the tyre was stepped with (spin and z from the corner)
  StepOutput tire{};           ///< the tyre step (evaluated with the spin rate at the step's start)
  Real omega_radps = 0;        ///< spin rate after the step, rad/s
  Real brake_torque_Nm = 0;    ///< friction torque applied (brake + rolling resistance), N m, about -sign(omega)
  bool holding = false;        ///< static hold: the wheel is held at omega = 0 this step
  Real tyre_torque_Nm = 0;     ///< tyre moment about -y_C on the wheel (≈ R_l F_x), N m
  Real z_m = 0;                ///< wheel-centre world z after the step (vertical DOF), m
  Real vz_mps = 0;             ///< wheel-centre world z velocity after the step, m/s
  Health health{};             ///< tyre bits plus the corner's kRejected/kUnstable/kNonFiniteInput
};

class Corner {
 public:
  /// Configures the inner Tire and the corner parameters; kInvalidArgument on a bad parameter.
  Status Configure(const Model& model, const TireConfig& config, const CornerParams& params,
                   Dt dt) noexcept;
  /// Tyre state reset, spin rate and (vertical DOF) height and velocity set.
  void Reset(Real omega_radps = 0, Real z_m = 0, Real vz_mps = 0) noexcept;
  /// One fixed step. RT-safe, O(1). kRejectedHeld: the input (a non-finite or absurd torque or
  /// force, or a sample the tyre rejected) or the result (a non-finite spin or height,
  /// kUnstable) was rejected; out.tire holds the tyre's held wrench, spin and height are the
  /// state's, and the state (the tyre's included) is untouched. kUnconfigured: zero outputs.
  StepStatus Step(const CornerInput& in, CornerOutput& out) noexcept;
  /// The same, into the corner's own output (read it with output()).
  StepStatus Step(const CornerInput& in) noexcept;
  /// The same on a road: the tyre steps with Tire::Step(wheel, road, ...) at the corner's wheel
  /// centre (its own z with vertical_dof); in.wheel.road is not read.
  StepStatus Step(const CornerInput& in, RoadContact& road, CornerOutput& out) noexcept;

  CornerState state() const noexcept;
  void Restore(const CornerState& s) noexcept;
  const Tire& tire() const noexcept { return tire_; }
  const CornerParams& params() const noexcept { return params_; }
  const CornerOutput& output() const noexcept { return out_; }

 private:
  // Step on the tyre's own road (road == nullptr: in.wheel.road or the built-in road) or on `road`.
  StepStatus Advance(const CornerInput& in, RoadContact* road, CornerOutput& out) noexcept;
  Tire tire_{};
  CornerParams params_{};
  Real dt_s_ = 0;
  Real omega_radps_ = 0;
  Real z_m_ = 0;
  Real vz_mps_ = 0;
  bool configured_ = false;
  CornerOutput out_{};
};

}  // namespace rtire
