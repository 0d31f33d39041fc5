// Mounting sides (docs/vehicle.md, "Mounting sides"): each corner mounts its tyre on its own side,
// a handed Magic Formula file mirrored from its TYRESIDE, so that a left/right pair of one file
// cancels in a straight line; laws without sidedness are mounted as they are.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "rtire/tyre_source.h"
#include "support/shared_data.h"
#include "vehicle/corner_tyres.h"
#include "vehicle/drive.h"
#include "vehicle/vehicle.h"

namespace rtire::vehicle {
namespace {

Model Load(const std::string& spec) {
  tools::LoadedTyre t;
  std::string err;
  EXPECT_TRUE(tools::LoadTyre(spec, ModelKind::kNone, t, err)) << err;
  return t.model;
}

bool SameBytes(const Model& a, const Model& b) { return std::memcmp(&a, &b, sizeof(Model)) == 0; }

// MFeval's MF 6.1 file is a RIGHT tyre with ply steer and conicity (PHY1, PVY1, RVY1, ... != 0).
const char* kMf61 = "tir/mfeval/MagicFormula61_Parameters.tir";

TEST(Mounting, LeftAndRightOfOneFileCancelLateralForceAndAligningMoment) {
  RTIRE_REQUIRE_SHARED_DATA();
  const Model file = Load(test::SharedData(kMf61));
  ASSERT_EQ(MountedSide(file), mf::Side::kRight);
  const CornerTyres t = MountCorners(file, file);
  EXPECT_EQ(MountedSide(t.wheel[kFL]), mf::Side::kLeft);
  EXPECT_EQ(MountedSide(t.wheel[kFR]), mf::Side::kRight);
  EXPECT_TRUE(SameBytes(t.wheel[kFR], file)) << "the file's own side is the file";
  double worst = 0, unmounted = 0;
  for (double kappa = -0.3; kappa <= 0.3; kappa += 0.05) {
    for (double Fz : {2000.0, 4000.0, 6000.0}) {
      SlipInput in;
      in.Fz_N = Fz;
      in.kappa = kappa;
      in.vx_mps = 20;
      const ForceOutput l = Evaluate(t.wheel[kFL], MakeSteadyState(in)), r = Evaluate(t.wheel[kFR], MakeSteadyState(in));
      // A straight line: the pair's F_y and M_z cancel to rounding, F_x and M_y are the same.
      worst = std::fmax(worst, std::fabs(l.Fy_N + r.Fy_N) + std::fabs(l.Mz_Nm + r.Mz_Nm));
      EXPECT_NEAR(l.Fx_N, r.Fx_N, 1e-9 * std::fabs(r.Fx_N) + 1e-9);
      // The file mounted as it is on both sides pushes both the same way (the drift).
      unmounted = std::fmax(unmounted, std::fabs(2 * r.Fy_N));
      // Off the straight line: the left tyre at (alpha, gamma) is the right one at (-alpha, -gamma), mirrored.
      in.alpha_rad = 0.04;
      in.gamma_rad = 0.02;
      SlipInput mirrored = in;
      mirrored.alpha_rad = -in.alpha_rad;
      mirrored.gamma_rad = -in.gamma_rad;
      const ForceOutput lm = Evaluate(t.wheel[kFL], MakeSteadyState(in)), rm = Evaluate(t.wheel[kFR], MakeSteadyState(mirrored));
      EXPECT_NEAR(lm.Fy_N, -rm.Fy_N, 1e-9 * std::fabs(rm.Fy_N));
      EXPECT_NEAR(lm.Mz_Nm, -rm.Mz_Nm, 1e-9 * std::fabs(rm.Mz_Nm) + 1e-12);
      EXPECT_NEAR(lm.Fx_N, rm.Fx_N, 1e-9 * std::fabs(rm.Fx_N) + 1e-12);
    }
  }
  EXPECT_LE(worst, 1e-9) << "sum of |F_y| and |M_z| of the pair, N + N m";
  EXPECT_GT(unmounted, 50.0) << "the file's ply steer and conicity: what mounting cancels, N";
}

TEST(Mounting, IsIdempotentReversibleAndLeavesUnhandedLawsAlone) {
  for (const char* spec : {"builtin:harty_tg2", "builtin:harty_car", "builtin:linear_car", "builtin:brush_car"}) {
    const Model m = Load(spec);
    Model l = m, r = m;
    EXPECT_FALSE(MountOnSide(l, mf::Side::kLeft)) << spec;
    EXPECT_FALSE(MountOnSide(r, mf::Side::kRight)) << spec;
    EXPECT_TRUE(SameBytes(l, m) && SameBytes(r, m)) << spec << ": a law without sidedness is unchanged";
    EXPECT_EQ(MountedSide(m), mf::Side::kAsFile) << spec;
  }
  const Model left_file = Load("builtin:mf61_car");  // TYRESIDE 'LEFT'
  Model m = left_file;
  ASSERT_TRUE(MountOnSide(m, mf::Side::kRight));
  EXPECT_EQ(MountedSide(m), mf::Side::kRight);
  EXPECT_FALSE(SameBytes(m, left_file)) << "PEY3, QDZ3, QEZ4 flip";
  EXPECT_NEAR(m.mf.PEY3, -left_file.mf.PEY3, 0.0);
  const Model once = m;
  ASSERT_TRUE(MountOnSide(m, mf::Side::kRight));
  EXPECT_TRUE(SameBytes(m, once)) << "idempotent";
  ASSERT_TRUE(MountOnSide(m, mf::Side::kLeft));
  EXPECT_TRUE(SameBytes(m, left_file)) << "back on the file's side: the file bit for bit";
  ASSERT_TRUE(MountOnSide(m, mf::Side::kAsFile));
  EXPECT_TRUE(SameBytes(m, left_file));
}

TEST(Mounting, StraightLineRunOnARightHandedFileDoesNotDrift) {
  RTIRE_REQUIRE_SHARED_DATA();
  VehicleFile v;
  std::string err;
  ASSERT_TRUE(LoadVehicle("builtin:small_car", v, err)) << err;
  const Model file = Load(test::SharedData(kMf61));
  DriveOptions o;
  o.manoeuvre = "accelerate";
  o.model = ModelType::kTwoTrack;
  DriveResult r;
  ASSERT_TRUE(RunManoeuvre(v.params, file, file, o, r, err)) << err;
  bool straight_checked = false;
  for (const Check& c : r.checks) {
    if (c.name != "straight") continue;
    straight_checked = true;
    EXPECT_TRUE(c.pass) << c.detail;
  }
  EXPECT_TRUE(straight_checked);
  EXPECT_LE(std::fabs(r.rows.back().pose.y_m), 1e-9) << "m: the pairs cancel to rounding";
  EXPECT_LE(std::fabs(r.rows.back().pose.yaw_rad), 1e-12);
  bool noted = false;
  for (const std::string& n : r.notes) noted = noted || n.find("fl left (mirrored from the file's TYRESIDE), fr right") != std::string::npos;
  EXPECT_TRUE(noted) << "the summary says how each corner is mounted";
}

}  // namespace
}  // namespace rtire::vehicle
