// rtire report: the characteristics of one or more tyres (table per load, seed 002's typical
// values beside them) and their curves overlaid, as report.md, report.html and SVGs. See
// docs/report.md.
#include "rtire/report_cmd.h"


#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "report/characteristics.h"
#include "report/curves.h"
#include "report/writers.h"
#include "plot/svg.h"
#include "rtire/cli_parse.h"
#include "rtire/tyre_source.h"

namespace rtire::tools {
namespace {

struct Options {
  std::vector<std::string> tirs;
  std::vector<double> loads_N;  ///< empty: 0.5, 1, 1.5 x each tyre's nominal load
  std::string out = "report-out";
  double camber_deg = 2;
  double speed_mps = 0;         ///< 0: each tyre's default (MF: LONGVL, else 20 m/s)
};

// Parses the command line into `o`. Returns -1 to go on, else the exit status (0 for --help).
int ParseArgs(int argc, char** argv, Options& o) {
  CLI::App app{
      "rtire report: a tyre's characteristics from its property file, as numbers and plots.\n"
      "Writes DIR/report.md, DIR/report.html (self-contained) and one SVG per plot; several --tir\n"
      "are overlaid. Steady state, forward running, ISO-W signs (docs/report.md).\n"
      "Built-in tyres: " + BuiltinList(),
      "rtire report"};
  app.add_option("--tir", o.tirs, "tyre property file or builtin:NAME (repeat to overlay)")->required();
  app.add_option("--loads", o.loads_N, "loads, N, comma separated (default 0.5,1,1.5 x nominal)")
      ->delimiter(',')
      ->check(CLI::Number)
      ->check(CLI::Range(1.0, 1e6));
  app.add_option("--out", o.out, "output directory")->capture_default_str();
  app.add_option("--camber", o.camber_deg, "camber of the second F_y(alpha) plot, deg")
      ->capture_default_str()
      ->check(CLI::Range(-60.0, 60.0));
  app.add_option("--speed", o.speed_mps, "forward speed, m/s (default: the MF file's LONGVL, else 20)")
      ->check(CLI::Range(0.5, 100.0));
  if (const int status = ParseCommandLine(app, "rtire report", argc, argv); status >= 0) return status;
  for (const double v : o.loads_N)
    if (!std::isfinite(v)) {
      std::cerr << "rtire report: --loads: not a finite load\n";
      return 2;
    }
  return -1;
}

// "builtin:mf61_car" -> "mf61_car"; "dir/x.tir" -> "x".
std::string ShortName(const std::string& spec) {
  const std::string prefix = "builtin:";
  if (spec.rfind(prefix, 0) == 0) return spec.substr(prefix.size());
  return std::filesystem::path(spec).stem().string();
}

std::vector<double> LoadsFor(const Options& o, double Fz_nom_N) {
  if (!o.loads_N.empty()) return o.loads_N;
  return {0.5 * Fz_nom_N, Fz_nom_N, 1.5 * Fz_nom_N};
}

bool WriteFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  return static_cast<bool>(f);
}

// Computes and writes the report of the loaded tyres. False (message printed) if a file cannot be written.
bool WriteReport(const Options& o, const std::vector<LoadedTyre>& tyres) {
  std::vector<report::TyreReport> reports;
  std::vector<report::TyreCurves> curves;
  for (const LoadedTyre& t : tyres) {
    report::TyreReport r;
    r.name = t.name;
    r.law = ModelName(t.model.kind);
    r.nominal = report::NominalLoadOf(t.model, t.doc.get());
    r.conditions.vx_mps = o.speed_mps > 0 ? o.speed_mps : report::DefaultSpeed(t.model);
    const std::vector<double> loads = LoadsFor(o, r.nominal.Fz_N);
    for (const double Fz : loads) r.loads.push_back(report::Characterise(t.model, r.conditions, Fz, r.nominal.Fz_N));
    curves.push_back(report::ComputeCurves(ShortName(t.name), t.model, r.conditions, loads, r.nominal.Fz_N,
                                           o.camber_deg * report::kRadPerDeg));
    reports.push_back(std::move(r));
  }
  const std::vector<report::NamedFigure> figures = report::BuildFigures(curves);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  const std::filesystem::path dir(o.out);
  std::vector<std::string> svgs;
  for (const report::NamedFigure& f : figures) {
    svgs.push_back(plot::Render(f.figure));
    if (!WriteFile(dir / f.file, svgs.back())) {
      std::cerr << "rtire report: cannot write " << (dir / f.file).string() << "\n";
      return false;
    }
  }
  if (!WriteFile(dir / "report.md", report::RenderMarkdown(reports, figures)) ||
      !WriteFile(dir / "report.html", report::RenderHtml(reports, svgs, figures))) {
    std::cerr << "rtire report: cannot write " << (dir / "report.md").string() << " or report.html\n";
    return false;
  }
  std::cout << "rtire report: wrote " << (dir / "report.md").string() << ", " << (dir / "report.html").string()
            << " and " << figures.size() << " SVGs in " << dir.string() << "\n";
  return true;
}

}  // namespace

int RunReport(int argc, char** argv) {
  Options o;
  if (const int status = ParseArgs(argc, argv, o); status >= 0) return status;
  std::vector<LoadedTyre> tyres(o.tirs.size());
  for (std::size_t i = 0; i < o.tirs.size(); ++i)
    if (!LoadCommandTyre("rtire report", o.tirs[i], "", tyres[i])) return 2;
  return WriteReport(o, tyres) ? 0 : 2;
}

}  // namespace rtire::tools
