// rtire report: the characteristics table against the linear law's parameters (exact) and an
// independent evaluation of the MF 6.1 tyre (its own differences, dense sweeps and golden-section
// search, 1e-6 relative); every built-in tyre complete and finite; the SVGs well-formed XML with
// finite coordinates; usage and input errors exit with status 2 and a message.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#if defined(RTIRE_HAVE_TINYXML2)
#include <tinyxml2.h>
#endif

#include "report/characteristics.h"
#include "report/curves.h"
#include "report/writers.h"
#include "rtire/model.h"
#include "rtire/report_cmd.h"
#include "support/svg_check.h"
#include "support/tyres.h"

namespace rtire::test {
namespace {

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

std::string TempDir(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  // per process: several checkouts run these tests at once
  return std::string(dir != nullptr ? dir : "/tmp") + "/rtire_test_report_" + std::to_string(getpid()) + "_" + name;
}

int Report(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  return tools::RunReport(static_cast<int>(argv.size()), argv.data());
}

std::string ReadAll(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::unique_ptr<LoadedTyre> Shipped(const std::string& stem) {
  return LoadTyreFile(std::string(RTIRE_SOURCE_DIR) + "/data/tyres/" + stem + ".tir");
}

// ---- The linear law: the table is its file's parameters ----

TEST(Report, LinearLawTableIsItsFileParameters) {
  const auto tyre = Shipped("linear_car");
  ASSERT_EQ(tyre->status, Status::kOk);
  const linear::Params& p = tyre->model.linear;
  ASSERT_EQ(p.Calpha_Nprad, 48000.0);  // data/tyres/linear_car.tir, LOAD_PROPORTIONAL at FNOMIN 4000
  ASSERT_EQ(p.load_law, linear::LoadLaw::kLoadProportional);
  report::Conditions c;
  const report::NominalLoad nom = report::NominalLoadOf(tyre->model, tyre->doc.get());
  EXPECT_EQ(nom.Fz_N, 4000.0);
  for (const double g : {0.5, 1.0, 1.5}) {  // the load factor F_z/F_N, exact in binary
    const double Fz = g * nom.Fz_N;
    const report::LoadCharacteristics r = report::Characterise(tyre->model, c, Fz, nom.Fz_N);
    SCOPED_TRACE(Fz);
    EXPECT_EQ(r.Calpha_Nprad.v, g * 48000.0);
    EXPECT_EQ(r.Calpha_Nprad.source, report::Source::kLaw);
    EXPECT_EQ(r.Ckappa_N.v, g * 80000.0);
    EXPECT_EQ(r.Ckappa_N.source, report::Source::kLaw);
    EXPECT_EQ(r.Cgamma_Nprad.v, g * 4000.0);  // central difference, exact with a power-of-two step
    EXPECT_EQ(r.Cgamma_Nprad.source, report::Source::kDifference);
    EXPECT_EQ(r.CMalpha_Nmprad.v, g * 1440.0);
    EXPECT_EQ(r.trail0_m.v, 1440.0 / 48000.0);
    EXPECT_EQ(r.CS_pdeg.v, g * 48000.0 * kRadPerDeg / Fz);
    EXPECT_EQ(r.CC_pdeg.v, g * 4000.0 * kRadPerDeg / Fz);
    EXPECT_NEAR(r.KCSFV.v, 0.0, 1e-9) << "LOAD_SENSITIVITY = 0: CS does not change with load";
    EXPECT_EQ(r.sigma_x_m.v, 0.25);
    EXPECT_EQ(r.sigma_y_m.v, 0.3);
    EXPECT_EQ(r.Kz_Npm.v, 200000.0);
    EXPECT_EQ(r.Rl_m.v, 0.3135 - Fz / 200000.0);
    EXPECT_DOUBLE_EQ(r.deflection_m.v, Fz / 200000.0);  // bisection of the vertical law
    EXPECT_DOUBLE_EQ(r.rr_lever_m.v, 0.003);
    EXPECT_DOUBLE_EQ(r.f_rr.v, 0.003 / r.Rl_m.v);
    // No saturation: no peak inside the sweeps, and the table says so.
    EXPECT_EQ(r.mu_x_peak.source, report::Source::kSweepEnd);
    EXPECT_EQ(r.kappa_at_mu_x.v, c.kappa_max);
    EXPECT_EQ(r.mu_y_peak.source, report::Source::kSweepEnd);
  }
}

TEST(Report, LinearExponentialLawKcsfvIsItsLoadSensitivity) {
  std::string text = ReadAll(std::string(RTIRE_SOURCE_DIR) + "/data/tyres/linear_car.tir");
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"'LOAD_PROPORTIONAL'", "'EXPONENTIAL'"},
                                 {"LOAD_SENSITIVITY          = 0 ", "LOAD_SENSITIVITY          = 0.3 "}}) {
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  const auto tyre = LoadTyreText(text);
  ASSERT_EQ(tyre->status, Status::kOk);
  ASSERT_EQ(tyre->model.linear.K_load, 0.3);
  for (const double Fz : {2000.0, 4000.0, 6000.0}) {
    const report::LoadCharacteristics r = report::Characterise(tyre->model, {}, Fz, 4000.0);
    EXPECT_NEAR(r.KCSFV.v, 0.3, 1e-6) << Fz;  // seed 002 eq. 9: CS = CS_1 exp(-K (F_z/F_1 - 1))
  }
}

// ---- MF 6.1: agreement with an independent evaluation ----

struct MfRig {
  const Model& m;
  double vx_mps;
  ForceOutput At(double Fz, double kappa, double alpha) const {
    SlipInput in;
    in.Fz_N = Fz;
    in.kappa = kappa;
    in.alpha_rad = alpha;
    in.vx_mps = vx_mps;
    in.kappa_t = kappa;
    in.alpha_t_rad = alpha;
    return Evaluate(m, in);
  }
};

// The test's own peak search: 2001 samples, then golden-section on the best sample's bracket.
std::pair<double, double> IndependentPeak(const std::function<double(double)>& f, double lo, double hi) {
  const int n = 2001;
  int best = 0;
  for (int i = 1; i < n; ++i)
    if (f(lo + (hi - lo) * i / (n - 1)) > f(lo + (hi - lo) * best / (n - 1))) best = i;
  double a = lo + (hi - lo) * (best - 1) / (n - 1), b = lo + (hi - lo) * (best + 1) / (n - 1);
  const double r = 0.5 * (std::sqrt(5.0) - 1);
  while (b - a > 1e-13) {
    const double c = b - r * (b - a), d = a + r * (b - a);
    if (f(c) > f(d)) b = d;
    else a = c;
  }
  const double x = 0.5 * (a + b);
  return {x, f(x)};
}

void ExpectRel(double actual, double expected, double tol, const char* what) {
  EXPECT_LE(std::abs(actual - expected), tol * std::abs(expected)) << what << ": " << actual << " vs " << expected;
}

TEST(Report, Mf61AgreesWithAnIndependentEvaluation) {
  const auto tyre = Shipped("mf61_car");
  ASSERT_EQ(tyre->status, Status::kOk);
  ASSERT_EQ(tyre->model.kind, KindOf<mf::Params>());
  report::Conditions c;
  c.vx_mps = report::DefaultSpeed(tyre->model);
  EXPECT_EQ(c.vx_mps, 16.7);  // LONGVL
  const MfRig rig{tyre->model, c.vx_mps};
  for (const double Fz : {2250.0, 4500.0, 6750.0}) {
    SCOPED_TRACE(Fz);
    const report::LoadCharacteristics r = report::Characterise(tyre->model, c, Fz, 4500.0);
    const double h = 1e-5;
    const double Ca = -(rig.At(Fz, 0, h).Fy_N - rig.At(Fz, 0, -h).Fy_N) / (2 * h);
    const double Ck = (rig.At(Fz, h, 0).Fx_N - rig.At(Fz, -h, 0).Fx_N) / (2 * h);
    ExpectRel(r.Calpha_Nprad.v, Ca, 1e-6, "C_alpha");
    ExpectRel(r.Ckappa_N.v, Ck, 1e-6, "C_kappa");
    const double hg = 1e-6;  // C_gamma: the report's central difference (step 2^-16) vs a smaller step
    SlipInput in;
    in.Fz_N = Fz;
    in.vx_mps = c.vx_mps;
    in.gamma_rad = hg;
    const double fy_pos = Evaluate(tyre->model, MakeSteadyState(in)).Fy_N;
    in.gamma_rad = -hg;
    const double fy_neg = Evaluate(tyre->model, MakeSteadyState(in)).Fy_N;
    ExpectRel(r.Cgamma_Nprad.v, -(fy_pos - fy_neg) / (2 * hg), 1e-6, "C_gamma");
    const auto mux = IndependentPeak([&](double k) { return rig.At(Fz, k, 0).Fx_N / Fz; }, 0, 1);
    const auto muy = IndependentPeak([&](double a) { return -rig.At(Fz, 0, a).Fy_N / Fz; }, 0, 30 * kRadPerDeg);
    const auto mz = IndependentPeak([&](double a) { return rig.At(Fz, 0, a).Mz_Nm; }, 0, 30 * kRadPerDeg);
    EXPECT_EQ(r.mu_x_peak.source, report::Source::kSearch);
    EXPECT_EQ(r.mu_y_peak.source, report::Source::kSearch);
    ExpectRel(r.mu_x_peak.v, mux.second, 1e-6, "mu_x peak");
    ExpectRel(r.kappa_at_mu_x.v, mux.first, 1e-6, "kappa at mu_x peak");
    ExpectRel(r.mu_y_peak.v, muy.second, 1e-6, "mu_y peak");
    ExpectRel(r.alpha_at_mu_y_deg.v * kRadPerDeg, muy.first, 1e-6, "alpha at mu_y peak");
    ExpectRel(r.Mz_peak_Nm.v, mz.second, 1e-6, "M_z peak");
    ExpectRel(r.alpha_at_Mz_peak_deg.v * kRadPerDeg, mz.first, 1e-6, "alpha at M_z peak");
    // Plausibility of the tyre itself (docs/report.md shows these numbers).
    EXPECT_GT(r.kappa_at_mu_x.v, 0.05);
    EXPECT_LT(r.kappa_at_mu_x.v, 0.25);
  }
}

// ---- Every built-in tyre: a complete, finite report ----

TEST(Report, EveryBuiltinTyreGivesACompleteFiniteReport) {
  const std::vector<std::string> files = ShippedTyreFiles();  // data/tyres/*.tir: the builtin:NAME tyres
  ASSERT_GE(files.size(), 8u);
  for (const std::string& file : files) {
    const std::string name = file.substr(file.rfind('/') + 1);
    SCOPED_TRACE(name);
    const auto tyre = LoadTyreFile(file);
    ASSERT_EQ(tyre->status, Status::kOk);
    report::TyreReport t;
    t.name = name;
    t.law = ModelName(tyre->model.kind);
    t.nominal = report::NominalLoadOf(tyre->model, tyre->doc.get());
    t.conditions.vx_mps = report::DefaultSpeed(tyre->model);
    ASSERT_GT(t.nominal.Fz_N, 0);
    const std::vector<double> loads = {0.5 * t.nominal.Fz_N, t.nominal.Fz_N, 1.5 * t.nominal.Fz_N};
    for (const double Fz : loads) t.loads.push_back(report::Characterise(tyre->model, t.conditions, Fz, t.nominal.Fz_N));
    for (const report::LoadCharacteristics& l : t.loads)
      for (const report::Field& f : report::Fields()) EXPECT_TRUE(std::isfinite((l.*f.member).v)) << f.key;
    for (const report::LoadCharacteristics& l : t.loads) {
      EXPECT_GT(l.Calpha_Nprad.v, 0) << "a normal tyre: F_y < 0 for alpha > 0";
      EXPECT_EQ(l.Calpha_Nprad.source, report::Source::kLaw) << "every law reports Kya_Nprad";
      EXPECT_GT(l.Ckappa_N.v, 0);
      EXPECT_GT(l.Re_m.v, 0);
      EXPECT_GT(l.Kz_Npm.v, 0);
      EXPECT_GT(l.deflection_m.v, 0);
    }
    const report::TyreCurves curves =
        report::ComputeCurves(name, tyre->model, t.conditions, loads, t.nominal.Fz_N, 2 * kRadPerDeg);
    const std::string md = report::RenderMarkdown({t}, report::BuildFigures({curves}));
    for (const report::Field& f : report::Fields()) EXPECT_NE(md.find(f.label), std::string::npos) << f.key;
    EXPECT_EQ(md.find("nan"), std::string::npos);
    EXPECT_EQ(md.find("| inf"), std::string::npos);
  }
}

// ---- The command: files written, SVGs well-formed with finite coordinates ----

#if defined(RTIRE_HAVE_TINYXML2)
// Every number in a coordinate attribute of every element below `e` is finite.
void ExpectFiniteCoordinates(const tinyxml2::XMLElement* e, int& numbers) {
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
    const std::string name = a->Name();
    if (name != "x" && name != "y" && name != "x1" && name != "y1" && name != "x2" && name != "y2" &&
        name != "points")
      continue;
    std::string text = a->Value();
    for (char& ch : text)
      if (ch == ',') ch = ' ';
    std::istringstream in(text);
    std::string tok;
    while (in >> tok) {
      char* end = nullptr;
      const double v = std::strtod(tok.c_str(), &end);
      EXPECT_TRUE(end != tok.c_str() && *end == '\0' && std::isfinite(v)) << name << "=\"" << tok << "\"";
      ++numbers;
    }
  }
  for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement())
    ExpectFiniteCoordinates(c, numbers);
}
#endif

