// rtire: status values (configure/load) and health bits (per evaluation/step).
#pragma once

#include <cstdint>

namespace rtire {

/// Result of an operation that may fail (parse, load, configure). Never an exception.
enum class [[nodiscard]] Status : std::uint8_t {
  kOk = 0,
  kInvalidArgument,    ///< a caller-supplied argument is out of its domain
  kParseError,         ///< malformed property file text
  kMissingKey,         ///< a mandatory property-file key is absent
  kInvalidParameter,   ///< a parameter value violates the model's validity rules
  kUnsupported,        ///< a model / use mode / file format rtire does not implement
  kCapacityExceeded,   ///< a fixed-capacity store is full (never a silent drop)
  kNonFinite,          ///< a non-finite number where a finite one is required
};

/// Human-readable name of a status (static storage).
const char* ToString(Status s) noexcept;

/// Result of one runtime step (Tire::Step, Tire::StepSlip, Corner::Step).
enum class [[nodiscard]] StepStatus : std::int32_t {  // int: the C ABI returns it as is
  kAccepted = 0,      ///< the input was used: state advanced, outputs are this step's
  kRejectedHeld = 1,  ///< the input was rejected (Health::kRejected): outputs repeat the last
                      ///< accepted step's wrench, state untouched
  kUnconfigured = 2,  ///< Configure has not succeeded: zero outputs, no health bit, no state
};

/// Human-readable name of a step status (static storage).
const char* ToString(StepStatus s) noexcept;

/// Health of one evaluation or step: data, not failure. A degraded but valid evaluation returns
/// finite outputs and raises bits here.
struct Health {
  enum Bit : std::uint32_t {
    /// an input was NaN/Inf: a law replaces it by a safe value; a step rejects the sample
    /// (with kRejected)
    kNonFiniteInput = 1u << 0,
    kInputClamped = 1u << 1,        ///< an input lay outside its valid range: clamped, and used
    kAirborne = 1u << 2,            ///< no contact: all forces zero
    kLowSpeed = 1u << 3,            ///< low-speed regularisation/damping active
    kSaturated = 1u << 4,           ///< friction limit reached (ellipse/deep-slip/sliding branch)
    kFrictionFloored = 1u << 5,     ///< model friction would have gone negative; floored at zero
    kDegenerateGeometry = 1u << 6,  ///< wheel geometry degenerate (spin axis ~ road normal)
    kUnstable = 1u << 7,            ///< a host-level divergence was detected (rig, corner)
    /// the input was rejected: outputs repeat the last accepted step, state untouched (with
    /// kNonFiniteInput for a NaN/Inf input, kUnstable for a non-finite result, alone for an
    /// input beyond its absurd bound); the step returned StepStatus::kRejectedHeld
    kRejected = 1u << 8,
  };
  std::uint32_t bits = 0;
  constexpr void Raise(Bit b) noexcept { bits |= b; }
  constexpr void Merge(Health h) noexcept { bits |= h.bits; }
  constexpr bool Has(Bit b) const noexcept { return (bits & b) != 0u; }
  constexpr bool ok() const noexcept { return bits == 0u; }
};

/// Writes the names of the raised bits, '|'-separated, into buf (always NUL-terminated).
void FormatHealth(Health h, char* buf, std::uint32_t buf_size) noexcept;

}  // namespace rtire
