// rtire fit, data in: TYDEX 1.3 read and write, CSV conventions, every bad-data case rejected
// with its file, line and channel; preparation (sweeps and bins). docs/fit.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "fit/csv_data.h"
#include "fit/prepare.h"
#include "fit/tydex.h"
#include "fit_fixtures.h"
#include "rtire/text_file.h"

namespace rtire::fit {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// A small hand-written TYDEX file: 3 rows, units that need converting.
std::string SmallTydex() {
  return "**HEADER\n"
         "RELEASE   Release of TYDEX-Format                 1.3\n"
         "**COMMENTS\n"
         "hand-written for the test\n"
         "**CONSTANTS\n"
         "NOMWIDTH  Nominal section width of tyre mm        205\n"
         "ASPRATIO  Nominal aspect ratio          %         55\n"
         "RIMDIAME  Nominal rim diameter          inch      16\n"
         "INFLPRES  Inflation pressure            kPa       230\n"
         "FZW       Nominal vertical force        N         4500\n"
         "**MEASURCHANNELS\n"
         "RUNTIME   Running time                  s         1 0 0\n"
         "FZW       Vertical force                kN        1 0 0\n"
         "LONGSLIP  Longitudinal slip             %         1 0 0\n"
         "SLIPANGL  Slip angle                    deg       1 0 0\n"
         "LONGVEL   Longitudinal velocity         km/h      1 0 0\n"
         "FYW       Lateral force                 N         2 0.5 10\n"
         "**MEASURDATA\n"
         "0.0 4.5 0.0 -1.0 60 100\n"
         "0.1 4.5 10 0.0 60 -50\n"
         "0.2 4.4 0.0 1.0 60 -110.5\n"
         "**END\n";
}

// Replaces the first occurrence of `from` by `to`.
std::string With(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(FitTydex, ReadsUnitsFactorsOffsetsAndConstants) {
  TydexFile f;
  DataError err;
  ASSERT_TRUE(ParseTydex(SmallTydex(), "small.tdx", f, err)) << err.Format();
  Dataset d;
  ASSERT_TRUE(AppendTydexSamples(f, "small.tdx", d, err)) << err.Format();
  ASSERT_EQ(d.samples.size(), 3u);
  EXPECT_DOUBLE_EQ(d.samples[0].Fz_N, 4500.0);                  // kN
  EXPECT_DOUBLE_EQ(d.samples[1].kappa, 0.1);                     // %
  EXPECT_DOUBLE_EQ(d.samples[0].alpha_rad, -1.0 * kDeg);         // deg
  EXPECT_DOUBLE_EQ(d.samples[0].vx_mps, 60 / 3.6);               // km/h
  EXPECT_DOUBLE_EQ(d.samples[0].Fy_N, 2 * (100 - 0.5) + 10);     // factor (raw - offset) + offset
  EXPECT_DOUBLE_EQ(d.samples[0].p_pa, 230e3);                    // the INFLPRES constant
  EXPECT_EQ(d.samples[2].line, 21);
  EXPECT_EQ(d.samples[0].measured, kFy);
  const Prerequisites& p = d.prerequisites;
  EXPECT_DOUBLE_EQ(p.FNOMIN.value, 4500.0);
  EXPECT_NE(p.FNOMIN.source.find("FZW"), std::string::npos);
  EXPECT_DOUBLE_EQ(p.NOMPRES.value, 230e3);
  EXPECT_DOUBLE_EQ(p.WIDTH.value, 0.205);
  EXPECT_DOUBLE_EQ(p.ASPECT_RATIO.value, 0.55);
  EXPECT_DOUBLE_EQ(p.RIM_RADIUS.value, 8 * 0.0254);
  EXPECT_DOUBLE_EQ(p.UNLOADED_RADIUS.value, 8 * 0.0254 + 0.205 * 0.55);  // RIMDIAME/2 + NOMWIDTH x ASPRATIO
}

TEST(FitTydex, WrittenFileReadsBackToTheSameSamples) {
  const auto truth = test::BuiltinTyre("mf61_car");
  ASSERT_EQ(truth->status, Status::kOk);
  SynthSpec spec = test::ExampleSpec();
  spec.points_per_sweep = 7;
  const Dataset d = Synthesize(truth->model, spec);
  const TydexFile f = test::ExampleTydex(d);
  const std::string text = WriteTydex(f);
  TydexFile back;
  DataError err;
  ASSERT_TRUE(ParseTydex(text, "rt.tdx", back, err)) << err.Format();
  EXPECT_EQ(WriteTydex(back), text);  // the writer's text is a fixed point
  Dataset r;
  ASSERT_TRUE(AppendTydexSamples(back, "rt.tdx", r, err)) << err.Format();
  ASSERT_EQ(r.samples.size(), d.samples.size());
  for (std::size_t i = 0; i < d.samples.size(); ++i) {
    const Sample &a = d.samples[i], &b = r.samples[i];
    EXPECT_NEAR(b.Fz_N, a.Fz_N, 1e-9 * a.Fz_N);
    EXPECT_NEAR(b.alpha_rad, a.alpha_rad, 1e-10);
    EXPECT_NEAR(b.gamma_rad, a.gamma_rad, 1e-10);
    EXPECT_NEAR(b.kappa, a.kappa, 1e-10);
    EXPECT_NEAR(b.vx_mps, a.vx_mps, 1e-8);
    EXPECT_NEAR(b.Fy_N, a.Fy_N, 1e-6);
    EXPECT_NEAR(b.Mz_Nm, a.Mz_Nm, 1e-6);
    EXPECT_EQ(b.measured, kFx | kFy | kMx | kMy | kMz);
  }
  EXPECT_NEAR(r.prerequisites.UNLOADED_RADIUS.value, 0.203 + 0.205 * 0.55, 1e-12);
}

struct BadCase {
  const char* what;
  std::string text;
  int line;
  const char* channel;
};

TEST(FitTydex, RejectsEveryBadDataCaseWithItsLineAndChannel) {
  const std::string ok = SmallTydex();
  const BadCase cases[] = {
      {"missing channel", With(ok, "LONGVEL   Longitudinal velocity         km/h      ",
                               "WHROTSPD  Wheel rotational speed        rad/s     "), 17, "LONGVEL"},
      {"unknown unit", With(ok, "deg       1 0 0", "furlong   1 0 0"), 15, "SLIPANGL"},
      {"NaN", With(ok, "0.1 4.5 10 0.0 60 -50", "0.1 4.5 nan 0.0 60 -50"), 20, "LONGSLIP"},
      {"truncated line", With(ok, "0.2 4.4 0.0 1.0 60 -110.5", "0.2 4.4 0.0"), 21, "SLIPANGL"},
      {"absurd load", With(ok, "0.1 4.5 10", "0.1 -4.5 10"), 20, "FZW"},
      {"absurd slip", With(ok, "0.1 4.5 10", "0.1 4.5 1000"), 20, "LONGSLIP"},
      {"not a number", With(ok, "-110.5", "-11o.5"), 21, "FYW"},
      {"truncated file", ok.substr(0, ok.find("**END")), 21, ""},
      {"bad constant", With(ok, "FZW       Nominal vertical force        N         4500",
                            "FZW       Nominal vertical force        N         4.5.0"), 10, "FZW"},
      {"unknown constant unit", With(ok, "inch      16", "parsec    16"), 8, "RIMDIAME"},
      {"no force channel", With(ok, "FYW       Lateral force                 N         ",
                                "TREADTMP  Tread temperature             N         "), 17, "FX"},
  };
  for (const BadCase& c : cases) {
    TydexFile f;
    DataError err;
    Dataset d;
    const bool parsed = ParseTydex(c.text, "bad.tdx", f, err);
    const bool ok_all = parsed && AppendTydexSamples(f, "bad.tdx", d, err);
    EXPECT_FALSE(ok_all) << c.what;
    EXPECT_EQ(err.file, "bad.tdx") << c.what;
    EXPECT_EQ(err.line, c.line) << c.what << ": " << err.Format();
    EXPECT_EQ(err.channel, c.channel) << c.what << ": " << err.Format();
    EXPECT_NE(err.Format().find("bad.tdx:"), std::string::npos) << c.what;
  }
}

TEST(FitCsv, SaeConventionIsConvertedToIsoSi) {
  const std::string text =
      "ET,V,N,SA,IA,RL,RE,P,FX,FY,FZ,MX,MZ,SL,SR\n"
      "0.5,40.0,300,2.0,1.0,25,30,82.7,10,-900,-1000,5,-20,0.01,0.02\n";
  Dataset d;
  DataError err;
  ASSERT_TRUE(AppendCsvSamples(text, "ttc.csv", CsvConvention::kSae, d, err)) << err.Format();
  ASSERT_EQ(d.samples.size(), 1u);
  const Sample& s = d.samples[0];
  EXPECT_DOUBLE_EQ(s.alpha_rad, -2.0 * kDeg);  // SAE SA > 0 is ISO alpha < 0
  EXPECT_DOUBLE_EQ(s.gamma_rad, 1.0 * kDeg);
  EXPECT_DOUBLE_EQ(s.Fz_N, 1000.0);            // SAE F_z < 0 under load
  EXPECT_DOUBLE_EQ(s.Fy_N, 900.0);
  EXPECT_DOUBLE_EQ(s.Mz_Nm, 20.0);
  EXPECT_DOUBLE_EQ(s.Mx_Nm, 5.0);
  EXPECT_DOUBLE_EQ(s.vx_mps, 40.0 / 3.6);
  EXPECT_DOUBLE_EQ(s.p_pa, 82.7e3);
  EXPECT_DOUBLE_EQ(s.kappa, 0.01);             // SL, not SR
  EXPECT_EQ(s.measured, kFx | kFy | kMx | kMz);
}

TEST(FitCsv, RejectsBadRowsWithTheirLineAndColumn) {
  const std::string head = "fz_n,kappa,alpha_rad,vx_mps,fy_n\n";
  const BadCase cases[] = {
      {"unknown column", "fz_n,kappa,alpha,vx_mps,fy_n\n1,0,0,10,0\n", 1, "alpha"},
      {"missing column", "fz_n,kappa,vx_mps,fy_n\n1,0,10,0\n", 1, "alpha_rad"},
      {"NaN", head + "1000,0,0,10,0\n1000,0,nan,10,0\n", 3, "alpha_rad"},
      {"truncated row", head + "1000,0,0,10,0\n1000,0,0\n", 3, "vx_mps"},
      {"absurd speed", head + "1000,0,0,-10,0\n", 2, "LONGVEL"},
      {"no data", head, 1, ""},
  };
  for (const BadCase& c : cases) {
    Dataset d;
    DataError err;
    EXPECT_FALSE(AppendCsvSamples(c.text, "bad.csv", CsvConvention::kIso, d, err)) << c.what;
    EXPECT_EQ(err.line, c.line) << c.what << ": " << err.Format();
    EXPECT_EQ(err.channel, c.channel) << c.what << ": " << err.Format();
  }
}

TEST(FitPrepare, ClassifiesSweepsAndBinsLoadsCambersPressures) {
  const auto truth = test::BuiltinTyre("mf61_car");
  SynthSpec spec = test::ExampleSpec();
  spec.points_per_sweep = 21;
  spec.pressures_pa = {200e3, 260e3};
  const Dataset d = Synthesize(truth->model, spec);
  const Prepared p = Prepare(d, 0.0);
  EXPECT_EQ(p.load.size(), 3u);
  EXPECT_EQ(p.camber.size(), 3u);
  EXPECT_EQ(p.pressure.size(), 2u);
  EXPECT_EQ(p.bins.size(), 18u);
  EXPECT_EQ(p.combined_alpha.size(), 4u);
  EXPECT_NEAR(p.load.values[1], 4500, 1e-9);
  for (const BinSummary& b : p.bins) {
    EXPECT_EQ(b.lateral, 21 + 1 + 4);  // the alpha sweep; kappa = 0 of the kappa sweep and of each combined one
    EXPECT_EQ(b.longitudinal, 21 + 1);  // the kappa sweep and alpha = 0 of the alpha sweep
    EXPECT_EQ(b.combined, 4 * 20);
  }
  // --skip-seconds drops the start of the file's time.
  const Prepared skipped = Prepare(d, 0.995);
  EXPECT_EQ(skipped.dropped_warmup, 100);  // 0.01 s per sample
  EXPECT_EQ(skipped.samples.size(), d.samples.size() - 100);
}

// The shipped example is what the generator gives for its spec (set RTIRE_FIT_WRITE_EXAMPLE=1 to
// write it again).
TEST(FitExample, ShippedDataAreTheGeneratorsOutput) {
  const auto truth = test::BuiltinTyre("mf61_car");
  const Dataset d = Synthesize(truth->model, test::ExampleSpec());
  const TydexFile f = test::ExampleTydex(d);
  if (std::getenv("RTIRE_FIT_WRITE_EXAMPLE")) {
    std::ofstream(test::ExamplePath(), std::ios::binary) << WriteTydex(f);
  }
  std::string text, error;
  ASSERT_TRUE(tools::ReadTextFile(test::ExamplePath(), text, error)) << error;
  EXPECT_LT(text.size(), 1u << 20);
  TydexFile shipped;
  DataError err;
  ASSERT_TRUE(ParseTydex(text, "example", shipped, err)) << err.Format();
  ASSERT_EQ(shipped.rows.size(), f.rows.size());
  for (std::size_t r = 0; r < f.rows.size(); ++r)
    for (std::size_t c = 0; c < f.rows[r].size(); ++c)
      ASSERT_NEAR(shipped.rows[r][c], f.rows[r][c], 1e-9 * (1 + std::fabs(f.rows[r][c]))) << "row " << r << " col " << c;
}

}  // namespace
}  // namespace rtire::fit

namespace rtire::fit {
namespace {

// Not a timed test: writes the 20,000-point data set of docs/fit.md's speed figure (3 loads,
// 3 cambers, pure and combined sweeps) to $RTIRE_FIT_SPEED_DATA for `rtire fit` to be timed on.
TEST(FitSpeed, DISABLED_WriteTwentyThousandPoints) {
  const char* path = std::getenv("RTIRE_FIT_SPEED_DATA");
  ASSERT_NE(path, nullptr) << "set RTIRE_FIT_SPEED_DATA to the file to write";
  const auto truth = test::BuiltinTyre("mf61_car");
  SynthSpec spec = test::ExampleSpec();
  spec.points_per_sweep = 370;  // 9 bins x 6 sweeps x 370 = 19,980 points
  const Dataset d = Synthesize(truth->model, spec);
  EXPECT_EQ(d.samples.size(), 19980u);
  std::ofstream(path, std::ios::binary) << WriteTydex(test::ExampleTydex(d));
}

}  // namespace
}  // namespace rtire::fit