TEST(ReportCommand, WritesReportFilesAndWellFormedSvgs) {
  const std::string dir = TempDir("out");
  ASSERT_EQ(Report({"--tir", "builtin:mf61_car", "--tir", "builtin:harty_car", "--tir", "builtin:linear_car",
                    "--out", dir}),
            0);
  const std::string md = ReadAll(dir + "/report.md"), html = ReadAll(dir + "/report.html");
  ASSERT_FALSE(md.empty());
  ASSERT_FALSE(html.empty());
  for (const char* t : {"builtin:mf61_car", "builtin:harty_car", "builtin:linear_car"}) {
    EXPECT_NE(md.find(std::string("## ") + t), std::string::npos) << t;
    EXPECT_NE(html.find(std::string("<h2>") + t), std::string::npos) << t;
  }
  const char* const svgs[] = {"fy_alpha.svg", "fx_kappa.svg", "mz_alpha.svg", "friction_ellipse.svg",
                              "cornering_stiffness.svg", "peak_friction.svg", "vertical.svg"};
  std::size_t inline_svgs = 0;
  for (std::size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1)) ++inline_svgs;
  EXPECT_EQ(inline_svgs, std::size(svgs)) << "the HTML holds every plot inline";
  EXPECT_EQ(html.find("src="), std::string::npos) << "self-contained: no external resources";
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
  for (const char* f : svgs) {
    SCOPED_TRACE(f);
    const std::string svg = ReadAll(dir + "/" + f);
    ASSERT_FALSE(svg.empty());
    EXPECT_NE(md.find(std::string("](") + f + ")"), std::string::npos) << "report.md links it";
    // Three tyres' names in the subtitle: it wraps within the page; every line is named.
    for (const std::string& s : test::SvgTextsOutside(svg)) ADD_FAILURE() << "text outside " << s;
    for (const std::string& s : test::SvgUnnamedLines(svg)) ADD_FAILURE() << "unnamed line " << s;
#if defined(RTIRE_HAVE_TINYXML2)
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.Parse(svg.c_str(), svg.size()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
    const tinyxml2::XMLElement* root = doc.RootElement();
    ASSERT_NE(root, nullptr);
    EXPECT_STREQ(root->Name(), "svg");
    int numbers = 0;
    ExpectFiniteCoordinates(root, numbers);
    EXPECT_GT(numbers, 200) << "the plot has its curves";
    std::size_t unit_labels = 0;  // "F_y (N)", "slip angle α (deg)", "κ (-)" ...
    for (std::size_t at = svg.find(")</text>"); at != std::string::npos; at = svg.find(")</text>", at + 1)) ++unit_labels;
    EXPECT_GE(unit_labels, 2u) << "x and y axes labelled with units";
#endif
  }
  std::filesystem::remove_all(dir);
#if !defined(RTIRE_HAVE_TINYXML2)
  GTEST_SKIP() << "tinyxml2 is not available for this target (cross build): files written, XML not parsed";
#endif
}

