// rtire drive: the manoeuvres of docs/vehicle.md on the vehicle models, their time histories and
// their checks. Tool-side: the runner allocates (the history); the models' Step does not.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rtire/model.h"
#include "rtire/roads/contact.h"
#include "rtire/roads/grid.h"
#include "rtire/types.h"
#include "vehicle/corner_tyres.h"
#include "vehicle/vehicle.h"
#include "vehicle/vehicle_output.h"

namespace rtire::vehicle {

enum class ModelType : std::uint8_t { kSingleTrack, kTwoTrack, kQuarterCar };
const char* ModelTypeName(ModelType m) noexcept;

/// The tyres' dynamics (`rtire drive --tyre-dynamics`, docs/vehicle.md): the relaxation runtime
/// (every tyre's TireConfig::ring = kOff, whatever its file says) or the rigid-ring belt
/// (RingMode::kOn, docs/comfort.md) on every wheel. The ring acts at wheel level: the two-track
/// only (its Corners step their tyres with Tire::Step); the single-track and the quarter car step
/// theirs at slip level and refuse it.
enum class TyreDynamics : std::uint8_t { kRelaxation, kRing };
const char* TyreDynamicsName(TyreDynamics d) noexcept;
/// "" when every corner's tyre can run on `d`; else why not, naming the first wheel that cannot
/// (a law whose file carries no [STRUCTURAL]/[INERTIA] keys: RingStructure's placeholders are
/// not taken unasked).
/// `tyre_names` (the vehicle file's specs, wheel order), when given, names the tyre too.
std::string TyreDynamicsProblem(const CornerTyres& tyres, TyreDynamics d, const std::string* tyre_names = nullptr);

/// The driver's (and the road's) inputs of one step: what a replay log records.
struct DriverInput {
  double steer_rad = 0;         ///< road-wheel steer angle, rad (> 0 to the left)
  double ax_mps2 = 0;           ///< single-track: prescribed dv_x/dt, m/s^2
  double drive_torque_Nm = 0;   ///< two-track: total drive torque at the driven wheels, N m
  double brake_front_Nm = 0;    ///< two-track: brake torque capacity per front wheel, N m (>= 0)
  double brake_rear_Nm = 0;     ///< two-track: brake torque capacity per rear wheel, N m (>= 0)
  double road_z_m = 0;          ///< quarter car: road height under the tyre, m
  double road_vz_mps = 0;       ///< quarter car: its rate, m/s
};

/// Body pose and velocities (earth position and heading, body-frame velocities).
struct Pose {
  double x_m = 0, y_m = 0, z_m = 0;  ///< CG position, earth frame, m (z: quarter-car body)
  double yaw_rad = 0;
  double vx_mps = 0, vy_mps = 0;    ///< body-frame CG velocity, m/s
  double yaw_rate_radps = 0;
  double z_upright_m = 0;           ///< quarter car: upright displacement from static, m
};

/// A vehicle model behind one interface for the runner, the replay log and the real-time loop.
class Sim {
 public:
  virtual ~Sim() = default;
  /// One fixed step. Does not allocate.
  virtual const VehicleOutput& Step(const DriverInput& in) noexcept = 0;
  virtual Pose pose() const noexcept = 0;
  virtual double time_s() const noexcept = 0;
  /// The whole state as bytes (one trivially copyable value), for the replay check.
  virtual std::string StateBytes() const = 0;
};

struct DriveOptions {
  ModelType model = ModelType::kSingleTrack;
  std::string manoeuvre = "step-steer";
  double speed_mps = -1;     ///< < 0: the manoeuvre's default
  double steer_rad = -1;     ///< < 0: the manoeuvre's default (an amplitude)
  double step_time_s = -1;   ///< < 0: the manoeuvre's default
  double duration_s = -1;    ///< < 0: the manoeuvre's default
  double dt_s = -1;          ///< < 0: 0.001 s, ride 0.0001 s
  bool linear_slip = false;
  bool parallel_steer = false;  ///< two-track: parallel instead of Ackermann steering
  bool realtime = false;     ///< pace each step at the wall clock (absolute deadlines)
  /// ride-road, drive-road: the road (prepared; the caller owns it and its storage); nullptr: none.
  const roads::GridRoad* road = nullptr;
  double road_y_m = 0;       ///< ride-road, drive-road: the wheel's (car's) lateral offset v from the reference line, m (> 0 left)
  /// drive-road: the tyres' contact with the road (the two-track's TireConfig::contact)
  roads::ContactMethod contact = roads::ContactMethod::kPoint;
  /// the tyres' dynamics: relaxation, or the rigid ring (two-track only)
  TyreDynamics tyre_dynamics = TyreDynamics::kRelaxation;
};

/// One step of the history (the CSV row).
struct Row {
  double t_s = 0;
  Pose pose{};
  VehicleOutput out{};
  DriverInput in{};
};

struct Check {
  std::string name;
  bool pass = false;
  std::string detail;  ///< value against the limit
};

/// Per-step compute time (the model's Step alone) and, with --realtime, the pacing.
struct Timing {
  double p50_us = 0, p999_us = 0, max_us = 0;
  std::int64_t overruns = 0;        ///< steps whose end passed their deadline (realtime)
  std::string rt_setup;             ///< what the system allowed (SCHED_FIFO, mlockall)
};

struct DriveResult {
  std::vector<Row> rows;
  std::vector<Check> checks;
  std::vector<std::string> notes;   ///< key numbers for the summary
  std::string title;                ///< one-line description of the manoeuvre
  Timing timing{};
  bool record_states = false;       ///< set before the run: keep the state after every step
  std::vector<std::string> states;  ///< Sim::StateBytes() after each step (record_states)
  bool all_pass() const;
  // Bode data (ride): frequency, simulated and analytic gain and phase of body and upright.
  struct Bode {
    double f_Hz, body_gain, body_gain_ref, body_phase_deg, body_phase_ref_deg, upright_gain, upright_gain_ref,
        upright_phase_deg, upright_phase_ref_deg;
  };
  std::vector<Bode> bode;
};

/// Names of the manoeuvres, and each one's default model.
std::vector<std::string> ManoeuvreNames();
bool DefaultModel(const std::string& manoeuvre, ModelType& out);

/// Fills the options left < 0 with the manoeuvre's defaults; false with `error` if the name is unknown.
bool ResolveDefaults(DriveOptions& o, std::string& error);

/// A configured model for the vehicle and its corners' tyres (each mounted on its side; the
/// quarter car takes the front-left's), in the initial state of the (resolved) options'
/// manoeuvre; nullptr with `error`.
std::unique_ptr<Sim> MakeSim(ModelType type, const VehicleParams& p, const CornerTyres& tyres, const DriveOptions& o,
                             std::string& error);
/// One file per axle, on both sides: MakeSim(type, p, MountCorners(front, rear), o, error).
inline std::unique_ptr<Sim> MakeSim(ModelType type, const VehicleParams& p, const Model& front, const Model& rear,
                                    const DriveOptions& o, std::string& error) {
  return MakeSim(type, p, MountCorners(front, rear), o, error);
}

/// The tyre's driving-slip peak at load Fz (steady state through the runtime, forward at 20 m/s):
/// the slip of the largest F_x over kappa in [0.005, 0.6] and that F_x / F_z.
void PeakSlip(const Model& tyre, double Fz_N, double& kappa_peak, double& mu_peak);

/// The tyre's peak driving friction mu(F_z) (PeakSlip) at 16 loads, linear in between.
class MuTable {
 public:
  static MuTable Of(const Model& tyre, double Fz_lo_N, double Fz_hi_N);
  double At(double Fz_N) const;

