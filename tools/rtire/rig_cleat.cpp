// rtire rig --scenario cleat: the wheel at a fixed axle height (its static deflection at the
// rated load) rolls over an obstacle at several speeds, point and envelope contact side by side;
// per speed a CSV, one SVG and summary.md with the checks. See docs/roads.md.
#include "rtire/rig_cleat.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include <CLI/CLI.hpp>

#include "plot/svg.h"
#include "rig/checks.h"
#include "rig/cleat.h"
#include "rig/scenarios.h"
#include "roads/road_inputs.h"
#include "rtire/builtin_tyres.h"
#include "rtire/cli_parse.h"
#include "rtire/csv_io.h"
#include "rtire/tyre_source.h"

namespace rtire::tools {
namespace {

constexpr double kGravity_mps2 = 9.80665;

struct Options {
  std::string tir = std::string("builtin:") + kDefaultTyre;
  std::string model, scenario, road = "builtin:cleat_10x50", out = "rig-out";
  std::vector<double> speeds_kmh{10, 40, 70};
  double dt_s = 0.001, y_m = 0;
};

int ParseArgs(int argc, char** argv, Options& o) {
  CLI::App app{
      "rtire rig --scenario cleat: the cleat test. The wheel centre is held at a fixed height (the\n"
      "tyre's static deflection at its rated load on the flat road before the obstacle) and moves\n"
      "along +x at each speed over the road, rolling freely (omega = V / R_e), once with the point\n"
      "contact and once with the envelope (tandem elliptical cams from the file's [CONTACT_PATCH]).\n"
      "Writes cleat_<KMH>kmh.csv per speed, cleat.svg and summary.md. Checks: both runs finite;\n"
      "the envelope's peak F_z lower than the point's; its F_z rise longer; its penetration below\n"
      "R0 / 2 (the point's is reported). See docs/roads.md.\n"
      "Exit status: 0 every check passed, 1 a check failed, 2 bad usage or input.",
      "rtire rig --scenario cleat"};
  app.add_option("--scenario", o.scenario, "cleat")->required()->check(CLI::IsMember({"cleat"}));
  app.add_option("--tir", o.tir, "tyre property file or builtin:NAME")->capture_default_str();
  app.add_option("--model", o.model, "force the law (default: detected from the file)");
  app.add_option("--road", o.road, "FILE.crg or builtin:NAME (straight reference line along +x)")
      ->capture_default_str();
  app.add_option("--speed", o.speeds_kmh, "speeds, km/h (one or more)")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 300.0));
  app.add_option("--road-y", o.y_m, "wheel-centre y, m")->capture_default_str();
  app.add_option("--out", o.out, "output directory")->capture_default_str();
  app.add_option("--dt", o.dt_s, "fixed step, s")->capture_default_str()->check(CLI::Range(1e-5, 0.01));
  return ParseCommandLine(app, "rtire rig", argc, argv);
}

using rig::Check;
using rig::WriteText;

struct SpeedResult {
  double kmh = 0;
  rig::CleatRun point, envelope;
};

std::string Csv(const SpeedResult& s) {
  std::string c = "t_s,x_m,Fz_point_N,Fx_point_N,Fz_envelope_N,Fx_envelope_N\n";
  const std::size_t n = std::min(s.point.samples.size(), s.envelope.samples.size());
  for (std::size_t k = 0; k < n; ++k) {
    const rig::CleatSample& p = s.point.samples[k];
    const rig::CleatSample& e = s.envelope.samples[k];
    c += FormatExact(p.t_s) + "," + FormatExact(p.x_m) + "," + FormatExact(p.Fz_N) + "," + FormatExact(p.Fx_N) + "," +
         FormatExact(e.Fz_N) + "," + FormatExact(e.Fx_N) + "\n";
  }
  return c;
}

// The x span the plots show: where either run's F_z leaves its static value by more than 1 %,
// widened by 0.3 m each side (the whole run when it never does).
struct Window {
  double from_m = 1e300, to_m = -1e300;
  void Add(const rig::CleatRun& r) {
    for (const rig::CleatSample& smp : r.samples)
      if (std::abs(smp.Fz_N - r.static_Fz_N) > 0.01 * r.static_Fz_N) {
        from_m = std::min(from_m, smp.x_m - 0.3);
        to_m = std::max(to_m, smp.x_m + 0.3);
      }
  }
  bool Shows(double x_m) const { return from_m > to_m || (x_m >= from_m && x_m <= to_m); }
};

plot::Series Line(const rig::CleatRun& r, double rig::CleatSample::*field, const char* label, const char* colour,
                  const Window& w) {
  plot::Series s;
  s.label = label;
  s.colour = colour;
  for (const rig::CleatSample& smp : r.samples) {
    if (!w.Shows(smp.x_m)) continue;
    s.x.push_back(smp.x_m);
    s.y.push_back(smp.*field);
  }
  return s;
}

