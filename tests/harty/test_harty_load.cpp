// Loading and validating Harty property files: every invalid value is rejected with its key and
// line (spec §10); evaluation never allocates.
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "rtire/law_load.h"
#include "rtire/model.h"
#include "support/alloc_guard.h"
#include "support/csv.h"
#include "support/tyres.h"

namespace rtire::test {
namespace {

std::string DefaultText() { return ReadText(std::string(RTIRE_SOURCE_DIR) + "/data/tyres/harty_tg2.tir"); }

int LineOf(const std::string& text, const std::string& key) {
  int line = 1;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    const std::string l = text.substr(pos, end - pos);
    if (l.rfind(key, 0) == 0) return line;
    if (end == std::string::npos) break;
    pos = end + 1;
    ++line;
  }
  return -1;
}

// Replaces the value of `key` (at a line start) by `value`, keeping the rest of the line.
std::string Replace(std::string text, const std::string& key, const std::string& value) {
  const std::size_t at = text.find("\n" + key + " ");
  if (at == std::string::npos) return text;
  std::size_t v = text.find('=', at) + 1;
  while (text[v] == ' ') ++v;
  std::size_t end = v;
  while (end < text.size() && text[end] != ' ' && text[end] != '\n' && text[end] != '$') ++end;
  return text.replace(v, end - v, value);
}

TEST(HartyLoad, DefaultFilesLoadWithTheOriginalReaderFactors) {
  const auto t = LoadTyreText(DefaultText());
  ASSERT_EQ(t->status, Status::kOk) << t->load.message;
  const harty::Prepared& p = t->model.harty;
  EXPECT_DOUBLE_EQ(p.R0_m, 0.31);
  EXPECT_DOUBLE_EQ(p.width_m, 180.0 * 0.001);
  EXPECT_DOUBLE_EQ(p.Kz_Npm, 230000.0);
  EXPECT_DOUBLE_EQ(p.crr_m, 0.055) << "ROLLING_RESISTANCE is never unit-converted";
  EXPECT_DOUBLE_EQ(p.alpha_c_deg, 9.0) << "ALPHA_CRITICAL in degrees, scaled by the angle factor";
  EXPECT_DOUBLE_EQ(p.lgamma_m, 0.025);
  EXPECT_EQ(p.use_mode, 2);
}

// The original TYR501 distribution writes its files with a (COMMENTS) sub-block holding a
// {comment_string} table of quoted lines, lengths in mm and tabs before '='. A file of rtire's
// own in that layout (tests/tir/files/harty_original_layout.tir, the TG2 values of
// data/tyres/harty_tg2.tir) loads and gives the built-in tyre's forces bit for bit.
TEST(HartyLoad, OriginalDistributionLayoutLoadsAndMatchesTheBuiltInTg2) {
  const auto orig = LoadTyreFile(std::string(RTIRE_SOURCE_DIR) + "/tests/tir/files/harty_original_layout.tir");
  ASSERT_EQ(orig->status, Status::kOk) << orig->parse.message << " line " << orig->parse.line << "; "
                                       << orig->load.message;
  const tir::Table* comments = orig->doc->FindTable("MDI_HEADER", "COMMENTS");
  ASSERT_NE(comments, nullptr);
  EXPECT_EQ(comments->cols, 0u) << "a table of quoted strings stores no values";
  EXPECT_EQ(comments->rows, 4u);
  EXPECT_EQ(comments->line, 7);
  const auto own = LoadTyreText(DefaultText());
  ASSERT_EQ(own->status, Status::kOk);
  EXPECT_EQ(orig->model.harty.R0_m, own->model.harty.R0_m);
  EXPECT_EQ(orig->model.harty.Kz_Npm, own->model.harty.Kz_Npm);
  int compared = 0;
  for (const double fz : {300.0, 1000.0, 2500.0})
    for (const double kappa : {-0.6, -0.05, 0.0, 0.1, 1.0})
      for (const double alpha : {-0.2, 0.0, 0.05})
        for (const double gamma : {-0.5, 0.0, 0.3}) {
          SlipInput in;
          in.Fz_N = fz;
          in.kappa = kappa;
          in.alpha_rad = alpha;
          in.gamma_rad = gamma;
          in.vx_mps = 10;
          const ForceOutput a = Evaluate(orig->model, MakeSteadyState(in));
          const ForceOutput b = Evaluate(own->model, MakeSteadyState(in));
          ASSERT_EQ(a.Fx_N, b.Fx_N);
          ASSERT_EQ(a.Fy_N, b.Fy_N);
          ASSERT_EQ(a.Mx_Nm, b.Mx_Nm);
          ASSERT_EQ(a.My_Nm, b.My_Nm);
          ASSERT_EQ(a.Mz_Nm, b.Mz_Nm);
          ++compared;
        }
  EXPECT_EQ(compared, 135);
}

struct Bad {
  const char* key;
  const char* value;
};

TEST(HartyLoad, InvalidParametersRejectedWithKeyAndLine) {
  const std::string base = DefaultText();
  const Bad cases[] = {
      {"LIMIT_CAMBER_ONSET_FRIC", "0.0"},  // T = 0: clip 0/0 at gamma = 0 (Q9)
      {"LIMIT_CAMBER_ONSET_FRIC", "0.8"},  // T * Cgamma = 1.12 >= 1 (Q9)
      {"SLIP_RATIO_CRITICAL", "0.0"},      // Q25
      {"ALPHA_CRITICAL", "0.0"},           // Q25
      {"UNLOADED_RADIUS", "-310"},
      {"VERTICAL_STIFFNESS", "0"},
      {"UMAX", "0"},
      {"UMIN", "-0.1"},
      {"CGAMMA", "-1"},
      {"WIDTH", "0"},
  };
  for (const Bad& c : cases) {
    const std::string text = Replace(base, c.key, c.value);
    ASSERT_NE(text, base) << c.key;
    const auto t = LoadTyreText(text);
    EXPECT_EQ(t->status, Status::kInvalidParameter) << c.key << "=" << c.value;
    EXPECT_EQ(t->load.key, c.key);
    EXPECT_EQ(t->load.line, LineOf(text, c.key)) << c.key;
  }
}

TEST(HartyLoad, MissingKeyAndStringValueAreErrors) {
  std::string text = DefaultText();
  const std::string no_cmx = std::regex_replace(text, std::regex("\\nCMX[^\\n]*"), "");
  const auto t = LoadTyreText(no_cmx);
  EXPECT_EQ(t->status, Status::kMissingKey);
  EXPECT_EQ(t->load.key, "CMX");
  const auto s = LoadTyreText(Replace(text, "UMAX", "'high'"));
  EXPECT_EQ(s->status, Status::kParseError);
  EXPECT_EQ(s->load.key, "UMAX");
}

TEST(HartyLoad, UnknownKeysAndBlocksAreWarnings) {
  const std::string text = DefaultText() + "[VENDOR]\nFOO = 1\n[PARAMETER]\nEXTRA_KEY = 2\n";
  const auto t = LoadTyreText(text);
  ASSERT_EQ(t->status, Status::kOk);
  bool block = false, key = false;
  for (std::size_t i = 0; i < t->doc->warning_count(); ++i) {
    const tir::Warning& w = t->doc->warning(i);
    block = block || (w.code == tir::WarningCode::kUnknownBlock && w.key == "VENDOR");
    key = key || (w.code == tir::WarningCode::kUnknownKey && w.key == "EXTRA_KEY");
  }
  EXPECT_TRUE(block);
  EXPECT_TRUE(key);
}

TEST(HartyLoad, UnusedBlocksAndKeysAcrossRepeatedSections) {
  // GIVEN an unknown block in two sections (in two spellings) and a known block reopened in
  // another spelling with one unknown key
  const auto base = LoadTyreText(DefaultText());
  ASSERT_EQ(base->status, Status::kOk);
  const std::string text =
      DefaultText() + "[vendor]\nFOO = 1\n[Parameter]\nEXTRA_KEY = 2\n[VENDOR]\nBAR = 3\n";
  // WHEN it loads
  const auto t = LoadTyreText(text);
  ASSERT_EQ(t->status, Status::kOk);
  // THEN exactly two warnings are added: the unknown block once (by its first spelling, at its
  // first line, none for its keys) and the unknown key of the known block
  ASSERT_EQ(t->doc->warning_count(), base->doc->warning_count() + 2);
  int blocks = 0, keys = 0;
  for (std::size_t i = 0; i < t->doc->warning_count(); ++i) {
    const tir::Warning& w = t->doc->warning(i);
    if (w.code == tir::WarningCode::kUnknownBlock) {
      ++blocks;
      EXPECT_EQ(w.key, "vendor");
      EXPECT_EQ(w.line, LineOf(text, "[vendor]"));
    }
    if (w.code == tir::WarningCode::kUnknownKey) {
      ++keys;
      EXPECT_EQ(w.key, "EXTRA_KEY");
      EXPECT_EQ(w.line, LineOf(text, "EXTRA_KEY"));
    }
  }
  EXPECT_EQ(blocks, 1);
  EXPECT_EQ(keys, 1);
}

TEST(HartyLoad, SignedScaleFactorOptionMakesBFallWithLoad) {
  const auto t = LoadTyreFile(std::string(RTIRE_SOURCE_DIR) + "/data/tyres/harty_tg2.tir");
  ASSERT_EQ(t->status, Status::kOk);
  harty::Params abs_p = t->model.harty;
  tir::Document& doc = *t->doc;
  const std::string neg = Replace(t->text, "SCALE_FACTOR_DIM", "-1.5E-4");
  auto n = LoadTyreText(neg);
  harty::Params signed_p;
  LoadError err;
  ASSERT_EQ(harty::Load(*n->doc, signed_p, err, harty::LoadOptions{true}), Status::kOk) << err.message;
  (void)doc;
  EXPECT_LT(signed_p.kB_pN, 0.0);
  SlipInput in = MakeSteadyState(SlipInput{3000.0, 0.0, 0.05, 0.0, 0.0, 10.0});
  EXPECT_LT(std::abs(harty::Evaluate(harty::Prepare(signed_p), in).Fy_N),
            std::abs(harty::Evaluate(harty::Prepare(abs_p), in).Fy_N));
}

TEST(HartyEvaluate, DoesNotAllocate) {
  const auto t = LoadTyreText(DefaultText());
  ASSERT_EQ(t->status, Status::kOk);
  const Model m = t->model;
  double sink = 0.0;
  const AllocGuard guard;
  for (int i = 0; i < 10000; ++i) {
    SlipInput in = MakeSteadyState(SlipInput{1000.0 + i, 1e-4 * i - 0.5, 1e-4 * i - 0.5, 1e-4 * i - 0.5, 0.0, 10.0});
    const ForceOutput o = Evaluate(m, in);
    sink += o.Fy_N;
  }
  EXPECT_EQ(guard.allocations(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
}  // namespace rtire::test
