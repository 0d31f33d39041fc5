// The rig on property files no one here wrote (../shared/data/tir: MFeval's examples, Project
// Chrono's PAC2002 and MF_05 files) and on tyres made wrong on purpose: every check is judged by
// the tyre's own law, the scenarios stay in the file's declared ranges, a runtime fault is a FAIL,
// a file's own fault a named DEFECT (docs/rig.md, "How a check is judged").
#include <algorithm>
#include <utility>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rig/law_reference.h"
#include "rig/scenarios.h"
#include "support/csv.h"
#include "support/shared_data.h"
#include "support/tyres.h"

namespace rtire::test {
namespace {

struct Verdicts {
  int passed = 0, failed = 0, defects = 0, na = 0, findings = 0;
  std::set<std::string> defect_checks;  // "scenario: check"
  std::vector<std::string> failures;    // "scenario: check: detail"
};

void Tally(const std::string& scenario, const rig::CheckResult& c, Verdicts& v) {
  const std::string name = scenario + ": " + rig::CheckName(c.kind);
  if (!c.applicable) {
    ++v.na;
  } else if (c.pass) {
    ++v.passed;
    v.findings += c.finding ? 1 : 0;
  } else if (c.defect) {
    ++v.defects;
    v.defect_checks.insert(name);
  } else {
    ++v.failed;
    v.failures.push_back(name + ": " + c.detail);
  }
}

Verdicts RunMatrix(const rig::TyreSetup& tyre) {
  Verdicts v;
  std::vector<rig::ScenarioResult> results;
  for (const rig::ScenarioDef& d : rig::Scenarios()) {
    results.push_back(rig::RunScenario(tyre, d, {}));
    for (const rig::CheckResult& c : results.back().checks) Tally(d.name, c, v);
  }
  for (const rig::CheckResult& c : rig::CrossChecks(tyre, results)) Tally("across", c, v);
  return v;
}

// The named defects of the public files (docs/rig.md, "Public property files"): where the file's
// own law lacks a property inside its declared ranges.
const std::set<std::string> kSvykCamber = {"drive_camber: camber force towards the lean",
                                           "drive_camber_partial: lateral force sign at partial slip"};
const std::set<std::string> kFedaCamber = {"camber_sweep: camber force towards the lean",
                                           "drive_camber: camber force towards the lean",
                                           "drive_camber_partial: lateral force sign at partial slip",
                                           "brake_camber: camber force towards the lean",
                                           "brake_camber_partial: lateral force sign at partial slip"};
struct Expected {
  const char* file;
  int passed, na;
  std::set<std::string> defects;
};
const Expected kPublicFiles[] = {
    {"mfeval/FSAE_Defaults.tir", 89, 0, {}},
    {"mfeval/MagicFormula52_Parameters.tir", 87, 0, kSvykCamber},
    {"mfeval/MagicFormula61_Parameters.tir", 87, 0, kSvykCamber},
    {"mfeval/MagicFormula62_Parameters.tir", 87, 0, kSvykCamber},
    {"mfeval/PacejkaBook_Defaults.tir", 89, 0, {}},
    {"chrono/335_65R22_5_G275MSA_40psi.tir", 77, 7, kFedaCamber},
    {"chrono/335_65R22_5_G275MSA_60psi.tir", 77, 7, kFedaCamber},
    {"chrono/335_65R22_5_G275MSA_70psi.tir", 77, 7, kFedaCamber},
    {"chrono/335_65R22_5_G275MSA_95psi.tir", 77, 7, kFedaCamber},
    {"chrono/CityBus_Pac02Tire.tir", 87, 0, kSvykCamber},
    {"chrono/Generic_Pac02Tire.tir", 87, 0, kSvykCamber},
    {"chrono/HMMWV_Pac02Tire.tir", 87, 0, kSvykCamber},
    {"chrono/HMMWV_pacejka.tir", 88, 0, {"drive_camber: camber force towards the lean"}},
    {"chrono/Polaris_Pac02Tire.tir", 89, 0, {}},
    {"chrono/UAZBUS_Pac02Tire.tir", 89, 0, {}},
    {"chrono/audi_Pac02Tire.tir", 89, 0, {}},
    {"chrono/mf_185_80R14.tir", 89, 0, {}},
    {"chrono/pactest.tir", 88, 0, {"drive_camber: camber force towards the lean"}},
    {"chrono/suv_Pac02Tire.tir", 89, 0, {}},
};

TEST(RigPublicFiles, EveryFileGetsItsVerdictsFromItsOwnLaw) {
  RTIRE_REQUIRE_SHARED_DATA();
  // GIVEN every public sample property file (the listing is complete: a new file needs a row)
  std::size_t listed = 0;
  for (const char* dir : {"tir/mfeval", "tir/chrono"})
    for (const std::string& path : TirFiles(SharedData(dir)))
      if (path.find("Model_Unstable") == std::string::npos) ++listed;
  EXPECT_EQ(listed, std::size(kPublicFiles));
  int checks = 0;
  for (const Expected& e : kPublicFiles) {
    const auto t = LoadTyreFile(SharedData(std::string("tir/") + e.file));
    ASSERT_EQ(t->status, Status::kOk) << e.file << ": " << t->load.message;
    rig::TyreSetup tyre;
    tyre.model = t->model;
    // WHEN the whole matrix runs forward and reverse
    const Verdicts v = RunMatrix(tyre);
    std::printf("%-40s %d passed, %d n/a, %d failed, %d defects, %d findings\n", e.file, v.passed, v.na, v.failed,
                v.defects, v.findings);
    // THEN the runtime never disagrees with the file's own law,
    for (const std::string& f : v.failures) ADD_FAILURE() << e.file << ": " << f;
    // the file's own defects are exactly the named ones, and the tallies are docs/rig.md's,
    EXPECT_EQ(v.defect_checks, e.defects) << e.file;
    EXPECT_EQ(v.passed, e.passed) << e.file;
    EXPECT_EQ(v.na, e.na) << e.file;
    // and no more than a quarter of the checks are n/a
    const int total = v.passed + v.failed + v.defects + v.na;
    EXPECT_LE(4 * v.na, total) << e.file;
    checks += total;
  }
  ReportReference("rig", "public property files: checks judged", std::size(kPublicFiles),
                  static_cast<std::size_t>(checks), 0, "-");
}

TEST(RigPublicFiles, AFileThatCannotBeUsedIsRejectedWithTheKeyAndLine) {
  RTIRE_REQUIRE_SHARED_DATA();
  // GIVEN MFeval's deliberately bad file WHEN it is loaded THEN it is rejected, naming the key
  const auto t = LoadTyreFile(SharedData("tir/mfeval/Model_Unstable.tir"));
  EXPECT_NE(t->status, Status::kOk);
  EXPECT_EQ(std::string(t->load.key), "VERTICAL_STIFFNESS");
  EXPECT_GT(t->load.line, 0);
}

TEST(RigPublicFiles, ScenariosAreClippedToTheDeclaredRangesAndSaySo) {
  RTIRE_REQUIRE_SHARED_DATA();
  // GIVEN MFeval's MF 6.1 file (CAMMAX 0.105 rad) and a FEDA file (KPUMAX = 0: no driving slip)
  const auto mf = LoadTyreFile(SharedData("tir/mfeval/MagicFormula61_Parameters.tir"));
  const auto feda = LoadTyreFile(SharedData("tir/chrono/335_65R22_5_G275MSA_40psi.tir"));
  ASSERT_EQ(mf->status, Status::kOk);
  ASSERT_EQ(feda->status, Status::kOk);
  const rig::DeclaredRanges r = rig::RangesOf(mf->model);
  ASSERT_TRUE(r.declared);
  EXPECT_EQ(r.gamma_max_rad, mf->model.mf.CAMMAX);
  rig::TyreSetup tyre;
  tyre.model = mf->model;
  for (const rig::ScenarioDef& d : rig::Scenarios()) {
    if (d.name != "camber_sweep") continue;
    // WHEN the 45 degree camber sweep runs THEN it stops at CAMMAX and says so
    const rig::ScenarioResult res = rig::RunScenario(tyre, d, {});
    ASSERT_EQ(res.clipped.size(), 1u);
    EXPECT_EQ(res.clipped[0], "camber 45 deg -> 6.02 deg: CAMMAX");
    double worst = 0;
    for (const rig::Sample& s : res.fwd.samples) worst = std::max(worst, std::abs(static_cast<double>(s.camber_rad)));
    EXPECT_LE(worst, mf->model.mf.CAMMAX);
    // AND the dead load is the file's FNOMIN
    EXPECT_NEAR(res.fwd.dead_load_N, mf->model.mf.FNOMIN, 1e-9 * mf->model.mf.FNOMIN);
  }
  // AND a file without driving slip keeps the drive checks n/a with the reason, and its locked
  // wheel becomes KPUMIN
  tyre.model = feda->model;
  for (const rig::ScenarioDef& d : rig::Scenarios()) {
    if (d.name != "drive_overspeed" && d.name != "brake_stationary") continue;
    const rig::ScenarioResult res = rig::RunScenario(tyre, d, {});
    ASSERT_FALSE(res.clipped.empty()) << d.name;
    if (d.name == "drive_overspeed") {
      EXPECT_EQ(res.clipped[0], "slip 1 -> 0: KPUMAX");
      const auto drive = std::find_if(res.checks.begin(), res.checks.end(),
                                      [](const rig::CheckResult& c) { return c.kind == rig::CheckKind::kDriveForce; });
      ASSERT_NE(drive, res.checks.end());
      EXPECT_FALSE(drive->applicable);
      EXPECT_NE(drive->detail.find("KPUMAX"), std::string::npos) << drive->detail;
    } else {
      EXPECT_EQ(res.clipped[0], "locked wheel (slip -1) -> slip -0.8: KPUMIN");
      EXPECT_TRUE(res.pass);
    }
  }
}

// ---- Tyres and runtimes made wrong on purpose: each is caught by the check meant for it.

std::string ShippedText(const std::string& name) { return ReadText(std::string(RTIRE_SOURCE_DIR) + "/data/tyres/" + name); }

std::string WithValue(std::string text, const std::string& key, const std::string& value) {
  const std::size_t at = text.find("\n" + key + " ");
  EXPECT_NE(at, std::string::npos) << key;
  const std::size_t eq = text.find('=', at), end = text.find_first_of("$\n", eq);
  return text.substr(0, eq + 1) + " " + value + " " + text.substr(end);
}

const rig::ScenarioDef& Scenario(const std::string& name) {
  for (const rig::ScenarioDef& d : rig::Scenarios())
    if (d.name == name) return d;
  ADD_FAILURE() << name;
  return rig::Scenarios().front();
}

const rig::CheckResult& Check(const rig::ScenarioResult& r, rig::CheckKind k) {
  for (const rig::CheckResult& c : r.checks)
    if (c.kind == k) return c;
  ADD_FAILURE() << "no check " << rig::CheckName(k);
  return r.checks.front();
}

TEST(RigInjected, AFlippedCamberStiffnessIsTheTyresCamberDefect) {
  // GIVEN mf61_car with its camber stiffness and camber side force flipped in sign (PKY6, PKY7,
  // PVY3, PVY4; Harty rejects a negative CGAMMA at load)
  std::string text = ShippedText("mf61_car.tir");
  for (const auto& [key, value] : {std::pair<const char*, const char*>{"PKY6", "0.9"}, {"PKY7", "0.3"},
                                   {"PVY3", "0.6"}, {"PVY4", "0.2"}})
    text = WithValue(text, key, value);
  const auto t = LoadTyreText(text);
  ASSERT_EQ(t->status, Status::kOk) << t->load.message;
  rig::TyreSetup tyre;
  tyre.model = t->model;
  // WHEN the camber sweep runs THEN the camber check fails as the tyre's DEFECT, naming F_y
  const rig::ScenarioResult r = rig::RunScenario(tyre, Scenario("camber_sweep"), {});
  const rig::CheckResult& c = Check(r, rig::CheckKind::kCamberForceSign);
  EXPECT_TRUE(c.applicable);
  EXPECT_FALSE(c.pass);
  EXPECT_TRUE(c.defect) << c.detail;
  EXPECT_STREQ(rig::VerdictName(c), "DEFECT");
  EXPECT_NE(c.detail.find("law F_y"), std::string::npos) << c.detail;
  EXPECT_FALSE(r.pass);
  // AND the file as shipped passes the same check
  const auto shipped = LoadTyreText(ShippedText("mf61_car.tir"));
  tyre.model = shipped->model;
  EXPECT_TRUE(Check(rig::RunScenario(tyre, Scenario("camber_sweep"), {}), rig::CheckKind::kCamberForceSign).pass);
}

TEST(RigInjected, ANegativeRelaxationLengthIsRejectedAtLoadWithItsKey) {
  // GIVEN linear_car with a negative relaxation length WHEN loaded THEN rejected, with the key
  // and line: the rig never runs it
  const auto lin = LoadTyreText(WithValue(ShippedText("linear_car.tir"), "RELAX_LENGTH_X", "-0.25"));
  EXPECT_EQ(lin->status, Status::kInvalidParameter);
  EXPECT_EQ(std::string(lin->load.key), "RELAX_LENGTH_X");
  EXPECT_GT(lin->load.line, 0);
  // AND Harty's reader takes ABS() of RELAXATION_LENGTH as the original does, and says so
  const auto h = LoadTyreText(WithValue(ShippedText("harty_car.tir"), "RELAXATION_LENGTH", "-400"));
  ASSERT_EQ(h->status, Status::kOk);
  EXPECT_EQ(h->model.harty.sigma_m, Real(0.4));
  bool warned = false;
  for (std::size_t i = 0; i < h->doc->warning_count(); ++i)
    warned = warned || h->doc->warning(i).key == "RELAXATION_LENGTH";
  EXPECT_TRUE(warned);
  // AND a Harty parameter set built in code with a negative one is rejected by Validate
  harty::Params p = h->model.harty;
  p.sigma_m = Real(-0.4);
  LoadError err;
  EXPECT_EQ(harty::Validate(p, err), Status::kInvalidParameter);
  EXPECT_EQ(std::string(err.key), "RELAXATION_LENGTH");
}

rig::TyreSetup HartyCar() {
  const auto t = LoadTyreText(ShippedText("harty_car.tir"));
  EXPECT_EQ(t->status, Status::kOk);
  rig::TyreSetup tyre;
  tyre.model = t->model;
  return tyre;
}

TEST(RigInjected, AReverseRunningSignErrorIsTheRuntimesFailure) {
  // GIVEN a slip sweep on harty_car that passes
  const rig::TyreSetup tyre = HartyCar();
  rig::ScenarioResult r = rig::RunScenario(tyre, Scenario("slip_sweep"), {});
  ASSERT_TRUE(r.pass);
  // WHEN the runtime's reverse F_y has its sign flipped (a reverse-running sign error)
  for (rig::Sample& s : r.rev.samples) s.Fy_N = -s.Fy_N;
  rig::JudgeScenario(tyre.model, r);
  // THEN the mirror and the side-force checks fail as the runtime's failures, not the tyre's
  for (const rig::CheckKind k : {rig::CheckKind::kMirror, rig::CheckKind::kSideForceOpposesSlip}) {
    const rig::CheckResult& c = Check(r, k);
    EXPECT_FALSE(c.pass) << rig::CheckName(k);
    EXPECT_FALSE(c.defect) << rig::CheckName(k) << ": " << c.detail;
    EXPECT_STREQ(rig::VerdictName(c), "FAIL");
  }
  EXPECT_FALSE(r.pass);
}

TEST(RigInjected, AReverseSlipAngleErrorBreaksTheMirrorOfTheInputs) {
  // GIVEN a camber + slip run that passes WHEN the reverse run's slip angle given to the law
  // keeps the forward sign THEN the mirror fails on the inputs
  const rig::TyreSetup tyre = HartyCar();
  rig::ScenarioResult r = rig::RunScenario(tyre, Scenario("camber_slip"), {});
  ASSERT_TRUE(r.pass);
  for (rig::Sample& s : r.rev.samples) s.alpha_rad = -s.alpha_rad;
  rig::JudgeScenario(tyre.model, r);
  const rig::CheckResult& c = Check(r, rig::CheckKind::kMirror);
  EXPECT_FALSE(c.pass);
  EXPECT_NE(c.detail.find("(alpha)"), std::string::npos) << c.detail;
}

TEST(RigInjected, ARuntimeThatAddsToTheLawFailsTheSteadyStateCheck) {
  // GIVEN a locked-wheel run that passes WHEN the runtime's F_x carries 1 % of the load more
  // than the law THEN "steady state as the law predicts" fails (a runtime failure)
  const rig::TyreSetup tyre = HartyCar();
  rig::ScenarioResult r = rig::RunScenario(tyre, Scenario("brake_stationary"), {});
  ASSERT_TRUE(r.pass);
  for (rig::Sample& s : r.fwd.samples) s.Fx_N += Real(0.01) * r.fwd.dead_load_N;
  rig::JudgeScenario(tyre.model, r);
  const rig::CheckResult& c = Check(r, rig::CheckKind::kLawSteadyState);
  EXPECT_FALSE(c.pass);
  EXPECT_FALSE(c.defect);
}

}  // namespace
}  // namespace rtire::test
