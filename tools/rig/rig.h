// rtire virtual tyre test rig (../shared/specs/rig.md, seed 000: the Harty verification plan).
//
// Mechanics: a carriage moves along world x at constant speed V (V > 0 forward, V < 0 reverse)
// over a flat road. The wheel hangs from the carriage on a guide (vertical DOF) carrying a rig
// mass m with its dead load m g; the guide may be inclined by an "anti" angle theta in the
// vertical plane of the wheel heading, so that a longitudinal tyre force changes the vertical
// load. The rig yaws (slip angle) and rolls (camber) the wheel carrier; the wheel spins free,
// at a prescribed overspeed, stationary, or under a drive/brake torque (rtire::Corner).
// Fixed step, deterministic; Step() does not allocate (RunScenario stores the history).
//
// Frames: E world (x along the track, z up); C the wheel carrier, R_EC = Rz(psi) Rx(gamma):
// yaw psi about z_E (> 0 nose left), roll gamma about x_C (> 0 top to the right, ISO
// inclination). Tyre outputs are ISO-W at the contact point (tire.h).
// Slip angle: the tyre sees tan(alpha) = V_y/|V_x| = -sign(V) tan(psi): forward alpha = -psi.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rtire/corner.h"
#include "rtire/model.h"
#include "rtire/status.h"
#include "rtire/tire.h"
#include "rtire/types.h"

