#include "vehicle/vehicle.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string_view>

#include "rtire/param_reader.h"
#include "rtire/tir.h"

namespace rtire::vehicle {
namespace {

namespace dim = tir::dim;
constexpr tir::Dim kArea{2, 0, 0, 0, 0, 0};
constexpr tir::Dim kDensity{-3, 0, 0, 1, 0, 0};
constexpr tir::Dim kTorque{1, 1, 0, 0, 0, 0};
constexpr tir::Dim kPower{1, 1, 0, 0, -1, 0};

// One numeric key: read (required or optional), then a domain check that names key and line.
struct Key {
  const char* block;
  const char* key;
  tir::Dim dim;
  double VehicleParams::*field;
  bool required;
  double lo;       ///< smallest valid value
  bool lo_open;    ///< true: value must be > lo, false: >= lo
  double hi;       ///< largest valid value (inclusive)
  const char* rule;  ///< the message when out of range
};

const Key kKeys[] = {
    {"VEHICLE", "MASS", dim::kMass, &VehicleParams::mass_kg, true, 0, true, 1e6, "must be > 0 kg"},
    {"VEHICLE", "IZZ", dim::kInertia, &VehicleParams::izz_kgm2, true, 0, true, 1e8, "must be > 0 kg m^2"},
    {"VEHICLE", "CG_TO_FRONT_AXLE", dim::kLength, &VehicleParams::cg_to_front_m, true, 0, true, 100,
     "must be > 0 m (and < WHEELBASE)"},
    {"VEHICLE", "WHEELBASE", dim::kLength, &VehicleParams::wheelbase_m, true, 0, true, 100, "must be > 0 m"},
    {"VEHICLE", "TRACK_FRONT", dim::kLength, &VehicleParams::track_front_m, true, 0, true, 100, "must be > 0 m"},
    {"VEHICLE", "TRACK_REAR", dim::kLength, &VehicleParams::track_rear_m, true, 0, true, 100, "must be > 0 m"},
    {"VEHICLE", "CG_HEIGHT", dim::kLength, &VehicleParams::cg_height_m, true, 0, false, 100, "must be >= 0 m"},
    {"VEHICLE", "WHEEL_INERTIA", dim::kInertia, &VehicleParams::wheel_inertia_kgm2, true, 0, true, 1e4,
     "must be > 0 kg m^2"},
    {"VEHICLE", "ROLL_STIFFNESS_FRONT_SHARE", dim::kNone, &VehicleParams::roll_share_front, true, 0, false, 1,
     "must be in [0, 1]"},
    {"AERO", "AREA", kArea, &VehicleParams::aero_area_m2, false, 0, false, 1e3, "must be >= 0 m^2"},
    {"AERO", "CD", dim::kNone, &VehicleParams::cd, false, 0, false, 10, "must be in [0, 10]"},
    {"AERO", "CL_FRONT", dim::kNone, &VehicleParams::cl_front, false, -10, false, 10, "must be in [-10, 10]"},
    {"AERO", "CL_REAR", dim::kNone, &VehicleParams::cl_rear, false, -10, false, 10, "must be in [-10, 10]"},
    {"AERO", "AIR_DENSITY", kDensity, &VehicleParams::air_density_kgpm3, false, 0, true, 100,
     "must be > 0 kg/m^3"},
    {"POWERTRAIN", "MAX_POWER", kPower, &VehicleParams::max_power_W, true, 0, true, 1e8, "must be > 0 W"},
    {"POWERTRAIN", "MAX_WHEEL_TORQUE", kTorque, &VehicleParams::max_wheel_torque_Nm, true, 0, true, 1e6,
     "must be > 0 N m"},
    {"BRAKES", "MAX_TORQUE_FRONT", kTorque, &VehicleParams::brake_front_Nm, true, 0, false, 1e6,
     "must be >= 0 N m"},
    {"BRAKES", "MAX_TORQUE_REAR", kTorque, &VehicleParams::brake_rear_Nm, true, 0, false, 1e6,
     "must be >= 0 N m"},
};

const Key kSuspensionKeys[] = {
    {"SUSPENSION", "SPRUNG_MASS", dim::kMass, &VehicleParams::sprung_mass_kg, true, 0, true, 1e6, "must be > 0 kg"},
    {"SUSPENSION", "UNSPRUNG_MASS", dim::kMass, &VehicleParams::unsprung_mass_kg, true, 0, true, 1e5,
     "must be > 0 kg"},
    {"SUSPENSION", "SPRING", dim::kForcePerLength, &VehicleParams::spring_Npm, true, 0, true, 1e9,
     "must be > 0 N/m"},
    {"SUSPENSION", "DAMPER", dim::kForceTimePerLength, &VehicleParams::damper_Nspm, true, 0, false, 1e8,
     "must be >= 0 N s/m"},
};

bool ReadKey(ParamReader& r, const Key& k, VehicleParams& p) {
  double v = p.*(k.field);
  const bool read = k.required ? r.Required(k.block, k.key, k.dim, v) : r.Optional(k.block, k.key, k.dim, v, v);
  if (!read) return false;
  const bool ok = std::isfinite(v) && (k.lo_open ? v > k.lo : v >= k.lo) && v <= k.hi;
  if (!ok) {
    r.Invalid(k.block, k.key, k.rule);
    return false;
  }
  p.*(k.field) = v;
  return true;
}

bool ReadTyreSpec(ParamReader& r, const char* key, const std::string& base_dir, std::string& out) {
  std::string_view s;
  if (!r.String("TYRES", key, s, "")) return false;
  if (s.empty()) {
    const tir::Entry* e = r.doc().Find("TYRES", key);
    r.Fail(e != nullptr ? Status::kInvalidParameter : Status::kMissingKey, e != nullptr ? e->line : 0, key,
           "a tyre property file path or builtin:NAME is required");
    return false;
  }
  out = std::string(s);
  if (out.rfind("builtin:", 0) != 0 && !base_dir.empty() && !std::filesystem::path(out).is_absolute())
    out = (std::filesystem::path(base_dir) / out).lexically_normal().string();
  return true;
}

// One axle's two corners: the axle key (FRONT, REAR) for both, a corner key (FRONT_LEFT, ...)
// for one side; without the axle key both corner keys are required.
bool ReadAxleTyres(ParamReader& r, const char* axle, const char* left_key, const char* right_key,
                   const std::string& base_dir, std::string& left, std::string& right) {
  const bool has_axle = r.doc().Find("TYRES", axle) != nullptr;
  if (has_axle && !ReadTyreSpec(r, axle, base_dir, left)) return false;
  right = left;
  if ((!has_axle || r.doc().Find("TYRES", left_key) != nullptr) && !ReadTyreSpec(r, left_key, base_dir, left))
    return false;
  return (has_axle && r.doc().Find("TYRES", right_key) == nullptr) || ReadTyreSpec(r, right_key, base_dir, right);
}

std::string FormatError(const std::string& name, const LoadError& e) {
  return name + ":" + std::to_string(e.line) + ": error: " + (e.key.empty() ? "" : std::string(e.key) + ": ") +
         e.message + " [" + ToString(e.status) + "]";
}

}  // namespace

const char* DrivenName(Driven d) noexcept {
  switch (d) {
    case Driven::kFront: return "front";
    case Driven::kRear: return "rear";
    case Driven::kAll: return "all";
  }
  return "?";
}

bool ReadVehicleText(const std::string& name, const std::string& text, const std::string& base_dir,
                     VehicleFile& out, std::string& error) {
  auto doc = std::make_unique<tir::Document>();
  const tir::ParseError pe = doc->Parse(text);
  if (pe.status != Status::kOk) {
    error = name + ":" + std::to_string(pe.line) + ":" + std::to_string(pe.column) + ": error: " + pe.message +
            (pe.key.empty() ? "" : " (" + std::string(pe.key) + ")");
    return false;
  }
  ParamReader r(*doc);
  r.MarkBlockUsed("MDI_HEADER");
  r.MarkBlockUsed("UNITS");
  VehicleParams p{};
  for (const Key& k : kKeys)
    if (!ReadKey(r, k, p)) break;
  if (r.ok() && !(p.cg_to_front_m < p.wheelbase_m))
    r.Invalid("VEHICLE", "CG_TO_FRONT_AXLE", "must be < WHEELBASE");
  if (r.ok()) {
    std::string_view driven;
    if (r.String("POWERTRAIN", "DRIVEN", driven, "")) {
      if (tir::NameEquals(driven, "front")) {
        p.driven = Driven::kFront;
      } else if (tir::NameEquals(driven, "rear")) {
        p.driven = Driven::kRear;
      } else if (tir::NameEquals(driven, "all")) {
        p.driven = Driven::kAll;
      } else if (driven.empty()) {
        r.Fail(Status::kMissingKey, 0, "DRIVEN", "'front', 'rear' or 'all' is required");
      } else {
        r.Invalid("POWERTRAIN", "DRIVEN", "must be 'front', 'rear' or 'all'");
      }
    }
  }
  if (r.ok() && doc->HasBlock("SUSPENSION")) {
    p.has_suspension = true;
    for (const Key& k : kSuspensionKeys)
      if (!ReadKey(r, k, p)) break;
  }
  std::string tyre[kWheels];
  if (r.ok())
    (void)(ReadAxleTyres(r, "FRONT", "FRONT_LEFT", "FRONT_RIGHT", base_dir, tyre[kFL], tyre[kFR]) &&
           ReadAxleTyres(r, "REAR", "REAR_LEFT", "REAR_RIGHT", base_dir, tyre[kRL], tyre[kRR]));
  if (!r.ok()) {
    error = FormatError(name, r.error());
    return false;
  }
  r.ReportUnused();
  out.name = name;
  out.params = p;
  for (int w = 0; w < kWheels; ++w) out.tyre[w] = tyre[w];
  out.warnings.clear();
  for (std::size_t i = 0; i < doc->warning_count(); ++i) {
    const tir::Warning& w = doc->warning(i);
    out.warnings += name + ":" + std::to_string(w.line) + ": warning: " + std::string(w.key) + ": " + w.message + "\n";
  }
  return true;
}

std::string BuiltinVehicleList() {
  std::string s;
  for (std::size_t i = 0; i < kBuiltinVehicleCount; ++i) {
    if (i != 0) s += ", ";
    s += std::string("builtin:") + kBuiltinVehicles[i].name;
  }
  return s;
}

bool LoadVehicle(const std::string& spec, VehicleFile& out, std::string& error) {
  const std::string prefix = "builtin:";
  if (spec.rfind(prefix, 0) == 0) {
    const std::string stem = spec.substr(prefix.size());
    for (std::size_t i = 0; i < kBuiltinVehicleCount; ++i)
      if (stem == kBuiltinVehicles[i].name) return ReadVehicleText(spec, kBuiltinVehicles[i].text, "", out, error);
    error = spec + ": error: no such built-in vehicle (have " + BuiltinVehicleList() + ")";
    return false;
  }
  std::ifstream f(spec, std::ios::binary);
  if (!f) {
    error = spec + ": error: cannot open file";
    return false;
  }
  std::ostringstream ss;
  ss << f.rdbuf();
  return ReadVehicleText(spec, ss.str(), std::filesystem::path(spec).parent_path().string(), out, error);
}

}  // namespace rtire::vehicle