std::string Plot(const std::vector<SpeedResult>& results, const std::string& subtitle) {
  plot::Figure f;
  f.title = "Cleat test: point and envelope contact";
  f.subtitle = subtitle;
  f.x_label = "wheel-centre x (m)";
  f.columns = 2;
  Window w;
  for (const SpeedResult& s : results) {
    w.Add(s.point);
    w.Add(s.envelope);
  }
  for (const SpeedResult& s : results) {
    char kmh[32];
    std::snprintf(kmh, sizeof kmh, "%g km/h", s.kmh);
    for (const auto& [field, name, unit] :
         {std::tuple{&rig::CleatSample::Fz_N, "vertical load F_z", "F_z (N)"},
          std::tuple{&rig::CleatSample::Fx_N, "longitudinal force F_x", "F_x (N)"}}) {
      plot::Panel p;
      p.title = std::string(name) + ", " + kmh;
      p.y_label = unit;
      p.series.push_back(Line(s.point, field, "point contact", "#d0402a", w));
      p.series.push_back(Line(s.envelope, field, "envelope contact", "#1f5fbf", w));
      f.panels.push_back(std::move(p));
    }
  }
  return plot::Render(f);
}

std::vector<Check> Judge(const std::vector<SpeedResult>& results, double rho_limit_m) {
  std::vector<Check> checks;
  char b[256];
  for (const SpeedResult& s : results) {
    const std::string at = " at " + FormatExact(s.kmh) + " km/h";
    const rig::CleatRun& p = s.point;
    const rig::CleatRun& e = s.envelope;
    std::snprintf(b, sizeof b, "point %s, envelope %s", p.finite && p.all_accepted ? "finite" : "NOT FINITE or rejected",
                  e.finite && e.all_accepted ? "finite" : "NOT FINITE or rejected");
    checks.push_back({"both finite" + at, p.finite && p.all_accepted && e.finite && e.all_accepted, b});
    std::snprintf(b, sizeof b, "envelope %.1f N, point %.1f N (static %.1f N)", e.peak_Fz_N, p.peak_Fz_N, p.static_Fz_N);
    checks.push_back({"envelope peak F_z lower" + at, e.peak_Fz_N < p.peak_Fz_N, b});
    std::snprintf(b, sizeof b, "envelope %.4f m, point %.4f m", e.rise_width_m, p.rise_width_m);
    checks.push_back({"envelope F_z rise longer" + at, e.rise_width_m > p.rise_width_m, b});
    // The point contact's tangent plane tilts with the obstacle's edge, and its penetration of
    // that plane is what the envelope exists to remove: reported, judged on the envelope only.
    std::snprintf(b, sizeof b, "envelope %.2f mm, limit R0/2 = %.1f mm (point contact, not judged: %.2f mm)",
                  1e3 * e.max_rho_m, 1e3 * rho_limit_m, 1e3 * p.max_rho_m);
    checks.push_back({"envelope penetration below R0/2" + at, e.max_rho_m < rho_limit_m, b});
  }
  return checks;
}

std::string Summary(const std::vector<SpeedResult>& results, const std::vector<Check>& checks, const Options& o,
                    const std::string& tyre, double load_N, double axle_z_m, double r0_m, bool all_pass) {
  char b[512];
  std::string m = "# rtire rig: cleat test\n\n";
  std::snprintf(b, sizeof b,
                "Tyre `%s`, road `%s` at y = %g m, dt = %g s. Wheel centre fixed at z = %.6f m (R0 = %.4f m, static "
                "deflection %.2f mm at the rated load %.1f N), rolling freely at omega = V / R_e.\n\n",
                tyre.c_str(), o.road.c_str(), o.y_m, o.dt_s, axle_z_m, r0_m, 1e3 * (r0_m - axle_z_m), load_N);
  m += b;
  m += std::string("**Result: ") + (all_pass ? "every check passed" : "A CHECK FAILED") + ".**\n\n";
  m += "F_z rise: the x travelled while F_z exceeds the static load by 10 % of the peak's rise.\n\n";
  m += "| speed (km/h) | point peak F_z (N) | envelope peak F_z (N) | point rise (m) | envelope rise (m) | "
       "point peak abs F_x (N) | envelope peak abs F_x (N) | csv |\n|---|---|---|---|---|---|---|---|\n";
  for (const SpeedResult& s : results) {
    std::snprintf(b, sizeof b, "| %g | %.1f | %.1f | %.4f | %.4f | %.1f | %.1f | [csv](cleat_%gkmh.csv) |\n", s.kmh,
                  s.point.peak_Fz_N, s.envelope.peak_Fz_N, s.point.rise_width_m, s.envelope.rise_width_m,
                  s.point.peak_abs_Fx_N, s.envelope.peak_abs_Fx_N, s.kmh);
    m += b;
  }
  m += "\n## Checks\n\n";
  m += rig::ChecksMarkdown(checks);
  m += "\n![cleat](cleat.svg)\n";
  return m;
}

}  // namespace

