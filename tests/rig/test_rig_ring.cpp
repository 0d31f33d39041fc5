// rtire rig --scenario ring-modes | cleat-drum | brake-judder on builtin:swift_car (issue 29,
// docs/comfort.md): every check passes, the CSVs carry the named columns, the SVGs name every
// line, and the figures docs/comfort.md quotes.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/rig_run.h"
#include "support/svg_check.h"

namespace rtire::test {
namespace {

std::string OutDir(const char* scenario) { return RigOutDir("", scenario); }

void ExpectNamedSvg(const std::string& path) {
  const std::string svg = Slurp(path);
  ASSERT_NE(svg.find("<svg"), std::string::npos) << path;
  for (const std::string& s : SvgUnnamedLines(svg)) ADD_FAILURE() << path << ": unnamed line " << s;
  for (const std::string& s : SvgTextsOutside(svg)) ADD_FAILURE() << path << ": text outside " << s;
}

// Runs the scenario on swift_car; returns summary.md after checking the exit status and result.
std::string RunScenario(const char* scenario, const std::string& dir) {
  std::filesystem::remove_all(dir);
  EXPECT_EQ(Rig({"--tir", "builtin:swift_car", "--scenario", scenario, "--out", dir}), 0) << scenario;
  const std::string summary = Slurp(dir + "/summary.md");
  EXPECT_NE(summary.find("**Result: every check passed.**"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("FAIL"), std::string::npos) << summary;
  ExpectNamedSvg(dir + "/" + scenario + ".svg");
  return summary;
}

TEST(RigRing, RingModesOnSwiftCarPassEveryCheckAtTheClosedForms) {
  const std::string dir = OutDir("ring-modes");
  const std::string summary = RunScenario("ring-modes", dir);
  // the spectral peaks beside the spec's closed forms (dt 0.5 ms, 1 s records, 0.25 Hz grid)
  for (const char* row : {"| standstill | fz_N | 85.59 | 84.50 |", "| standstill | fx_N | 71.13 | 70.75 |",
                          "| standstill | fx_N | 94.21 | 92.25 |"})
    EXPECT_NE(summary.find(row), std::string::npos) << row << "\n" << summary;
  for (const char* name : {"standstill", "rolling"}) {
    const std::string csv = Slurp(dir + "/ring-modes_" + name + ".csv");
    EXPECT_EQ(csv.rfind("t_s,fx_N,fy_N,fz_N,mx_Nm,my_Nm,mz_Nm\n", 0), 0u) << name;
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2001) << name;
  }
  std::filesystem::remove_all(dir);
}

TEST(RigRing, CleatDrumOnSwiftCarOrdersThePeaksAtThreeSpeeds) {
  const std::string dir = OutDir("cleat-drum");
  const std::string summary = RunScenario("cleat-drum", dir);
  for (const char* v : {"2", "10", "20"}) {
    EXPECT_NE(summary.find(std::string("- pass ring + envelope peak F_z below point + relaxation at ") + v + " m/s"),
              std::string::npos)
        << v;
    const std::string csv = Slurp(dir + "/cleat-drum_" + v + "mps.csv");
    EXPECT_EQ(csv.rfind("t_s,x_m,fz_point_relaxation_N,fx_point_relaxation_N,fz_envelope_relaxation_N,"
                        "fx_envelope_relaxation_N,fz_point_ring_N,fx_point_ring_N,fz_envelope_ring_N,"
                        "fx_envelope_ring_N\n",
                        0),
              0u)
        << v;
  }
  // the peaks docs/comfort.md quotes
  for (const char* row : {"| 10 | point + relaxation | 26432.0 |", "| 10 | envelope + ring | 6999.2 |",
                          "| 20 | envelope + ring | 7985.4 |", "| 2 | envelope + ring | 6315.5 |"})
    EXPECT_NE(summary.find(row), std::string::npos) << row << "\n" << summary;
  std::filesystem::remove_all(dir);
}

// The rim's spin integrated with IYY - BELT_IYY loads the belt: the F_x transfer peaks at the
// coupled rim/belt/tread mode of the linear model (docs/comfort.md), and at 5 Hz it is the
// relaxation tyre's (the same wheel inertia, IYY).
TEST(RigRing, BrakeJudderOnSwiftCarPeaksAtTheCoupledModeAndAgreesWithTheRelaxationTyreAt5Hz) {
  const std::string dir = OutDir("brake-judder");
  const std::string summary = RunScenario("brake-judder", dir);
  for (const char* check :
       {"- pass below the belt's modes (5 Hz) the ring's transfer is the relaxation tyre's within 5 %: 3.467 vs 3.449",
        "- pass the ring's transfer peaks within 3 % of the rim + belt + tread model's peak: 31.21 Hz vs 31.39 Hz",
        "0.200 kg m^2 (IYY - BELT_IYY) on the ring, 0.750 kg m^2 (IYY)"})
    EXPECT_NE(summary.find(check), std::string::npos) << check << "\n" << summary;
  const std::string csv = Slurp(dir + "/brake-judder.csv");
  EXPECT_EQ(csv.rfind("f_Hz,ring_N_per_Nm,relaxation_N_per_Nm,ring_model_N_per_Nm\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 24);
  std::filesystem::remove_all(dir);
}

TEST(RigRing, BadInputExitsTwo) {
  const std::string dir = OutDir("ring-bad");
  EXPECT_EQ(Rig({"--scenario", "ring-modes", "--tir", "builtin:no_such_tyre", "--out", dir}), 2);
  EXPECT_EQ(Rig({"--scenario", "cleat-drum", "--road", "builtin:no_such_road", "--out", dir}), 2);
  EXPECT_EQ(Rig({"--scenario", "ring-modes", "--dt", "0.01", "--out", dir}), 2);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rtire::test
