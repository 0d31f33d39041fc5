// Generated roads (rtire road make, builtin:NAME) and the road commands' files.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "roads/road_make.h"
#include "rtire/crg_file.h"
#include "rtire/road_cmd.h"
#include "rtire/roads/grid.h"

namespace rtire {
namespace {

std::uint64_t Fnv1a64(const std::vector<double>& v) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const double d : v) {
    unsigned char b[8];
    std::memcpy(b, &d, 8);
    for (const unsigned char c : b) h = (h ^ c) * 0x100000001b3ull;
  }
  return h;
}

int RunRoadCmd(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return tools::RunRoad(static_cast<int>(argv.size()), argv.data());
}

// GIVEN the built-in roads WHEN generated THEN each has the obstacle it names, and the random
// ones have the same bits on every platform (the hash is the gcc x86-64 build's).
TEST(RoadMake, BuiltinsHaveTheirObstacles) {
  crg::CrgData d;
  ASSERT_TRUE(tools::BuiltinRoad("cleat_10x50", d));
  crg::CrgRoad road;
  crg::CrgError err;
  ASSERT_TRUE(road.Build(d, {}, err));
  EXPECT_DOUBLE_EQ(roads::EvaluateGrid(road.grid(), 5.025, 0).z_m, 0.01);
  EXPECT_DOUBLE_EQ(roads::EvaluateGrid(road.grid(), 4.9, 0).z_m, 0.0);
  EXPECT_DOUBLE_EQ(roads::EvaluateGrid(road.grid(), 5.2, 0).z_m, 0.0);
  ASSERT_TRUE(tools::BuiltinRoad("step_20", d));
  ASSERT_TRUE(road.Build(d, {}, err));
  EXPECT_DOUBLE_EQ(roads::EvaluateGrid(road.grid(), 6, 1).z_m, 0.02);
  ASSERT_TRUE(tools::BuiltinRoad("pothole_50", d));
  ASSERT_TRUE(road.Build(d, {}, err));
  EXPECT_DOUBLE_EQ(roads::EvaluateGrid(road.grid(), 5.25, 0).z_m, -0.05);
  EXPECT_DOUBLE_EQ(roads::EvaluateGrid(road.grid(), 5.25, 1.2).z_m, 0.0);
  ASSERT_TRUE(tools::BuiltinRoad("kerb_100", d));
  ASSERT_TRUE(road.Build(d, {}, err));
  EXPECT_DOUBLE_EQ(roads::EvaluateGrid(road.grid(), 5.5, 0).z_m, 0.1);
  ASSERT_TRUE(tools::BuiltinRoad("pave", d));
  EXPECT_EQ(Fnv1a64(d.z_m), 0xbb6239e7e1be2af8ull) << std::hex << Fnv1a64(d.z_m);
  ASSERT_TRUE(tools::BuiltinRoad("iso8608_C", d));
  EXPECT_EQ(Fnv1a64(d.z_m), 0xfc35dbadcffdc5f5ull) << std::hex << Fnv1a64(d.z_m);
  EXPECT_FALSE(tools::BuiltinRoad("nope", d));
}

// GIVEN the ISO 8608 class C road WHEN its centre profile's periodogram is averaged in octave
// bands over 0.06 .. 3 cycles/m THEN the fitted G_d(n0) lies within the class (128e-6 .. 512e-6
// m^3) and every band within a factor 2 of the class mean's law.
TEST(RoadMake, Iso8608ClassCHasItsPsd) {
  crg::CrgData d;
  ASSERT_TRUE(tools::BuiltinRoad("iso8608_C", d));
  const std::size_t N = static_cast<std::size_t>(d.n_u) - 1;  // drop the last row: N samples over 200 m
  const double dx = d.u_inc.value;
  std::vector<double> z(N);
  const std::size_t mid = static_cast<std::size_t>(d.n_v / 2);
  for (std::size_t i = 0; i < N; ++i) z[i] = d.z_m[i * static_cast<std::size_t>(d.n_v) + mid];
  const double pi = 3.14159265358979323846, n0 = 0.1, gd0 = tools::Iso8608Gd0('C');
  double log_sum = 0;
  int bands = 0;
  for (double lo = 0.06; lo * 2 <= 3.0 + 1e-9; lo *= 2) {
    double sum = 0, law = 0;
    int count = 0;
    for (std::size_t k = 1; k < N / 2; ++k) {
      const double n = static_cast<double>(k) / (static_cast<double>(N) * dx);
      if (n < lo || n >= 2 * lo) continue;
      double re = 0, im = 0;
      for (std::size_t j = 0; j < N; ++j) {
        const double ph = 2 * pi * static_cast<double>(j * k % N) / static_cast<double>(N);
        re += z[j] * std::cos(ph);
        im -= z[j] * std::sin(ph);
      }
      sum += 2 * (re * re + im * im) * dx / static_cast<double>(N);
      law += gd0 * (n0 / n) * (n0 / n);
      ++count;
    }
    ASSERT_GT(count, 0);
    const double ratio = sum / law;
    EXPECT_GT(ratio, 0.5) << "band from " << lo;
    EXPECT_LT(ratio, 2.0) << "band from " << lo;
    log_sum += std::log(ratio);
    ++bands;
  }
  const double fitted = gd0 * std::exp(log_sum / bands);
  EXPECT_GT(fitted, 128e-6);
  EXPECT_LT(fitted, 512e-6);
  std::printf("[iso8608] class C: fitted G_d(n0) = %.4g m^3 over %d octave bands\n", fitted, bands);
}