 private:
  static constexpr int kPoints = 16;
  double Fz_N_[kPoints]{}, mu_[kPoints]{};
};

/// Seed 004 §2's hand calculation of a straight-line run from V_from to V_target: at each speed the
/// tractive force is the smallest of the grip limit (each driven wheel at mu(F_z) F_z, the axle
/// loads static + aero downforce q CL + the weight transfer W_t = h F / L of the tractive force,
/// q = rho A V^2 / 2), MAX_POWER / V and MAX_WHEEL_TORQUE / R; the resistances are the drag q CD
/// and the rolling resistance f_rr times the non-driven axle's load; the non-driven wheels' spin
/// inertia adds 2 I_w / R^2 per axle to the mass; t = integral dV / a.
/// Returns the time, s (< 0 if the car cannot reach V_target).
double HandCalcAccelerate(const VehicleParams& p, const MuTable& mu_front, const MuTable& mu_rear, double f_rr,
                          double R_m, double V_from_mps, double V_target_mps);

/// Runs a manoeuvre; false with `error` on bad options (unknown name, model that cannot run it).
/// The hand calculations and the traction control use the left tyres (CornerTyres::front(),
/// rear()); a note in `out` says how each corner's tyre is mounted.
bool RunManoeuvre(const VehicleParams& p, const CornerTyres& tyres, const DriveOptions& o, DriveResult& out,
                  std::string& error);
/// One file per axle, on both sides: RunManoeuvre(p, MountCorners(front, rear), o, out, error).
inline bool RunManoeuvre(const VehicleParams& p, const Model& front, const Model& rear, const DriveOptions& o,
                         DriveResult& out, std::string& error) {
  return RunManoeuvre(p, MountCorners(front, rear), o, out, error);
}

}  // namespace rtire::vehicle
