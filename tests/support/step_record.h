// A step's output and its diagnostics in one value, for the tests that read both.
#pragma once

#include "rtire/tire.h"

namespace rtire::test_support {

/// Passed as both out-parameters, Step(in, r, r): StepOutput and StepDiagnostics have no field
/// name in common, so r.kappa and r.contact.Fx_N both read as they are named.
struct StepRecord : StepOutput, StepDiagnostics {};

}  // namespace rtire::test_support