namespace rtire::rig {

/// A value held at v0 until t0, linear to v1 at t1, then held (a constant when t1 <= t0 and
/// v0 == v1). Slow ramps are the rig's sweeps.
struct Ramp {
  Real v0 = 0;     ///< value before t0_s
  Real v1 = 0;     ///< value after t1_s
  Real t0_s = 0;   ///< ramp start, s
  Real t1_s = 0;   ///< ramp end, s (<= t0_s: a step at t0_s)
  Real At(Real t_s) const noexcept;
};
constexpr Ramp Const(Real v) noexcept { return Ramp{v, v, 0, 0}; }

enum class SpinMode : std::uint8_t {
  kFree = 0,      ///< wheel inertia, no torque (Corner)
  kOverspeed,     ///< omega = (1 + s) V_x / R_e, s = overspeed (1 = 100 %, -1 = stationary)
  kStationary,    ///< omega = 0: a locked wheel
  kTorque,        ///< drive torque (> 0 drives in the running direction) through the Corner
};
const char* SpinModeName(SpinMode m) noexcept;

/// Rig hardware and a run's inputs (one direction).
struct RigSetup {
  Real speed_mps = 10;          ///< carriage speed V along x_E, m/s (< 0 reverse)
  Real mass_kg = 100;           ///< rig mass on the guide; its weight m g is the dead load, kg
  Real gravity_mps2 = Real(9.80665);
  Real damping_zeta = Real(0.3);  ///< guide damper as a fraction of critical against the tyre's K_z (-)
  Real anti_rad = 0;            ///< guide inclination from vertical, rad; > 0: the wheel moves back
                                ///< (along -x_C) as it rises (positive anti in forward running)
  Real drop_m = 0;              ///< initial gap tyre-road (> 0: a landing), m; 0: start at static load
  Real spin_inertia_kgm2 = Real(0.6);  ///< wheel spin inertia, kg m^2
  Ramp slip_angle_rad{};        ///< commanded slip angle seen by the tyre, rad (yaw psi = -sign(V) alpha)
  Ramp camber_rad{};            ///< rig roll = inclination gamma, rad (> 0 top to the right)
  SpinMode spin = SpinMode::kFree;
  Ramp overspeed{};             ///< s for kOverspeed (-)
  Ramp torque_Nm{};             ///< for kTorque: drive (> 0 along the running direction), N m
  bool start_rolling = true;    ///< kFree / kTorque start at omega = V/R_e (else omega0_radps)
  Real omega0_radps = 0;        ///< initial spin for kFree / kTorque when !start_rolling, rad/s
  Real unstable_load_factor = 6;   ///< F_z above this times the dead load: unstable
  Real unstable_travel_m = Real(0.25);  ///< guide travel from the static point beyond this: unstable
};

/// One recorded step (all SI, ISO-W tyre outputs).
struct Sample {
  Real t_s = 0;
  Real speed_mps = 0;       ///< carriage speed
  Real vx_mps = 0;          ///< contact-point longitudinal speed the law was given, m/s
  Real yaw_rad = 0;         ///< rig yaw psi
  Real camber_rad = 0;      ///< rig roll gamma
  Real overspeed = 0;       ///< commanded s (kOverspeed), else 0
  Real torque_Nm = 0;       ///< commanded drive torque about +y_C (kTorque), else 0
  Real kappa = 0;           ///< kinematic slip given to the law
  Real alpha_rad = 0;       ///< kinematic slip angle given to the law
  Real gamma_rad = 0;       ///< inclination seen by the tyre
  Real kappa_t = 0;         ///< transient slip given to the law (ISO, as kappa) (-)
  Real alpha_t_rad = 0;     ///< transient slip angle given to the law, rad
  Real phit_1pm = 0;        ///< turn slip given to the law, 1/m
  Real pen_rate_mps = 0;    ///< penetration rate given to the law, m/s (> 0 compressing)
  Real Fx_N = 0, Fy_N = 0, Fz_N = 0, Mx_Nm = 0, My_Nm = 0, Mz_Nm = 0;  ///< contact, ISO-W
  Real Mx_centre_Nm = 0;    ///< moment about x_C at the wheel centre (overturning, hub), N m
  Real spin_torque_Nm = 0;  ///< tyre moment on the wheel about +y_C (without rolling resistance), N m
  Real omega_radps = 0;     ///< spin rate after the step (+y_C), rad/s
  Real Re_m = 0;            ///< effective rolling radius, m
  Real Rl_m = 0;            ///< loaded radius |P - centre|, m
  Real z_m = 0;             ///< wheel-centre height, m
  Real travel_m = 0;        ///< guide position from the start, m (> 0 up)
  Real mu_x = 0, mu_y = 0;  ///< friction in use (ellipse axes / F_z), (-)
  std::uint32_t health = 0; ///< Health bits (tyre, corner and rig)
};

enum class RunStatus : std::uint8_t {
  kOk = 0,          ///< ran to the end
  kUnstable,        ///< divergence detected (load or travel runaway): stopped, Health::kUnstable
  kConfigError,     ///< the tyre or corner rejected the configuration
};
const char* RunStatusName(RunStatus s) noexcept;

struct RunResult {
  RunStatus status = RunStatus::kOk;
  std::string message;          ///< why it stopped (kUnstable, kConfigError)
  Real t_stop_s = 0;            ///< time of the last step
  Real dead_load_N = 0;         ///< m g
  std::vector<Sample> samples;  ///< one per step (up to the stop)
};

/// Contact shape and runtime options for the tyre.
struct TyreSetup {
  Model model{};
  TireConfig config{};
};

/// The rig: one wheel, one direction. Configure, then Step until done.
class Rig {
 public:
  Status Configure(const TyreSetup& tyre, const RigSetup& setup, Dt dt) noexcept;
  /// One fixed step; fills `out`. Returns false once instability has been detected (the state
  /// is then frozen and `out` repeats the last finite sample with Health::kUnstable).
  bool Step(Sample& out) noexcept;
  Real time_s() const noexcept;
  Real dead_load_N() const noexcept { return setup_.mass_kg * setup_.gravity_mps2; }

 private:
  Corner corner_{};
  RigSetup setup_{};
  Dt dt_{};
  Real dt_s_ = 0;
  Real c_guide_Nspm_ = 0;
  Real camber_lever_m_ = 0;  // centre to the crown centre (disc: to the contact), m
  Real crown_radius_m_ = 0;  // toroidal crown radius (disc: 0), m
  Real gamma0_rad_ = 0;      // camber at the start (the mount height reference)
  Real s0_m_ = 0;            // guide position of the mount reference (start)
  Real s_static_m_ = 0;      // guide position at the static load (for the travel limit)
  Real s_m_ = 0, sdot_mps_ = 0;
  Real Re_prev_m_ = 0;
  std::int64_t tick_ = 0;
  bool unstable_ = false;
  Sample last_{};
};

/// Runs a setup for duration_s (stops early on instability).
RunResult Run(const TyreSetup& tyre, const RigSetup& setup, Dt dt, Real duration_s);

/// The time history as CSV: a header line, then one row per step with every number exact
/// (shortest text that reads back to the same double) and the health names ('ok' if none).
std::string ToCsv(const RunResult& r);

}  // namespace rtire::rig