TEST(ReportCommand, LoadsOptionSetsTheTableColumns) {
  const std::string dir = TempDir("loads");
  ASSERT_EQ(Report({"--tir", "builtin:hsri_car", "--loads", "1500,3000", "--out", dir}), 0);
  const std::string md = ReadAll(dir + "/report.md");
  EXPECT_NE(md.find("| F_z = 1500 N | F_z = 3000 N | source"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(ReportCommand, BadUsageAndMalformedFilesExitWithStatus2AndAMessage) {
  const std::string bad = TempDir("bad.tir");
  std::ofstream(bad) << "[MODEL]\nPROPERTY_FILE_FORMAT = 'RTIRE_LINEAR'\nUNLOADED_RADIUS = = 0.3\n";
  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  const Case cases[] = {
      {{"--tir", bad, "--out", TempDir("bad_out")}, "bad.tir:3"},
      {{"--tir", "builtin:mf61_car", "--bogus"}, "--bogus"},
      {{"--tir", "builtin:mf61_car", "--loads", "1000,abc"}, "--loads"},
      {{"--tir", "builtin:mf61_car", "--loads", "-5"}, "--loads"},
      {{"--out", TempDir("no_tir")}, "--tir"},
      {{"--tir", "builtin:no_such_tyre"}, "no such built-in tyre"},
      {{"--tir", TempDir("missing.tir")}, "cannot open"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args.back());
    testing::internal::CaptureStderr();
    const int status = Report(c.args);
    const std::string err = testing::internal::GetCapturedStderr();
    EXPECT_EQ(status, 2);
    EXPECT_NE(err.find(c.message), std::string::npos) << err;
  }
  std::filesystem::remove(bad);
  testing::internal::CaptureStdout();
  EXPECT_EQ(Report({"--help"}), 0);
  EXPECT_NE(testing::internal::GetCapturedStdout().find("--loads"), std::string::npos);
}

// ---- docs/report.md: the committed example is what the command writes ----

TEST(ReportDocs, ExampleIsTheCommandsOutput) {
  const std::string dir = TempDir("docs");
  ASSERT_EQ(Report({"--tir", "builtin:mf61_car", "--out", dir}), 0);
  const std::string docs = std::string(RTIRE_SOURCE_DIR) + "/docs/";
  const char* const regenerate = "docs/report/ is out of date: rtire report --tir builtin:mf61_car --out docs/report";
  for (const char* f : {"report.md", "fy_alpha.svg", "fx_kappa.svg", "mz_alpha.svg", "friction_ellipse.svg",
                        "cornering_stiffness.svg", "peak_friction.svg", "vertical.svg"})
    EXPECT_TRUE(ReadAll(dir + "/" + f) == ReadAll(docs + "report/" + f)) << f << ": " << regenerate;
  // docs/report.md quotes the table: every row of it, as the command writes it.
  const std::string page = ReadAll(docs + "report.md"), md = ReadAll(dir + "/report.md");
  std::istringstream rows(md);
  int quoted = 0;
  for (std::string line; std::getline(rows, line);)
    if (line.rfind("| ", 0) == 0) {
      EXPECT_NE(page.find(line + "\n"), std::string::npos) << "docs/report.md lacks: " << line;
      ++quoted;
    }
  EXPECT_EQ(quoted, 26);
  std::filesystem::remove_all(dir);  // the header, the "| --- |" separator and 24 rows
}

}  // namespace
}  // namespace rtire::test
