// The laws' entries for an input already within the limits (private to core/src): Evaluate
// without its input check, and ZeroSlipProperties without its clean of F_z and mu_road. For a
// caller that has put every SlipInput field within InputLimits{} itself (SlipInputWithin is
// true), as the tyre runtime does once per step (tire.cpp LawInputWithinLimits), so the input
// is checked once, not again by the law. The public entries (models.h Evaluate and
// ZeroSlipProperties, each law's Evaluate) keep their checks: an input outside the limits here
// is a caller's bug (a law assumes, e.g., a finite tan(alpha)).
#pragma once

#include "rtire/models.h"

namespace rtire {

namespace harty {
/// Evaluate(p, in, outputs) for `in` within InputLimits{}: the same result, bit for bit.
ForceOutput EvaluateWithinLimits(const Params& p, const SlipInput& in, Outputs outputs) noexcept;
}  // namespace harty
namespace mf {
/// Evaluate(p, in, p.options, outputs) for `in` within InputLimits{}: the same result.
ForceOutput EvaluateWithinLimits(const Params& p, const SlipInput& in, Outputs outputs) noexcept;
}  // namespace mf
namespace linear {
ForceOutput EvaluateWithinLimits(const Params& p, const SlipInput& in, Outputs outputs) noexcept;
}  // namespace linear
namespace hsri {
ForceOutput EvaluateWithinLimits(const Params& p, const SlipInput& in, Outputs outputs) noexcept;
}  // namespace hsri
namespace fiala {
ForceOutput EvaluateWithinLimits(const Params& p, const SlipInput& in, Outputs outputs) noexcept;
}  // namespace fiala
namespace foundation {
ForceOutput EvaluateWithinLimits(const Params& p, const SlipInput& in, Outputs outputs) noexcept;
}  // namespace foundation
namespace brush {
ForceOutput EvaluateWithinLimits(const Params& p, const SlipInput& in, Outputs outputs) noexcept;
}  // namespace brush

/// The registry's Evaluate for `in` within InputLimits{} (SlipInputWithin(in, InputLimits{})):
/// the same result as Evaluate(m, in, outputs), bit for bit, without the check.
ForceOutput EvaluateWithinLimits(const Model& m, const SlipInput& in, Outputs outputs) noexcept;

/// ZeroSlipProperties(m, ...) for F_z in [0, InputLimits{}.Fz_max_N] and mu_road in
/// [0, InputLimits{}.mu_road_max]: the same result, without the clean of the two.
RuntimeProperties ZeroSlipPropertiesWithinLimits(const Model& m, const ZeroSlipPoint& z) noexcept;

}  // namespace rtire
