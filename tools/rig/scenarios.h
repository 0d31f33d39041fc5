// The rig's scenario matrix (rig.md, seed 000) as data, and the checks each scenario makes.
//
// Every scenario runs forward (V > 0) and reverse (V < 0). The reverse run is the forward run's
// "antiphase" mirror: the same rig yaw (so the tyre's slip angle changes sign), the camber
// negated, the spin demand mirrored (omega and torque follow the running direction). For a tyre
// that is symmetric under a half turn about the vertical, that is the same physical situation
// turned round: F_x, F_y, M_x, M_y and omega change sign, F_z and the wheel height do not. The
// anti geometry (the guide) is not turned round, which is what breaks the mirror where the seed
// says it should.
#pragma once

#include <string>
#include <vector>

#include "rig/law_traits.h"
#include "rig/rig.h"

namespace rtire::rig {

/// What a check tests (each names its seed line in the docs).
enum class CheckKind {
  kFinite,               ///< every recorded number finite (always)
  kRanToEnd,             ///< no instability detected, forward and reverse
  kForwardRanToEnd,      ///< forward ran to the end (reverse may not)
  kLandingPullsBack,     ///< during the landing (wheel not yet spun up) F_x opposes the motion
  kSpinUp,               ///< the tyre's spin moment spins the wheel up in the rolling direction
  kSteadyRolling,        ///< steady state: the wheel rolls the right way; F_x and M_y resist
  kSideForceOpposesSlip, ///< F_y opposes the slip angle (and the lateral slip velocity)
  kOverturningMoment,    ///< M_x (contact) as the model defines it; hub M_x = R_l F_y + M_x
  kCamberForceSign,      ///< F_y towards the lean (sign opposite to gamma); M_x sign of gamma
  kDriveForce,           ///< steady F_x along the running direction (driving)
  kBrakeForce,           ///< steady F_x against the running direction (braking)
  kLateralFollowsCamber, ///< steady F_y opposite to gamma (camber force wins) at partial slip
  kEllipse,              ///< combined force inside the friction ellipse; truncation reached
  kMirror,               ///< reverse = mirrored forward (sign map, tolerance), compared channels
  kMirrorExempt,         ///< the channels the law exempts from the mirror (always n/a, with why)
  kReverseUnstable,      ///< reverse divergence detected and reported (never NaN); forward fine
  kAsymmetry,            ///< forward and reverse steady loads differ (anti geometry visible)
  kSteadyConverged,      ///< the last part of the run is steady (forward and reverse)
};
const char* CheckName(CheckKind k) noexcept;

struct ScenarioDef {
  std::string name;      ///< command-line name
  std::string group;     ///< seed section
  std::string title;     ///< one line: what runs
  std::string seed;      ///< what the seed says to check
  Real duration_s = 2;   ///< run length at the default speed (CLI may run longer)
  RigSetup setup{};      ///< forward inputs (speed filled in by the runner)
  std::vector<CheckKind> checks;
};

/// The matrix, in the seed's order.
const std::vector<ScenarioDef>& Scenarios();

/// Reverse inputs: the antiphase mirror of a forward setup (see the file comment).
RigSetup ReverseOf(const RigSetup& fwd);

struct CheckResult {
  CheckKind kind{};
  bool applicable = true;  ///< false: the law lacks the property (law_traits.h); pass stays false
  bool pass = false;       ///< meaningful only when applicable
  std::string detail;      ///< numbers behind the verdict, or "n/a (reason)"
};

/// "pass", "FAIL" or "n/a" for a check.
const char* VerdictName(const CheckResult& c) noexcept;

struct ScenarioResult {
  const ScenarioDef* def = nullptr;
  RunResult fwd, rev;
  std::vector<CheckResult> checks;
  bool pass = false;  ///< every applicable check passed
};

struct RunOptions {
  Real speed_mps = 10;     ///< |V|
  Dt dt{};                 ///< step
  Real duration_scale = 1; ///< multiplies every scenario's duration (>= ~0.5)
  Real mass_kg = 0;        ///< > 0 overrides the rig mass (dead load m g)
};

/// Runs one scenario forward and reverse and evaluates its checks.
ScenarioResult RunScenario(const TyreSetup& tyre, const ScenarioDef& def, const RunOptions& opt);

/// Checks across scenarios (drive/brake symmetry): appended to the summary.
std::vector<CheckResult> CrossChecks(const std::vector<ScenarioResult>& results);

/// Rig mass that gives a tyre a sensible dead load: the model's rated load when it has one.
Real DefaultMassKg(const Model& m);

}  // namespace rtire::rig
