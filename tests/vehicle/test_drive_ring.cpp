// rtire drive --tyre-dynamics ring (docs/vehicle.md, docs/comfort.md): the small car on swift_car
// tyres, its two-track model's tyres on the rigid ring, against the same run on the relaxation:
// a ride over a cleat (the wheel load's peak rises) and a step steer (the steady state agrees);
// the replay log carries the dynamics and the tyres; a tyre without a ring structure and a slip-level model are
// refused with a message naming them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rtire/drive_cmd.h"

namespace rtire::vehicle {
namespace {

namespace fs = std::filesystem;

int Drive(std::vector<std::string> args) {
  args.insert(args.begin(), "drive");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return tools::RunDrive(static_cast<int>(argv.size()), argv.data());
}

std::string Slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// The column `name` of a drive CSV, every row.
std::vector<double> Column(const std::string& csv, const std::string& name) {
  std::istringstream lines(csv);
  std::string line;
  std::getline(lines, line);
  std::size_t index = 0;
  bool found = false;
  {
    std::istringstream header(line);
    std::string cell;
    for (std::size_t i = 0; std::getline(header, cell, ','); ++i)
      if (cell == name) index = i, found = true;
  }
  EXPECT_TRUE(found) << name;
  std::vector<double> v;
  while (std::getline(lines, line)) {
    std::istringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i <= index && std::getline(row, cell, ','); ++i) {
    }
    v.push_back(std::stod(cell));
  }
  return v;
}

double Peak(const std::vector<double>& v) {
  double m = -1e300;
  for (const double x : v) m = std::fmax(m, x);
  return m;
}

bool AllFinite(const std::string& csv) {
  return csv.find("nan") == std::string::npos && csv.find("inf") == std::string::npos;
}

// GIVEN the small car on swift_car tyres (--tyres), two-track model WHEN it drives over builtin:cleat_10x50
// at 10 m/s on the enveloping contact (drive-road, 0.6 s: both axles cross the cleat) with
// --tyre-dynamics relaxation and ring THEN both pass every check with finite outputs and the
// ring's front-left wheel-load peak is above the relaxation's by more than 200 N (the belt's
// modes; 367 N measured); WHEN it runs a 0.01 rad step steer at 25 m/s THEN both pass and their
// steady yaw rates agree within 1 % (0.2 % measured); a ring run recorded replays bit for bit.
TEST(DriveRing, RideOverACleatRaisesTheWheelLoadPeakAndASteadyCornerAgrees) {
  const fs::path dir = fs::temp_directory_path() / "rtire_test_drive_ring";
  fs::remove_all(dir);
  fs::create_directories(dir);
  double peak_N[2] = {0, 0}, yaw_rate_radps[2] = {0, 0};
  const char* dynamics[2] = {"relaxation", "ring"};
  for (int k = 0; k < 2; ++k) {
    const fs::path out = dir / dynamics[k];
    ASSERT_EQ(Drive({"--tyres", "builtin:swift_car", "--model", "two-track", "--road", "builtin:cleat_10x50", "--contact", "envelope",
                     "--speed", "10", "--duration", "0.6", "--tyre-dynamics", dynamics[k], "--out", out.string()}),
              0)
        << dynamics[k] << ": " << Slurp(out / "summary.md");
    const std::string csv = Slurp(out / "drive-road.csv");
    EXPECT_TRUE(AllFinite(csv)) << dynamics[k];
    peak_N[k] = Peak(Column(csv, "fz_fl_N"));
    const std::vector<std::string> steer = {"--tyres", "builtin:swift_car", "--model", "two-track", "--manoeuvre", "step-steer",
                                            "--duration", "5", "--tyre-dynamics", dynamics[k], "--out", out.string()};
    ASSERT_EQ(Drive(steer), 0) << dynamics[k] << ": " << Slurp(out / "summary.md");
    const std::string steer_csv = Slurp(out / "step-steer.csv");
    EXPECT_TRUE(AllFinite(steer_csv)) << dynamics[k];
    yaw_rate_radps[k] = Column(steer_csv, "yaw_rate_radps").back();
  }
  EXPECT_NE(Slurp(dir / "ring" / "summary.md").find("--tyre-dynamics ring"), std::string::npos);
  EXPECT_GT(peak_N[1] - peak_N[0], 200.0) << "front-left F_z peak: relaxation " << peak_N[0] << " N, ring " << peak_N[1];
  EXPECT_GT(yaw_rate_radps[0], 0.05);
  EXPECT_LT(std::fabs(yaw_rate_radps[1] - yaw_rate_radps[0]), 0.01 * yaw_rate_radps[0])
      << "steady yaw rate: relaxation " << yaw_rate_radps[0] << ", ring " << yaw_rate_radps[1];
  std::printf("[drive ring] cleat at 10 m/s, envelope: front-left F_z peak relaxation %.1f N, ring %.1f N; step steer: "
              "steady yaw rate relaxation %.6f, ring %.6f rad/s (%.3f %%)\n",
              peak_N[0], peak_N[1], yaw_rate_radps[0], yaw_rate_radps[1],
              100 * (yaw_rate_radps[1] - yaw_rate_radps[0]) / yaw_rate_radps[0]);
  // The replay log says the tyres were on the ring: --check rebuilds them so.
  const std::string log = (dir / "ring.log").string();
  ASSERT_EQ(Drive({"--tyres", "builtin:swift_car", "--model", "two-track", "--manoeuvre", "step-steer", "--step-time", "0.5",
                   "--duration", "2.5", "--tyre-dynamics", "ring", "--out", (dir / "rec").string(), "--record", log}),
            0);
  EXPECT_NE(Slurp(log).find("\ntyre-dynamics ring\ntyres builtin:swift_car\n"), std::string::npos);
  EXPECT_EQ(Drive({"--check", log}), 0);
  fs::remove_all(dir);
}

// GIVEN the small car on swift_car tyres on the ring, two-track model WHEN it brakes to a stop
// (--manoeuvre brake, wheels locked at the end) THEN every check passes and at the end |v_x| <
// 1e-3 m/s, the manoeuvre's "held at rest": the rim's low-speed damper (docs/comfort.md "Low
// speed") damps the car's fore-aft rocking on its tyres. Without it the locked car rocked on
// (F_x +-700 N; 0.0231 m/s at the end, 0.0641 m/s the largest over the last 0.5 s).
TEST(DriveRing, TheBrakedCarOnTheRingIsHeldAtRest) {
  const fs::path dir = fs::temp_directory_path() / "rtire_test_drive_ring_brake";
  fs::remove_all(dir);
  fs::create_directories(dir);
  ASSERT_EQ(Drive({"--tyres", "builtin:swift_car", "--model", "two-track", "--manoeuvre", "brake", "--tyre-dynamics",
                   "ring", "--out", dir.string()}),
            0)
      << Slurp(dir / "summary.md");
  const std::string csv = Slurp(dir / "brake.csv");
  EXPECT_TRUE(AllFinite(csv));
  const std::vector<double> vx = Column(csv, "vx_mps");
  ASSERT_FALSE(vx.empty());
  // The last 0.5 s (the car stops at about 3.4 s of 8): no rocking left, not just a zero crossing.
  double worst = 0;
  for (std::size_t i = vx.size() - std::min<std::size_t>(vx.size(), 500); i < vx.size(); ++i)
    worst = std::fmax(worst, std::fabs(vx[i]));
  std::printf("[drive ring] brake: |v_x| at the end %.3g m/s, largest over the last 0.5 s %.3g m/s\n",
              std::fabs(vx.back()), worst);
  EXPECT_LT(std::fabs(vx.back()), 1e-3);
  EXPECT_LT(worst, 1e-3);
  fs::remove_all(dir);
}

// GIVEN the small car on linear_car tyres (--tyres; no [STRUCTURAL] keys) WHEN --tyre-dynamics ring THEN
// exit 2 with a message naming the tyre; the single-track and the quarter car (tyres at slip
// level) refuse the ring; an unknown dynamics is bad usage.
TEST(DriveRing, ATyreWithoutAStructureOrASlipLevelModelIsRefusedByName) {
  const fs::path dir = fs::temp_directory_path() / "rtire_test_drive_ring_refused";
  fs::remove_all(dir);
  fs::create_directories(dir);
  testing::internal::CaptureStderr();
  EXPECT_EQ(Drive({"--tyres", "builtin:linear_car", "--model", "two-track", "--manoeuvre", "step-steer",
                   "--tyre-dynamics", "ring", "--out", dir.string()}),
            2);
  const std::string why = testing::internal::GetCapturedStderr();
  EXPECT_NE(why.find("tyre 'builtin:linear_car'"), std::string::npos) << why;
  EXPECT_NE(why.find("[STRUCTURAL]"), std::string::npos) << why;
  for (const char* manoeuvre : {"step-steer", "ride-step"}) {
    testing::internal::CaptureStderr();
    EXPECT_EQ(Drive({"--tyres", "builtin:swift_car", "--manoeuvre", manoeuvre, "--tyre-dynamics", "ring", "--out",
                     dir.string()}),
              2)
        << manoeuvre;
    const std::string slip = testing::internal::GetCapturedStderr();
    EXPECT_NE(slip.find("slip level"), std::string::npos) << manoeuvre << ": " << slip;
  }
  EXPECT_EQ(Drive({"--tyre-dynamics", "belt", "--out", dir.string()}), 2);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rtire::vehicle