// rtire road make writes a file rtire road check accepts; rtire road eval writes one row per
// input row, columns x_m,y_m,z_m,u_m,v_m, each number the shortest text that reads back exactly.
TEST(RoadCommands, MakeCheckEval) {
  const std::string dir = ::testing::TempDir();
  const std::string crg = dir + "/rtire_test_step.crg", pts = dir + "/rtire_test_pts.csv",
                    out = dir + "/rtire_test_out.csv";
  ASSERT_EQ(RunRoadCmd({"make", "step", "--height", "0.03", "--position", "2", "--length", "4", "--du", "0.5",
                 "--width", "2", "--dv", "1", "--format", "ldfi", "-o", crg}), 0);
  ASSERT_EQ(RunRoadCmd({"check", crg}), 0);
  {
    std::ofstream p(pts);
    p << "x_m,y_m\n1.75,0.25\n2.25,-0.5\n9,0\n";
  }
  ASSERT_EQ(RunRoadCmd({"eval", crg, "--points", pts, "--out", out}), 0);
  std::ifstream in(out);
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(),
            "x_m,y_m,z_m,u_m,v_m\n"
            "1.75,0.25,0.015,1.75,0.25\n"
            "2.25,-0.5,0.03,2.25,-0.5\n"
            "9,0,0.03,9,0\n");
  EXPECT_EQ(RunRoadCmd({"make", "cleat", "--shape", "oval", "-o", crg}), 2);
  EXPECT_EQ(RunRoadCmd({"check", dir + "/does_not_exist.crg"}), 1);
}

// rtire road envelope --svg writes the CSV and a figure of the road under the wheel centre
// against the cams' effective height; an SVG it cannot write is exit 2.
TEST(RoadCommands, EnvelopeWritesItsPlot) {
  const std::string dir = ::testing::TempDir();
  const std::string crg = dir + "/rtire_test_env_step.crg", csv = dir + "/rtire_test_env.csv",
                    svg = dir + "/rtire_test_env.svg";
  ASSERT_EQ(RunRoadCmd({"make", "step", "--height", "0.02", "--position", "2", "--length", "4", "--du", "0.01",
                 "--width", "1", "--dv", "0.1", "-o", crg}), 0);
  ASSERT_EQ(RunRoadCmd({"envelope", "--road", crg, "--cam-a", "0.3", "--cam-b", "0.3", "--cam-c", "2",
                 "--cam-spacing", "0.1", "--cam-rows", "3", "--cam-width", "0.2", "--y", "0", "--x-from", "1.8",
                 "--x-to", "2.2", "--dx", "0.01", "--out", csv, "--svg", svg}), 0);
  std::ifstream c(csv);
  std::string line, last;
  int rows = -1;  // the header
  while (std::getline(c, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, 41);
  EXPECT_EQ(last.rfind("2.2,0.02,0,", 0), 0u) << last;  // past the step: 20 mm, flat
  std::ifstream f(svg);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  EXPECT_NE(text.find("road under the wheel centre"), std::string::npos);
  EXPECT_NE(text.find("cams' effective height"), std::string::npos);
  EXPECT_EQ(RunRoadCmd({"envelope", "--road", crg, "--cam-a", "0.3", "--cam-b", "0.3", "--cam-c", "2",
                 "--cam-spacing", "0.1", "--cam-rows", "3", "--cam-width", "0.2", "--y", "0", "--x-from", "1.8",
                 "--x-to", "2.2", "--dx", "0.01", "--out", csv, "--svg", dir + "/no_such_dir/x.svg"}), 2);
}

}  // namespace
}  // namespace rtire
