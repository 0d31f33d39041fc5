// rtire vehicle host (docs/vehicle.md): the vehicle parameters and their TeimOrbit file.
//
// A vehicle file is a .tir-style text read by the project's own parser (rtire/tir.h) and
// ParamReader (rtire/param_reader.h), so [UNITS], comments and the key/line error reports work as
// for tyre files. Blocks and keys (SI after [UNITS]):
//   [VEHICLE]     MASS, IZZ, CG_TO_FRONT_AXLE, WHEELBASE, TRACK_FRONT, TRACK_REAR, CG_HEIGHT,
//                 WHEEL_INERTIA, ROLL_STIFFNESS_FRONT_SHARE
//   [TYRES]       FRONT, REAR: a property-file path relative to the vehicle file, or builtin:NAME,
//                 for both corners of the axle; FRONT_LEFT, FRONT_RIGHT, REAR_LEFT, REAR_RIGHT
//                 name one corner's file (replacing the axle's there; without the axle key both
//                 corners are required). Each corner mounts its tyre on its own side
//                 (corner_tyres.h).
//   [AERO]        AREA, CD, CL_FRONT, CL_REAR, AIR_DENSITY (optional block; default no aero)
//   [POWERTRAIN]  MAX_POWER, MAX_WHEEL_TORQUE, DRIVEN ('front' | 'rear' | 'all')
//   [BRAKES]      MAX_TORQUE_FRONT, MAX_TORQUE_REAR
//   [SUSPENSION]  SPRUNG_MASS, UNSPRUNG_MASS, SPRING, DAMPER (optional; the quarter car's)
// Tool-side code: reading allocates (strings, the 130 KB Document); the parameters are one
// trivially copyable value the models copy at Configure.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>

#include "vehicle/vehicle_output.h"

namespace rtire::vehicle {

enum class Driven : std::uint8_t { kFront, kRear, kAll };
const char* DrivenName(Driven d) noexcept;

struct VehicleParams {
  // [VEHICLE]
  double mass_kg = 0;              ///< total mass m, kg (> 0)
  double izz_kgm2 = 0;             ///< yaw inertia about the CG, kg m^2 (> 0)
  double cg_to_front_m = 0;        ///< a: CG to front axle, m (0 < a < L)
  double wheelbase_m = 0;          ///< L, m (> 0)
  double track_front_m = 0;        ///< front track, m (> 0)
  double track_rear_m = 0;         ///< rear track, m (> 0)
  double cg_height_m = 0;          ///< CG height above the road, m (>= 0)
  double wheel_inertia_kgm2 = 0;   ///< spin inertia of one wheel, kg m^2 (> 0)
  double roll_share_front = 0.5;   ///< front share of the roll stiffness (-), in [0, 1]
  // [AERO] (seed 004 §2.2-2.3): downforce 1/2 rho A CL V^2 on each axle (> 0 presses down) and
  // drag F_D = 1/2 rho A CD V^2 acting at the CG (so only the ground forces pitch the body)
  double aero_area_m2 = 0;         ///< frontal area A, m^2 (>= 0)
  double cd = 0;                   ///< drag coefficient C_D (-, >= 0)
  double cl_front = 0;             ///< front downforce coefficient (-; > 0 downforce)
  double cl_rear = 0;              ///< rear downforce coefficient (-; > 0 downforce)
  double air_density_kgpm3 = 1.206;  ///< rho, kg/m^3 (> 0)
  // [POWERTRAIN]
  double max_power_W = 0;          ///< power at the wheels, W (> 0)
  double max_wheel_torque_Nm = 0;  ///< total drive torque at the driven wheels, N m (> 0)
  Driven driven = Driven::kRear;
  // [BRAKES]
  double brake_front_Nm = 0;       ///< brake torque capacity of one front wheel, N m (>= 0)
  double brake_rear_Nm = 0;        ///< brake torque capacity of one rear wheel, N m (>= 0)
  // [SUSPENSION] (quarter car; has_suspension false when the block is absent)
  bool has_suspension = false;
  double sprung_mass_kg = 0;       ///< quarter-car body mass, kg (> 0)
  double unsprung_mass_kg = 0;     ///< quarter-car upright + wheel mass, kg (> 0)
  double spring_Npm = 0;           ///< suspension spring, N/m (> 0)
  double damper_Nspm = 0;          ///< suspension damper, N s/m (>= 0)

  double cg_to_rear_m() const noexcept { return wheelbase_m - cg_to_front_m; }
};
static_assert(std::is_trivially_copyable_v<VehicleParams>, "models copy the parameters");

/// A read vehicle file: the parameters and the tyre specs, resolved (a path relative to the
/// vehicle file made relative to the working directory, or builtin:NAME unchanged).
struct VehicleFile {
  std::string name;        ///< as given (path or builtin:NAME)
  VehicleParams params{};
  std::string tyre[kWheels];  ///< each corner's tyre spec for LoadTyre (kFL, kFR, kRL, kRR)
  std::string warnings;    ///< "NAME:LINE: warning: KEY: message" lines (unknown keys, ...)
};

/// Parses and validates a vehicle text. `base_dir` resolves relative tyre paths ("" = none).
/// On failure false and `error` = "NAME:LINE: error: KEY: message".
bool ReadVehicleText(const std::string& name, const std::string& text, const std::string& base_dir,
                     VehicleFile& out, std::string& error);

/// `spec` is a path or builtin:NAME (data/vehicles/NAME.tir, compiled in).
bool LoadVehicle(const std::string& spec, VehicleFile& out, std::string& error);

/// "builtin:small_car, builtin:seed004_car" for help texts.
std::string BuiltinVehicleList();

struct BuiltinVehicle {
  const char* name;  ///< file stem
  const char* text;  ///< the whole file
};
extern const BuiltinVehicle kBuiltinVehicles[];
extern const std::size_t kBuiltinVehicleCount;

}  // namespace rtire::vehicle
