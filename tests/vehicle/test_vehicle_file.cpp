// Vehicle files: the built-ins load, invalid values are rejected with key and line.
#include <gtest/gtest.h>

#include <string>

#include "vehicle/vehicle.h"

namespace rtire::vehicle {
namespace {

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

std::string BuiltinText(const char* stem) {
  for (std::size_t i = 0; i < kBuiltinVehicleCount; ++i)
    if (std::string(kBuiltinVehicles[i].name) == stem) return kBuiltinVehicles[i].text;
  ADD_FAILURE() << "no built-in " << stem;
  return "";
}

int LineOf(const std::string& text, const std::string& needle) {
  const std::size_t at = text.find(needle);
  int line = 1;
  for (std::size_t i = 0; i < at; ++i) line += text[i] == '\n' ? 1 : 0;
  return line;
}

TEST(VehicleFile, BuiltinsLoad) {
  VehicleFile v;
  std::string err;
  ASSERT_TRUE(LoadVehicle("builtin:small_car", v, err)) << err;
  EXPECT_EQ(v.params.mass_kg, 1300);
  EXPECT_EQ(v.params.cg_to_front_m, 1.04);
  EXPECT_EQ(v.params.driven, Driven::kFront);
  EXPECT_TRUE(v.params.has_suspension);
  EXPECT_EQ(v.tyre[kFL], "builtin:mf61_car");
  EXPECT_EQ(v.warnings, "");
  ASSERT_TRUE(LoadVehicle("builtin:seed004_car", v, err)) << err;
  EXPECT_EQ(v.params.mass_kg, 950);
  EXPECT_DOUBLE_EQ(v.params.cg_to_rear_m() / v.params.wheelbase_m, 0.65);  // the seed's split
  EXPECT_EQ(v.params.damper_Nspm, 15980);
  EXPECT_EQ(v.params.driven, Driven::kRear);
  EXPECT_FALSE(LoadVehicle("builtin:nope", v, err));
  EXPECT_NE(err.find("no such built-in vehicle"), std::string::npos) << err;
}

struct Bad {
  const char* from;
  const char* to;
  const char* key;
  const char* message;
};

TEST(VehicleFile, InvalidValuesNameKeyAndLine) {
  const std::string good = BuiltinText("small_car");
  const Bad cases[] = {
      {"MASS                      = 1300", "MASS = -5", "MASS", "must be > 0"},
      {"CG_TO_FRONT_AXLE          = 1.04", "CG_TO_FRONT_AXLE = 2.7", "CG_TO_FRONT_AXLE", "< WHEELBASE"},
      {"ROLL_STIFFNESS_FRONT_SHARE = 0.6", "ROLL_STIFFNESS_FRONT_SHARE = 1.5", "ROLL_STIFFNESS_FRONT_SHARE",
       "[0, 1]"},
      {"DRIVEN           = 'front'", "DRIVEN = 'sideways'", "DRIVEN", "'front', 'rear' or 'all'"},
      {"DRIVEN           = 'front'", "DRIVEN = 4", "DRIVEN", "quoted string"},
      {"CD          = 0.32", "CD = -1", "CD", "[0, 10]"},
      {"MAX_TORQUE_REAR  = 900", "MAX_TORQUE_REAR = -1", "MAX_TORQUE_REAR", ">= 0"},
      {"DAMPER        = 1900", "DAMPER = -3", "DAMPER", ">= 0"},
      {"FRONT = 'builtin:mf61_car'", "FRONT = ''", "FRONT", "builtin:NAME"},
  };
  for (const Bad& b : cases) {
    const std::string text = Replace(good, b.from, b.to);
    VehicleFile v;
    std::string err;
    EXPECT_FALSE(ReadVehicleText("car.tir", text, "", v, err)) << b.to;
    const std::string where = "car.tir:" + std::to_string(LineOf(text, b.to)) + ": error: " + b.key + ": ";
    EXPECT_EQ(err.rfind(where, 0), 0u) << err << " (want " << where << ")";
    EXPECT_NE(err.find(b.message), std::string::npos) << err;
  }
}

TEST(VehicleFile, MissingKeyAndUnknownKey) {
  const std::string good = BuiltinText("small_car");
  VehicleFile v;
  std::string err;
  EXPECT_FALSE(ReadVehicleText("car.tir", Replace(good, "IZZ                       = 1950", ""), "", v, err));
  EXPECT_NE(err.find("IZZ"), std::string::npos) << err;
  EXPECT_NE(err.find("missing key"), std::string::npos) << err;
  ASSERT_TRUE(ReadVehicleText("car.tir", Replace(good, "[AERO]", "[AERO]\nCDX = 1"), "", v, err)) << err;
  EXPECT_NE(v.warnings.find("CDX"), std::string::npos) << v.warnings;
  // Relative tyre paths resolve against the vehicle file's directory.
  ASSERT_TRUE(ReadVehicleText("cars/car.tir", Replace(good, "FRONT = 'builtin:mf61_car'", "FRONT = 'tyres/f.tir'"),
                              "cars", v, err))
      << err;
  EXPECT_EQ(v.tyre[kFL], "cars/tyres/f.tir");
}

TEST(VehicleFile, TyresNameAnAxleOrEachCorner) {
  const std::string good = BuiltinText("small_car");
  VehicleFile v;
  std::string err;
  ASSERT_TRUE(ReadVehicleText("car.tir", good, "", v, err)) << err;
  for (const std::string& t : v.tyre) EXPECT_EQ(t, "builtin:mf61_car");
  // A corner key replaces the axle's file on that side only.
  ASSERT_TRUE(ReadVehicleText("car.tir", Replace(good, "REAR  = 'builtin:mf61_car'",
                                                 "REAR  = 'builtin:mf61_car'\nREAR_RIGHT = 'r.tir'"),
                              "cars", v, err))
      << err;
  EXPECT_EQ(v.tyre[kRL], "builtin:mf61_car");
  EXPECT_EQ(v.tyre[kRR], "cars/r.tir");
  EXPECT_EQ(v.tyre[kFR], "builtin:mf61_car");
  // Without the axle key both corners are named, each its own file.
  ASSERT_TRUE(ReadVehicleText("car.tir", Replace(good, "FRONT = 'builtin:mf61_car'",
                                                 "FRONT_LEFT = 'l.tir'\nFRONT_RIGHT = 'r.tir'"),
                              "", v, err))
      << err;
  EXPECT_EQ(v.tyre[kFL], "l.tir");
  EXPECT_EQ(v.tyre[kFR], "r.tir");
  // ... and a missing one is an error naming it.
  EXPECT_FALSE(ReadVehicleText("car.tir", Replace(good, "FRONT = 'builtin:mf61_car'", "FRONT_LEFT = 'l.tir'"), "", v,
                               err));
  EXPECT_NE(err.find("FRONT_RIGHT"), std::string::npos) << err;
}

}  // namespace
}  // namespace rtire::vehicle
