// rtire rig --scenario cleat: the wheel at its static deflection rolls over builtin:cleat_10x50
// at 10, 40 and 70 km/h, point and envelope contact side by side (docs/roads.md).
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rig/cleat.h"
#include "support/rig_run.h"
#include "support/svg_check.h"

namespace rtire::test {
namespace {

std::string OutDir(const char* tyre) { return RigOutDir("cleat_", tyre); }

// One summary row: "| 10 | 39793.6 | 5338.7 | 0.0083 | 0.2917 |" (speed, point and envelope peak
// F_z, point and envelope rise).
struct Row {
  const char* kmh;
  const char* cells;
};

// GIVEN harty_car and mf61_car WHEN rtire rig --scenario cleat runs at its default speeds THEN it
// exits 0, writes a CSV per speed (both methods' F_z and F_x), an SVG with every line named and a
// summary whose every check passes: both finite, the envelope's peak F_z lower, its F_z rise
// longer, its penetration below R0/2, at the figures docs/roads.md quotes.
TEST(RigCleat, HartyAndMf61PassEveryCheckAtThreeSpeeds) {
  struct Case {
    const char* tyre;
    const char* static_deflection;
    std::vector<Row> rows;
  };
  const Case cases[] = {
      {"harty_car", "static deflection 19.05 mm at the rated load 4000.0 N",
       {{"10", "| 10 | 39793.6 | 5338.7 | 0.0083 | 0.2917 |"},
        {"40", "| 40 | 6100.0 | 5594.4 | 0.0556 | 0.2889 |"},
        {"70", "| 70 | 6100.0 | 5930.5 | 0.0583 | 0.2722 |"}}},
      {"mf61_car", "static deflection 20.55 mm at the rated load 4500.0 N",
       {{"10", "| 10 | 58115.6 | 6301.5 | 0.0083 | 0.2750 |"},
        {"40", "| 40 | 58209.6 | 6302.7 | 0.0222 | 0.2667 |"},
        {"70", "| 70 | 6853.7 | 6300.1 | 0.0583 | 0.2722 |"}}},
  };
  for (const Case& c : cases) {
    const std::string dir = OutDir(c.tyre);
    std::filesystem::remove_all(dir);
    ASSERT_EQ(Rig({"--scenario", "cleat", "--tir", std::string("builtin:") + c.tyre, "--out", dir}), 0) << c.tyre;
    const std::string summary = Slurp(dir + "/summary.md");
    EXPECT_NE(summary.find("**Result: every check passed.**"), std::string::npos) << c.tyre;
    EXPECT_EQ(summary.find("FAIL"), std::string::npos) << summary;
    EXPECT_NE(summary.find(c.static_deflection), std::string::npos) << summary;
    for (const char* check : {"- pass both finite at ", "- pass envelope peak F_z lower at ",
                              "- pass envelope F_z rise longer at ", "- pass envelope penetration below R0/2 at "})
      for (const Row& r : c.rows)
        EXPECT_NE(summary.find(std::string(check) + r.kmh + " km/h"), std::string::npos) << c.tyre << check << r.kmh;
    for (const Row& r : c.rows) {
      EXPECT_NE(summary.find(r.cells), std::string::npos) << c.tyre << " " << r.cells << "\n" << summary;
      const std::string csv = Slurp(dir + "/cleat_" + r.kmh + "kmh.csv");
      EXPECT_EQ(csv.rfind("t_s,x_m,Fz_point_N,Fx_point_N,Fz_envelope_N,Fx_envelope_N\n", 0), 0u) << r.kmh;
      EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 400) << r.kmh;
    }
    const std::string svg = Slurp(dir + "/cleat.svg");
    ASSERT_NE(svg.find("<svg"), std::string::npos);
    for (const std::string& s : SvgUnnamedLines(svg)) ADD_FAILURE() << "unnamed line " << s;
    for (const std::string& s : SvgTextsOutside(svg)) ADD_FAILURE() << "text outside " << s;
    std::filesystem::remove_all(dir);
  }
}

// GIVEN bad usage THEN exit 2: an unknown road, a speed out of range, a tyre that does not load.
TEST(RigCleat, BadInputExitsTwo) {
  const std::string dir = OutDir("bad");
  EXPECT_EQ(Rig({"--scenario", "cleat", "--road", "builtin:no_such_road", "--out", dir}), 2);
  EXPECT_EQ(Rig({"--scenario", "cleat", "--speed", "0", "--out", dir}), 2);
  EXPECT_EQ(Rig({"--scenario", "cleat", "--tir", "builtin:no_such_tyre", "--out", dir}), 2);
  EXPECT_EQ(Rig({"--scenario", "cleat", "--road", "/no/such/file.crg", "--out", dir}), 2);
  std::filesystem::remove_all(dir);
}

// GIVEN samples whose F_z exceeds a threshold on two of four intervals THEN WidthAbove sums
// those intervals' x lengths (each sample stands for the distance to the next).
TEST(RigCleat, WidthAboveSumsTheIntervalsAboveTheThreshold) {
  std::vector<rig::CleatSample> s(5);
  const double x[] = {0, 0.1, 0.3, 0.6, 1.0};
  const double fz[] = {100, 200, 250, 100, 300};
  for (int k = 0; k < 5; ++k) {
    s[static_cast<std::size_t>(k)].x_m = x[k];
    s[static_cast<std::size_t>(k)].Fz_N = fz[k];
  }
  EXPECT_DOUBLE_EQ(rig::WidthAbove(s, 150), 0.2 + 0.3);  // samples 1 and 2; the last has no next
  EXPECT_DOUBLE_EQ(rig::WidthAbove(s, 1000), 0.0);
}

}  // namespace
}  // namespace rtire::test
