// rtire drive end to end: the must-show run (small car, step steer) writes the CSV, SVG and a
// summary with every check passing; bad options exit 2; --record / --check replay bit for bit;
// the whole-vehicle state of a recorded run hashes to the same value on every build.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rtire/drive_cmd.h"
#include "rtire/tyre_source.h"
#include "support/svg_check.h"
#include "vehicle/drive.h"
#include "vehicle/vehicle.h"

namespace rtire::vehicle {
namespace {

int Drive(std::vector<std::string> args) {
  args.insert(args.begin(), "drive");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return tools::RunDrive(static_cast<int>(argv.size()), argv.data());
}

std::string Slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

TEST(DriveCommand, SmallCarStepSteerWritesEverythingAndPasses) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "rtire_test_drive";
  std::filesystem::remove_all(dir);
  const std::string log = (dir / "ss.log").string();
  std::filesystem::create_directories(dir);
  ASSERT_EQ(Drive({"--vehicle", "builtin:small_car", "--manoeuvre", "step-steer", "--out", dir.string(), "--record", log}), 0);
  const std::string csv = Slurp(dir / "step-steer.csv");
  EXPECT_EQ(csv.rfind("t_s,x_m,y_m,yaw_rad,vx_mps,vy_mps,yaw_rate_radps,ax_mps2,ay_mps2,steer_rad,fz_fl_N", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 10002);  // header + 10 s at 1 kHz + the last sample
  const std::string svg = Slurp(dir / "step-steer.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  // Every panel's lines are named (the per-wheel panels by their own legends: FL, FR, RL, RR),
  // and no text runs past the figure.
  std::string listed;
  for (const std::string& s : test::SvgUnnamedLines(svg)) listed += s + "\n";
  EXPECT_TRUE(listed.empty()) << listed;
  for (const std::string& s : test::SvgTextsOutside(svg)) ADD_FAILURE() << s;
  std::vector<test::SvgKey> figure_legend;
  const std::vector<test::SvgPanel> panels = test::SvgPanels(svg, figure_legend);
  ASSERT_EQ(panels.size(), 12u);
  EXPECT_EQ(panels.back().title, "wheel spin");
  EXPECT_EQ(panels.back().legend.size(), 4u) << "one entry per wheel";
  const std::string summary = Slurp(dir / "summary.md");
  EXPECT_NE(summary.find("**Result: every check passed.**"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("FAIL"), std::string::npos) << summary;
  EXPECT_EQ(Drive({"--check", log}), 0);
  // A log whose state was altered fails the check with status 1.
  std::string text = Slurp(log);
  const std::size_t row = text.find("\nr ", text.size() / 2);
  ASSERT_NE(row, std::string::npos);
  const std::size_t last = text.find('\n', row + 1) - 1;
  text[last] = text[last] == '0' ? '1' : '0';
  std::ofstream(dir / "bad.log", std::ios::binary) << text;
  EXPECT_EQ(Drive({"--check", (dir / "bad.log").string()}), 1);
  std::filesystem::remove_all(dir);
}

// GIVEN the small car's quarter car on builtin:iso8608_C WHEN rtire drive --road runs (the road
// alone selects ride-road) THEN it writes the CSV, an SVG with every line named and a summary
// whose every check passes (contact kept, road sampled at every step, the run on the road), with
// the rms body acceleration docs/roads.md quotes; a recorded run replays bit for bit; ride-road
// without a road, or with a road that does not load, exits 2.
TEST(DriveCommand, RideRoadOnIso8608ClassCKeepsContactAndReportsBodyAcceleration) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "rtire_test_drive_ride_road";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string log = (dir / "rr.log").string();
  ASSERT_EQ(Drive({"--road", "builtin:iso8608_C", "--out", dir.string(), "--record", log}), 0);
  const std::string csv = Slurp(dir / "ride-road.csv");
  EXPECT_EQ(csv.rfind("t_s,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 80002);  // header + 8 s at 10 kHz + the last sample
  const std::string svg = Slurp(dir / "ride-road.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  for (const std::string& s : test::SvgUnnamedLines(svg)) ADD_FAILURE() << "unnamed line " << s;
  for (const std::string& s : test::SvgTextsOutside(svg)) ADD_FAILURE() << s;
  const std::string summary = Slurp(dir / "summary.md");
  EXPECT_NE(summary.find("**Result: every check passed.**"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("FAIL"), std::string::npos) << summary;
  for (const char* check : {"| tyre stays in contact | pass |", "| road sampled at every step | pass |",
                            "| run stays on the road | pass |"})
    EXPECT_NE(summary.find(check), std::string::npos) << check;
  EXPECT_NE(summary.find("road rms 7.11 mm; body acceleration rms 1.450 m/s^2"), std::string::npos) << summary;
  EXPECT_EQ(Drive({"--check", log}), 0);
  // off the centre line, on the same road: a different profile, every check still passing
  EXPECT_EQ(Drive({"--road", "builtin:iso8608_C", "--road-y", "0.5", "--duration", "1", "--out", dir.string()}), 0);
  EXPECT_EQ(Drive({"--manoeuvre", "ride-road", "--out", dir.string()}), 2);
  EXPECT_EQ(Drive({"--road", "builtin:no_such_road", "--out", dir.string()}), 2);
  EXPECT_EQ(Drive({"--road", "builtin:iso8608_C", "--manoeuvre", "ride-road", "--model", "two-track", "--out",
                   dir.string()}),
            2);
  std::filesystem::remove_all(dir);
}

// GIVEN the small car's two-track model on builtin:iso8608_C (`--road` with `--model two-track`:
// drive-road) WHEN it drives 8 s along the reference line at 20 m/s, its tyres on the point and
// on the enveloping contact THEN it writes its CSV, SVG and summary with every check passing
// (finite, every tyre in contact, the road sampled under every wheel at every step, the speed
// held, on the road and on its line) and the notes' figures; --record is refused (exit 2).
TEST(DriveCommand, TwoTrackOnIso8608ClassCFollowsTheRoadOnEveryWheel) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "rtire_test_drive_two_track_road";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  struct Case {
    const char* contact;
    const char* note;
  };
  for (const Case& c : {Case{"point", "road rms 6.64 mm under the front-left wheel; tyre-load variation rms front 34 N "
                                      "(0.9 % of the mean), rear 26 N (1.0 % of the mean)"},
                        Case{"envelope", "road rms 6.57 mm under the front-left wheel; tyre-load variation rms front 30 N "
                                         "(0.8 % of the mean), rear 22 N (0.9 % of the mean)"}}) {
    ASSERT_EQ(Drive({"--road", "builtin:iso8608_C", "--model", "two-track", "--contact", c.contact, "--out", dir.string()}),
              0)
        << c.contact;
    const std::string csv = Slurp(dir / "drive-road.csv");
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 8002) << c.contact;  // header + 8 s at 1 kHz + the last
    const std::string svg = Slurp(dir / "drive-road.svg");
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    const std::string summary = Slurp(dir / "summary.md");
    EXPECT_NE(summary.find("**Result: every check passed.**"), std::string::npos) << summary;
    for (const char* check : {"| every tyre stays in contact | pass |", "| road sampled at every step | pass |",
                              "| run stays on the road | pass |", "| follows the reference line | pass |",
                              "| speed held | pass |"})
      EXPECT_NE(summary.find(check), std::string::npos) << c.contact << ": " << check;
    EXPECT_NE(summary.find(c.note), std::string::npos) << summary;
  }
  EXPECT_EQ(Drive({"--road", "builtin:iso8608_C", "--model", "two-track", "--record", (dir / "x.log").string(),
                   "--out", dir.string()}),
            2);
  EXPECT_EQ(Drive({"--road", "builtin:iso8608_C", "--model", "two-track", "--contact", "bogus", "--out", dir.string()}), 2);
  std::filesystem::remove_all(dir);
}

TEST(DriveCommand, BadUsageExitsTwo) {
  EXPECT_EQ(Drive({"--bogus"}), 2);
  EXPECT_EQ(Drive({"--dt", "abc"}), 2);
  EXPECT_EQ(Drive({"--dt", "1"}), 2);
  EXPECT_EQ(Drive({"--manoeuvre", "loop-the-loop"}), 2);
  EXPECT_EQ(Drive({"--vehicle", "builtin:bus"}), 2);
  EXPECT_EQ(Drive({"--manoeuvre", "brake", "--model", "single-track"}), 2);
  EXPECT_EQ(Drive({"--check", "/nonexistent/log"}), 2);
}

std::uint64_t Fnv1a(const std::vector<std::string>& states) {
  std::uint64_t h = 1469598103934665603ull;
  for (const std::string& s : states)
    for (const char c : s) {
      h ^= static_cast<unsigned char>(c);
      h *= 1099511628211ull;
    }
  return h;
}

// The whole-vehicle state after every step of a two-track run (MF 6.1, steer, drive and brake
// torques, four corners) hashed: the same value on gcc, clang and aarch64 proves the same bits.
// After an intended numeric change: the new value is printed; update kGolden in the same commit.
TEST(DriveReplay, TwoTrackStateHashIsTheSameOnEveryBuild) {
  VehicleFile v;
  std::string err;
  ASSERT_TRUE(LoadVehicle("builtin:small_car", v, err)) << err;
  tools::LoadedTyre t;
  ASSERT_TRUE(tools::LoadTyre("builtin:mf61_car", ModelKind::kNone, t, err)) << err;
  DriveOptions o;
  o.manoeuvre = "sine-dwell";
  o.model = ModelType::kTwoTrack;
  o.duration_s = 3;
  DriveResult a, b;
  a.record_states = b.record_states = true;
  ASSERT_TRUE(RunManoeuvre(v.params, t.model, t.model, o, a, err)) << err;
  ASSERT_TRUE(RunManoeuvre(v.params, t.model, t.model, o, b, err)) << err;
  ASSERT_EQ(a.states.size(), 3001u);
  EXPECT_EQ(a.states, b.states);
  const std::uint64_t h = Fnv1a(a.states);
  constexpr std::uint64_t kGolden = 0xc6cff4a0542923adull;  // the right corners mounted mirrored (mf61_car is a LEFT file)
  std::printf("two-track sine-dwell state hash: 0x%016llx\n", static_cast<unsigned long long>(h));
  EXPECT_EQ(h, kGolden);
}

}  // namespace
}  // namespace rtire::vehicle

namespace rtire::vehicle {
namespace {

// The small car on the single-track model: stable at the default sine-dwell amplitude, but at
// 6.5 x its steer for 0.3 g (0.113 rad) the yaw rate does not decay: both FMVSS 126 yaw-rate
// checks fail while the responsiveness check passes.
TEST(DriveManoeuvres, SineDwellAtTheFmvssMaximumFails) {
  VehicleFile v;
  std::string err;
  ASSERT_TRUE(LoadVehicle("builtin:small_car", v, err)) << err;
  tools::LoadedTyre t;
  ASSERT_TRUE(tools::LoadTyre(v.tyre[vehicle::kFL], ModelKind::kNone, t, err)) << err;
  DriveOptions o;
  o.manoeuvre = "sine-dwell";
  DriveResult ok, hard;
  ASSERT_TRUE(RunManoeuvre(v.params, t.model, t.model, o, ok, err)) << err;
  EXPECT_TRUE(ok.all_pass());
  o.steer_rad = 0.113;
  ASSERT_TRUE(RunManoeuvre(v.params, t.model, t.model, o, hard, err)) << err;
  for (const Check& c : hard.checks) {
    const bool yaw = c.name.rfind("yaw rate", 0) == 0;
    EXPECT_EQ(c.pass, !yaw) << c.name << ": " << c.detail;
  }
}

}  // namespace
}  // namespace rtire::vehicle
