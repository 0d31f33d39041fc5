#include "rtire/status.h"

#include <cstddef>

namespace rtire {

const char* ToString(Status s) noexcept {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kInvalidArgument: return "invalid argument";
    case Status::kParseError: return "parse error";
    case Status::kMissingKey: return "missing key";
    case Status::kInvalidParameter: return "invalid parameter";
    case Status::kUnsupported: return "unsupported";
    case Status::kCapacityExceeded: return "capacity exceeded";
    case Status::kNonFinite: return "non-finite value";
  }
  return "unknown status";
}

const char* ToString(StepStatus s) noexcept {
  switch (s) {
    case StepStatus::kAccepted: return "accepted";
    case StepStatus::kRejectedHeld: return "rejected (held)";
    case StepStatus::kUnconfigured: return "not configured";
  }
  return "unknown step status";
}

void FormatHealth(Health h, char* buf, std::uint32_t buf_size) noexcept {
  if (buf == nullptr || buf_size == 0u) return;
  struct Name {
    Health::Bit bit;
    const char* text;
  };
  static constexpr Name kNames[] = {
      {Health::kNonFiniteInput, "nonfinite_input"}, {Health::kInputClamped, "input_clamped"},
      {Health::kAirborne, "airborne"},              {Health::kLowSpeed, "low_speed"},
      {Health::kSaturated, "saturated"},            {Health::kFrictionFloored, "friction_floored"},
      {Health::kDegenerateGeometry, "degenerate_geometry"}, {Health::kUnstable, "unstable"},
      {Health::kRejected, "rejected"},
  };
  std::uint32_t n = 0;
  for (const Name& name : kNames) {
    if (!h.Has(name.bit)) continue;
    if (n != 0u && n + 1u < buf_size) buf[n++] = '|';
    for (const char* c = name.text; *c != '\0' && n + 1u < buf_size; ++c) buf[n++] = *c;
  }
  buf[n] = '\0';
}

}  // namespace rtire
