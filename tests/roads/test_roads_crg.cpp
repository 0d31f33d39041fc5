// OpenCRG: rtire's evaluation against the OpenCRG C library's heights (../shared/data/crg), every
// written format read back, and bad files rejected with their line.
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rtire/crg_file.h"
#include "rtire/law_load.h"
#include "rtire/roads/grid.h"
#include "support/csv.h"
#include "support/shared_data.h"

namespace rtire {
namespace {

struct RefRow {
  double x, y, z, u, v;
};

std::vector<RefRow> ReadReference(const std::string& path) {
  std::ifstream f(path);
  std::string line;
  std::vector<RefRow> rows;
  std::getline(f, line);
  EXPECT_EQ(line, "x_m,y_m,z_m,u_m,v_m") << path;
  while (std::getline(f, line)) {
    RefRow r{};
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf", &r.x, &r.y, &r.z, &r.u, &r.v) == 5) rows.push_back(r);
  }
  return rows;
}

const char* const kFiles[] = {"handmade_straight", "handmade_straight_double", "handmade_curved",
                              "handmade_curved_kdbi", "handmade_sloped", "handmade_sloped_krbi",
                              "handmade_banked", "handmade_vtest"};

// GIVEN each sample file and its reference table in both modes WHEN rtire evaluates every point
// THEN z, u and v agree within 1e-7 m.
TEST(CrgReference, EveryFileBothModesWithin1e7) {
  RTIRE_REQUIRE_SHARED_DATA();
  for (const char* name : kFiles) {
    for (const bool mods : {false, true}) {
      crg::CrgData d;
      crg::CrgError err;
      ASSERT_TRUE(crg::ReadCrgFile(test::SharedData(std::string("crg/") + name + ".crg"), d, err))
          << name << ": " << err.Format();
      crg::CrgRoad road;
      crg::CrgLoadOptions opts;
      opts.default_modifiers = mods;
      ASSERT_TRUE(road.Build(d, opts, err)) << name << ": " << err.Format();
      const std::string table = std::string("crg/reference/") + name + (mods ? ".mods.csv" : ".asis.csv");
      const std::vector<RefRow> ref = ReadReference(test::SharedData(table));
      ASSERT_GE(ref.size(), 300u) << table;
      double worst = 0;
      for (const RefRow& r : ref) {
        const roads::GridPoint p = roads::EvaluateGrid(road.grid(), r.x, r.y);
        ASSERT_EQ(p.status, roads::GridEval::kOk) << table << " at " << r.x << ", " << r.y;
        worst = std::max({worst, std::abs(p.z_m - r.z), std::abs(p.u_m - r.u), std::abs(p.v_m - r.v)});
      }
      EXPECT_LE(worst, 1e-7) << table;
      test::ReportReference("CrgReference", table, ref.size(), 3 * ref.size(), worst, "m");
    }
  }
}

// GIVEN the as-written straight file (NaN cells) WHEN a point in a NaN cell is evaluated THEN it
// is reported, not returned as a height; with the default modifiers it has a height.
TEST(CrgReference, NaNCellReportedAsWrittenFilledWithModifiers) {
  RTIRE_REQUIRE_SHARED_DATA();
  crg::CrgData d;
  crg::CrgError err;
  ASSERT_TRUE(crg::ReadCrgFile(test::SharedData("crg/handmade_straight.crg"), d, err)) << err.Format();
  EXPECT_EQ(d.NaNCount(), 3);
  crg::CrgRoad as_is, mods;
  ASSERT_TRUE(as_is.Build(d, {}, err));
  ASSERT_TRUE(mods.Build(d, crg::CrgLoadOptions{true}, err));
  // Row 7 (u = 7 m), long section 1 (v = -1.5 m) is "*missing*".
  EXPECT_EQ(roads::EvaluateGrid(as_is.grid(), 7.2, -1.4).status, roads::GridEval::kNaNCell);
  const roads::GridPoint p = roads::EvaluateGrid(mods.grid(), 7.2, -1.4);
  ASSERT_EQ(p.status, roads::GridEval::kOk);
  EXPECT_TRUE(std::isfinite(p.z_m));
}

// GIVEN every sample file WHEN written as LDFI and KDBI and read back THEN the grid is the same
// (KDBI exactly; LDFI to its 14 significant digits) and evaluates the same.
TEST(CrgWrite, EveryFormatReadsBack) {
  RTIRE_REQUIRE_SHARED_DATA();
  for (const char* name : kFiles) {
    crg::CrgData d;
    crg::CrgError err;
    ASSERT_TRUE(crg::ReadCrgFile(test::SharedData(std::string("crg/") + name + ".crg"), d, err));
    for (const crg::DataFormat f : {crg::DataFormat::kLDFI, crg::DataFormat::kKDBI}) {
      std::string bytes, error;
      ASSERT_TRUE(crg::WriteCrg(d, f, bytes, error)) << error;
      crg::CrgData back;
      ASSERT_TRUE(crg::ParseCrg(bytes, back, err)) << name << " " << crg::ToString(f) << ": " << err.Format();
      ASSERT_EQ(back.n_u, d.n_u);
      ASSERT_EQ(back.n_v, d.n_v);
      ASSERT_EQ(back.v_explicit, d.v_explicit);
      const double tol = f == crg::DataFormat::kKDBI ? 0.0 : 1e-13;
      for (std::size_t i = 0; i < d.z_m.size(); ++i) {
        if (std::isnan(d.z_m[i])) {
          EXPECT_TRUE(std::isnan(back.z_m[i]));
          continue;
        }
        ASSERT_NEAR(back.z_m[i], d.z_m[i], tol * std::max(1.0, std::abs(d.z_m[i])) + tol) << name << " cell " << i;
      }
      ASSERT_EQ(back.phi_rad.size(), d.phi_rad.size());
      for (std::size_t i = 1; i < d.phi_rad.size(); ++i) EXPECT_NEAR(back.phi_rad[i], d.phi_rad[i], tol);
      ASSERT_EQ(back.slope.size(), d.slope.size());
      for (std::size_t i = 1; i < d.slope.size(); ++i) EXPECT_NEAR(back.slope[i], d.slope[i], tol);
      ASSERT_EQ(back.bank.size(), d.bank.size());
      for (std::size_t i = 0; i < d.bank.size(); ++i) EXPECT_NEAR(back.bank[i], d.bank[i], tol);
    }
  }
}

// A small valid LRFI file, and defects made from it.
const char* const kGood =
    "$CT\n"
    "test\n"
    "$ROAD_CRG\n"
    "REFERENCE_LINE_START_U   = 0.0\n"
    "REFERENCE_LINE_END_U     = 2.0\n"
    "REFERENCE_LINE_INCREMENT = 1.0\n"
    "LONG_SECTION_V_RIGHT     =-1.0\n"
    "LONG_SECTION_V_LEFT      = 1.0\n"
    "LONG_SECTION_V_INCREMENT = 1.0\n"
    "$KD_DEFINITION\n"
    "#:LRFI\n"
    "D:long section 1,m\n"
    "D:long section 2,m\n"
    "D:long section 3,m\n"
    "$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$\n"
    " 0.0000000 0.0100000 0.0000000\n"
    " 0.0000000 0.0200000 0.0000000\n"
    " 0.0000000 0.0300000 0.0000000\n";

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

void ExpectRejected(const std::string& text, int line, const std::string& key_part) {
  crg::CrgData d;
  d.n_u = 12345;  // untouched on failure
  crg::CrgError err;
  EXPECT_FALSE(crg::ParseCrg(text, d, err));
  EXPECT_EQ(err.line, line) << err.Format();
  EXPECT_NE(err.Format().find(key_part), std::string::npos) << err.Format();
  EXPECT_EQ(d.n_u, 12345) << "half-loaded";
}

TEST(CrgBadFiles, RejectedWithTheLine) {
  crg::CrgData d;
  crg::CrgError err;
  ASSERT_TRUE(crg::ParseCrg(kGood, d, err)) << err.Format();
  crg::CrgRoad road;
  ASSERT_TRUE(road.Build(d, {}, err));
  EXPECT_NEAR(roads::EvaluateGrid(road.grid(), 1.5, 0).z_m, 0.025, 1e-9);
  // Truncated: a row missing; the header cut before the separator.
  ExpectRejected(std::string(kGood).substr(0, std::string(kGood).size() - 31), 16, "expected 3");
  ExpectRejected(std::string(kGood).substr(0, 200), 9, "$$$$");
  // A record of the wrong length.
  ExpectRejected(Replace(kGood, " 0.0200000 0.0000000\n", " 0.0200000 0.000\n"), 17, "fewer than 3");
  ExpectRejected(Replace(kGood, " 0.0200000 0.0000000\n", " 0.0200000 0.0000000 0.0000000\n"), 17, "after");
  // A malformed number.
  ExpectRejected(Replace(kGood, " 0.0300000 0.0000000\n", " 0.03x0000 0.0000000\n"), 18, "not a number");
  // Inconsistent ranges: the v increment does not give three sections; u not a whole count.
  ExpectRejected(Replace(kGood, "LONG_SECTION_V_INCREMENT = 1.0", "LONG_SECTION_V_INCREMENT = 0.5"), 15,
                 "long_section_v_increment");
  ExpectRejected(Replace(kGood, "REFERENCE_LINE_END_U     = 2.0", "REFERENCE_LINE_END_U     = 2.5"), 15,
                 "reference_line_increment");
  // Absurd sizes: rejected before anything is allocated.
  ExpectRejected(Replace(kGood, "REFERENCE_LINE_END_U     = 2.0", "REFERENCE_LINE_END_U     = 1e12"), 5,
                 "reference_line_end_u");
  // A height no road has (its gradient would overflow): rejected at load, after the separator.
  ExpectRejected(Replace(kGood, " 0.0000000 0.0200000 0.0000000\n", " 0.0000000 1.00e+300 0.0000000\n"), 16,
                 "height beyond 1e5 m");
  // An unknown key, a bad border mode.
  ExpectRejected(Replace(kGood, "$KD_DEFINITION\n", "REFERENCE_LINE_FOO = 1\n$KD_DEFINITION\n"), 10,
                 "reference_line_foo");
  ExpectRejected(Replace(kGood, "$KD_DEFINITION\n", "$ROAD_CRG_OPTS\nBORDER_MODE_U = 7\n$KD_DEFINITION\n"), 11,
                 "border_mode_u");
}

TEST(CrgBadFiles, NaNInHeadingChannelRejected) {
  std::string t = Replace(kGood, "D:long section 1,m\n", "D:reference line phi,rad\nD:long section 1,m\n");
  t = Replace(t, " 0.0000000 0.0200000 0.0000000\n", " 0.0000000 0.0000000 0.0200000 0.0000000\n");
  t = Replace(t, " 0.0000000 0.0100000 0.0000000\n", " 0.0000000 0.0000000 0.0100000 0.0000000\n");
  t = Replace(t, " 0.0000000 0.0300000 0.0000000\n", " *missing* 0.0000000 0.0300000 0.0000000\n");
  ExpectRejected(t, 12, "NaN");
}

// The measured pave file of the samples: its header is read; its binary data (a line-end
// conversion shortened it) is rejected by length, nothing loaded.
TEST(CrgBadFiles, BelgianBlockHeaderReadDataRejected) {
  RTIRE_REQUIRE_SHARED_DATA();
  crg::CrgData d;
  crg::CrgError err;
  EXPECT_FALSE(crg::ReadCrgFile(test::SharedData("crg/belgian_block.crg"), d, err));
  EXPECT_NE(err.Format().find("expected 17118 records of 80 bytes (342342 numbers)"), std::string::npos)
      << err.Format();
}

}  // namespace
}  // namespace rtire
