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

#include "rtire/model.h"  // Traits: the law's physical facts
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
  kReverseUnstable,      ///< reverse divergence detected and reported (never NaN); forward fine
  kAsymmetry,            ///< forward and reverse steady loads differ (anti geometry visible)
  kSteadyConverged,      ///< the last part of the run is steady (forward and reverse)
  kLawSteadyState,       ///< settled, the runtime gives the law's steady state at the same slips
  kDriveBrakeSymmetry,   ///< (across scenarios) drive and brake |F_x| differ as the law's do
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

/// A check's verdict (docs/rig.md, "How a check is judged"): pass; FAIL, the runtime (or the rig)
/// disagrees with what the tyre's own law predicts; DEFECT, the law itself, as the file sets it,
/// lacks the property inside the declared ranges (named: quantity, where, by how much); finding,
/// the rig's own prediction was not borne out (reported, not a failure); n/a with the reason.
struct CheckResult {
  CheckKind kind{};
  bool applicable = true;  ///< false: the law lacks the property (the law's Traits, rtire/law.h); pass stays false
  bool pass = false;       ///< meaningful only when applicable
  bool defect = false;     ///< !pass because of the tyre's own law (else the runtime's failure)
  bool finding = false;    ///< pass, with a prediction of the rig's criterion not borne out
  std::string detail;      ///< numbers behind the verdict, or "n/a (reason)"
};

/// "pass", "finding", "FAIL", "DEFECT" or "n/a" for a check.
const char* VerdictName(const CheckResult& c) noexcept;

struct ScenarioResult {
  const ScenarioDef* def = nullptr;
  RunResult fwd, rev;
  std::vector<std::string> clipped;  ///< how the setup was clipped to the file's ranges ("camber 45 deg -> 6 deg: CAMMAX")
  bool drive_declared = true;        ///< the file declares driving slip (KPUMAX > 0)
  std::vector<CheckResult> checks;
  bool pass = false;  ///< every applicable check passed
};

struct RunOptions {
  Real speed_mps = 10;     ///< |V|
  Dt dt{};                 ///< step
  Real duration_scale = 1; ///< multiplies every scenario's duration (>= ~0.5)
  Real mass_kg = 0;        ///< > 0 overrides the rig mass (dead load m g)
};

/// Runs one scenario forward and reverse, its setup clipped to the file's declared ranges
/// (law_reference.h), and judges it (JudgeScenario).
ScenarioResult RunScenario(const TyreSetup& tyre, const ScenarioDef& def, const RunOptions& opt);

/// Evaluates res.def's checks on res.fwd and res.rev against the law `model` (fills res.checks
/// and res.pass). Separate from running so that a test can judge a run it has altered.
void JudgeScenario(const Model& model, ScenarioResult& res);

/// Checks across scenarios (drive/brake as the law has them): appended to the summary.
std::vector<CheckResult> CrossChecks(const TyreSetup& tyre, const std::vector<ScenarioResult>& results);

/// Rig mass that gives a tyre a sensible dead load: the model's rated load (FNOMIN, RATED_LOAD)
/// when it has one, inside the file's [FZMIN, FZMAX]; else 300 kg.
Real DefaultMassKg(const Model& m);

}  // namespace rtire::rig
