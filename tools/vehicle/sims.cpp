// The simulation side of `rtire drive`: the model names and MakeSim (a configured model in the
// initial state of a manoeuvre).
#include <cmath>

#include "vehicle/sims.h"

namespace rtire::vehicle {

const char* ModelTypeName(ModelType m) noexcept {
  switch (m) {
    case ModelType::kSingleTrack: return "single-track";
    case ModelType::kTwoTrack: return "two-track";
    case ModelType::kQuarterCar: return "quarter-car";
  }
  return "?";
}

const char* TyreDynamicsName(TyreDynamics d) noexcept {
  return d == TyreDynamics::kRing ? "ring" : "relaxation";
}

std::string TyreDynamicsProblem(const CornerTyres& tyres, TyreDynamics d, const std::string* tyre_names) {
  if (d != TyreDynamics::kRing) return "";
  for (int w = 0; w < kWheels; ++w) {
    const Model& m = tyres.wheel[w];
    if (ModelCarriesRingStructure(m)) continue;
    const std::string tyre = tyre_names != nullptr ? "tyre '" + tyre_names[w] + "' (wheel " : "the tyre (wheel ";
    return tyre + kWheelNames[w] + ", law " + ModelName(m.kind) +
           ") carries no [STRUCTURAL]/[INERTIA] keys for the rigid ring; a Magic Formula file has them "
           "(builtin:swift_car)";
  }
  return "";
}

std::unique_ptr<Sim> MakeSim(ModelType type, const VehicleParams& p, const CornerTyres& tyres, const DriveOptions& o,
                             std::string& error) {
  const Dt dt{static_cast<std::int64_t>(std::llround(o.dt_s * 1e9))};
  const bool ring = o.tyre_dynamics == TyreDynamics::kRing;
  if (ring && type != ModelType::kTwoTrack) {
    error = std::string(ModelTypeName(type)) +
            ": --tyre-dynamics ring: this model steps its tyres at slip level (Tire::StepSlip), where the rigid "
            "ring does not act; the two-track steps them at wheel level (--model two-track)";
    return nullptr;
  }
  if (const std::string why = TyreDynamicsProblem(tyres, o.tyre_dynamics); !why.empty()) {
    error = "--tyre-dynamics ring: " + why;
    return nullptr;
  }
  if (type == ModelType::kSingleTrack) {
    auto s = std::make_unique<SingleTrackSim>();
    SingleTrackConfig c;
    c.linear_slip = o.linear_slip;
    c.speed_mps = o.speed_mps;
    if (const Status st = s->Configure(p, tyres, c, dt); st != Status::kOk) {
      error = std::string("single-track: configure failed: ") + ToString(st);
      return nullptr;
    }
    return s;
  }
  if (type == ModelType::kTwoTrack) {
    auto s = std::make_unique<TwoTrackSim>();
    TwoTrackConfig c;
    c.speed_mps = o.manoeuvre == "reverse" ? -o.speed_mps : o.manoeuvre == "slope-hold" || o.manoeuvre == "accelerate" ? 0.0 : o.speed_mps;
    c.grade_rad = o.manoeuvre == "slope-hold" ? std::atan(0.2) : 0.0;
    c.ackermann = !o.parallel_steer;
    c.contact.method = o.contact;
    c.ring = ring ? RingMode::kOn : RingMode::kOff;
    if (const Status st = s->Configure(p, tyres, c, dt); st != Status::kOk) {
      error = std::string("two-track: configure failed: ") + ToString(st) +
              (ring ? " (the rigid ring: a structure out of its domain or a mode at or above 1/(2 dt), docs/comfort.md)"
                    : "");
      return nullptr;
    }
    return s;
  }
  if (type == ModelType::kQuarterCar) {
    auto s = std::make_unique<QuarterCarSim>();
    if (s->Configure(p, tyres.front(), dt, o.speed_mps) != Status::kOk) {
      error = "quarter-car: the vehicle needs a [SUSPENSION] block and a tyre that carries the static load";
      return nullptr;
    }
    return s;
  }
  error = std::string(ModelTypeName(type)) + ": not available";
  return nullptr;
}

}  // namespace rtire::vehicle