int RunRigCleat(int argc, char** argv) {
  Options o;
  if (const int status = ParseArgs(argc, argv, o); status >= 0) return status;
  LoadedTyre t;
  if (!LoadCommandTyre("rtire rig", o.tir, o.model, t)) return 2;
  crg::CrgRoad road;
  std::string error;
  if (!LoadGridRoad(o.road, false, road, error)) {
    std::cerr << "rtire rig: " << error << "\n";
    return 2;
  }
  roads::CamGeometry geo;
  if (!CamsFromTyre(t, geo, error)) {
    std::cerr << "rtire rig: " << error << "\n";
    return 2;
  }
  const auto point = std::make_unique<roads::ContactSetup>();  // ~15 kB each
  const auto envelope = std::make_unique<roads::ContactSetup>();
  if (roads::ConfigureContact(roads::ContactMethod::kPoint, geo, *point) != Status::kOk ||
      roads::ConfigureContact(roads::ContactMethod::kEnvelope, geo, *envelope) != Status::kOk) {
    std::cerr << "rtire rig: " << o.tir << ": the cam geometry is out of range\n";
    return 2;
  }
  const roads::GridRoad& g = road.grid();
  const roads::Road r = roads::MakeGridRoad(g);
  const double r0 = static_cast<double>(Geometry(t.model).R0_m);
  const double u0 = static_cast<double>(g.u_first_m), u1 = u0 + static_cast<double>(g.u_inc_m) * (g.n_u - 1);
  rig::CleatPath path;
  path.y_m = o.y_m;
  path.dt_s = o.dt_s;
  path.x_from_m = u0 + 1.5 * r0;  // the cams inside the road
  path.x_to_m = u1 - 1.5 * r0;
  Real start_z = 0;
  if (!(path.x_to_m > path.x_from_m + 0.1) ||
      !roads::RoadHeight(r, static_cast<Real>(path.x_from_m), static_cast<Real>(o.y_m), start_z)) {
    std::cerr << "rtire rig: " << o.road << ": too short for the wheel, or no height at y = " << o.y_m << "\n";
    return 2;
  }
  const double load_N = static_cast<double>(rig::DefaultMassKg(t.model)) * kGravity_mps2;
  if (!rig::StaticAxleHeight(t.model, load_N, static_cast<double>(start_z), path.axle_z_m)) {
    std::cerr << "rtire rig: " << o.tir << " does not carry " << load_N << " N within R0/2 of penetration\n";
    return 2;
  }
  std::vector<SpeedResult> results;
  for (const double kmh : o.speeds_kmh) {
    SpeedResult s;
    s.kmh = kmh;
    s.point = rig::RunCleat(t.model, *point, r, path, kmh / 3.6);
    s.envelope = rig::RunCleat(t.model, *envelope, r, path, kmh / 3.6);
    results.push_back(std::move(s));
  }
  const std::vector<Check> checks = Judge(results, 0.5 * r0);
  const bool all_pass = rig::AllPass(checks);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  bool written = !ec;
  char file[64];
  for (const SpeedResult& s : results) {
    std::snprintf(file, sizeof file, "/cleat_%gkmh.csv", s.kmh);
    written = written && WriteText(o.out + file, Csv(s));
  }
  written = written && WriteText(o.out + "/cleat.svg", Plot(results, t.name + " on " + o.road));
  written = written && WriteText(o.out + "/summary.md", Summary(results, checks, o, t.name, load_N, path.axle_z_m, r0, all_pass));
  if (!written) {
    std::cerr << "rtire rig: cannot write into " << o.out << "\n";
    return 2;
  }
  for (const SpeedResult& s : results)
    std::printf("cleat %g km/h: peak F_z point %.1f N, envelope %.1f N; rise point %.4f m, envelope %.4f m\n", s.kmh,
                s.point.peak_Fz_N, s.envelope.peak_Fz_N, s.point.rise_width_m, s.envelope.rise_width_m);
  for (const Check& c : checks)
    if (!c.pass) std::printf("FAIL %s: %s\n", c.name.c_str(), c.detail.c_str());
  std::printf("%s; wrote %s/summary.md\n", all_pass ? "every check passed" : "A CHECK FAILED", o.out.c_str());
  return all_pass ? 0 : 1;
}

}  // namespace rtire::tools
