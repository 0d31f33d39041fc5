// rtire rig --scenario ring-modes | cleat-drum | brake-judder: the rigid ring's scenarios
// (docs/comfort.md). Each writes its CSVs, one SVG and summary.md with the checks.
#include "rtire/rig_ring.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "plot/svg.h"
#include "rig/checks.h"
#include "rig/ring_rig.h"
#include "roads/road_inputs.h"
#include "rtire/cli_parse.h"
#include "rtire/csv_io.h"
#include "rtire/tire.h"
#include "rtire/tyre_source.h"

namespace rtire::tools {
namespace {

struct Options {
  std::string tir = "builtin:swift_car";
  std::string model, scenario, road = "builtin:cleat_10x50", out = "rig-out";
  std::vector<double> speeds_mps{2, 10, 20};
  double dt_s = 0.0005;
};

int ParseArgs(int argc, char** argv, Options& o) {
  CLI::App app{
      "rtire rig --scenario ring-modes|cleat-drum|brake-judder: the rigid ring (docs/comfort.md).\n"
      "ring-modes: the rim held at the loaded height of F_z = FNOMIN on the flat, at standstill and\n"
      "rolling at 10 m/s, the belt displaced; ring-modes_standstill.csv, ring-modes_rolling.csv,\n"
      "ring-modes.svg (spectra, peaks marked beside the closed forms). Checks: finite; the\n"
      "standstill vertical and fore-aft/wind-up peaks within 3 % of the spec's closed forms.\n"
      "cleat-drum: the rim at the same height over the cleat at each --speed, point vs envelope,\n"
      "relaxation vs ring; cleat-drum_<V>mps.csv, cleat-drum.svg. Checks: finite; the peak F_z of\n"
      "ring + envelope below point + relaxation at every speed.\n"
      "brake-judder: a brake torque 200 + 50 sin(2 pi f t) N m, f 5-60 Hz, on a wheel rolling at\n"
      "20 m/s, its spin integrated with IYY - BELT_IYY (ring) or IYY (relaxation), the F_x transfer;\n"
      "brake-judder.csv, brake-judder.svg. Checks: finite; at 5 Hz the ring's transfer is the\n"
      "relaxation tyre's within 5 %; its peak within 3 % of the rim + belt + tread linear model's.\n"
      "Exit status: 0 every check passed, 1 a check failed, 2 bad usage or input.",
      "rtire rig --scenario ring-modes"};
  app.add_option("--scenario", o.scenario, "ring-modes, cleat-drum or brake-judder")
      ->required()
      ->check(CLI::IsMember({"ring-modes", "cleat-drum", "brake-judder"}));
  app.add_option("--tir", o.tir, "tyre property file or builtin:NAME")->capture_default_str();
  app.add_option("--model", o.model, "force the law (default: detected from the file)");
  app.add_option("--road", o.road, "cleat-drum: FILE.crg or builtin:NAME")->capture_default_str();
  app.add_option("--speed", o.speeds_mps, "cleat-drum: speeds, m/s")->capture_default_str()->check(CLI::Range(0.5, 60.0));
  app.add_option("--out", o.out, "output directory")->capture_default_str();
  app.add_option("--dt", o.dt_s, "fixed step, s")->capture_default_str()->check(CLI::Range(1e-5, 0.002));
  return ParseCommandLine(app, "rtire rig", argc, argv);
}

using rig::Check;
using rig::WriteText;

std::string AxleCsv(const std::vector<rig::AxleSample>& s) {
  std::string c = "t_s,fx_N,fy_N,fz_N,mx_Nm,my_Nm,mz_Nm\n";
  for (const rig::AxleSample& a : s)
    c += FormatExact(a.t_s) + "," + FormatExact(a.fx_N) + "," + FormatExact(a.fy_N) + "," + FormatExact(a.fz_N) + "," +
         FormatExact(a.mx_Nm) + "," + FormatExact(a.my_Nm) + "," + FormatExact(a.mz_Nm) + "\n";
  return c;
}

std::vector<double> Column(const std::vector<rig::AxleSample>& s, double rig::AxleSample::*field) {
  std::vector<double> v;
  v.reserve(s.size());
  for (const rig::AxleSample& a : s) v.push_back(a.*field);
  return v;
}

plot::Series Line(std::vector<double> x, std::vector<double> y, const char* label, const char* colour) {
  plot::Series s;
  s.label = label;
  s.colour = colour;
  s.x = std::move(x);
  s.y = std::move(y);
  return s;
}

std::string Format(const char* fmt, double a, double b, double c) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

struct Common {
  LoadedTyre tyre;
  RingPrepared ring;
  double h_ring_m = 0, h_relax_m = 0, Fz_N = 0;
};

bool Prepare(const Options& o, Common& c) {
  if (!LoadCommandTyre("rtire rig", o.tir, o.model, c.tyre)) return false;
  Tire t;
  TireConfig cfg;
  cfg.ring = RingMode::kOn;
  if (t.Configure(c.tyre.model, cfg, Dt{static_cast<std::int64_t>(std::llround(o.dt_s * 1e9))}) != Status::kOk) {
    std::cerr << "rtire rig: " << o.tir << ": the rigid ring does not configure at dt = " << o.dt_s
              << " s (rtire tir check says why)\n";
    return false;
  }
  c.ring = t.ring();
  const ModelGeometry g = Geometry(c.tyre.model);
  c.Fz_N = g.Fz_rated_N > 0 ? static_cast<double>(g.Fz_rated_N) : 4000.0;
  if (!rig::LoadedHeight(c.tyre.model, c.ring, c.Fz_N, c.h_ring_m) ||
      !rig::LoadedHeight(c.tyre.model, RingPrepared{}, c.Fz_N, c.h_relax_m)) {
    std::cerr << "rtire rig: " << o.tir << " does not carry " << c.Fz_N << " N within R0/2\n";
    return false;
  }
  return true;
}

// The spec's closed forms at the belt's loaded radius (the rim's height plus the sidewall's
// static deflection F_z/c_bz).
RingLoadedModes StandstillModes(const Common& c) {
  return LoadedStandstillModes(c.ring, static_cast<Real>(c.h_ring_m + c.Fz_N / static_cast<double>(c.ring.c_bz)));
}

std::vector<double> Grid(double lo, double hi, double step) {
  std::vector<double> f;
  for (double x = lo; x <= hi + 1e-9; x += step) f.push_back(x);
  return f;
}

int Finish(const Options& o, const std::string& title, const std::vector<Check>& checks, const std::string& body) {
  const bool all = rig::AllPass(checks);
  std::string m = "# rtire rig: " + title + "\n\n" + body + "\n**Result: " +
                  (all ? std::string("every check passed") : std::string("A CHECK FAILED")) + ".**\n\n## Checks\n\n";
  m += rig::ChecksMarkdown(checks);
  m += "\n![" + o.scenario + "](" + o.scenario + ".svg)\n";
  if (!WriteText(o.out + "/summary.md", m)) {
    std::cerr << "rtire rig: cannot write into " << o.out << "\n";
    return 2;
  }
  for (const Check& c : checks) std::printf("%s %s: %s\n", c.pass ? "pass" : "FAIL", c.name.c_str(), c.detail.c_str());
  std::printf("%s; wrote %s/summary.md\n", all ? "every check passed" : "A CHECK FAILED", o.out.c_str());
  return all ? 0 : 1;
}

int RingModes(const Options& o, const Common& c) {
  const RingLoadedModes cf = StandstillModes(c);
  const std::vector<double> f = Grid(5, 150, 0.25);
  std::vector<Check> checks;
  plot::Figure fig;
  fig.title = "Rigid ring: spectra of the axle forces after a belt displacement";
  fig.subtitle = c.tyre.name + ", rim at the loaded height of F_z = " + FormatExact(c.Fz_N) + " N";
  fig.x_label = "frequency (Hz)";
  fig.columns = 2;
  std::string body = "Tyre `" + c.tyre.name + "`, dt = " + FormatExact(o.dt_s) + " s, rim at z = " +
                     FormatExact(c.h_ring_m) + " m over the flat (F_z = FNOMIN = " + FormatExact(c.Fz_N) +
                     " N at rest).\n\n| case | channel | closed form (Hz) | spectral peak (Hz) |\n|---|---|---|---|\n";
  for (const bool rolling : {false, true}) {
    bool ok = true;
    const RingState kick = rig::ModesKick(c.ring, c.h_ring_m + c.Fz_N / static_cast<double>(c.ring.c_bz));
    const auto s = rig::RingModesRun(c.tyre.model, c.h_ring_m, rolling ? 10.0 : 0.0, o.dt_s, 1.5, 1.0, kick, ok);
    const std::string name = rolling ? "rolling" : "standstill";
    if (!WriteText(o.out + "/ring-modes_" + name + ".csv", AxleCsv(s))) return 2;
    checks.push_back({"finite and accepted, " + name, ok, ok ? "yes" : "a step was rejected or not finite"});
    struct Channel {
      const char* label;
      double rig::AxleSample::*field;
      std::vector<double> expected;
    };
    const Channel channels[] = {{"fz_N", &rig::AxleSample::fz_N, {static_cast<double>(cf.vertical_Hz)}},
                                {"fx_N", &rig::AxleSample::fx_N,
                                 {static_cast<double>(cf.fore_aft_low_Hz), static_cast<double>(cf.fore_aft_high_Hz)}}};
    for (const Channel& ch : channels) {
      const std::vector<double> a = rig::Spectrum(Column(s, ch.field), o.dt_s, f);
      plot::Panel p;
      p.title = std::string(ch.label) + " spectrum, " + name;
      p.y_label = "amplitude (N)";
      p.series.push_back(Line(f, a, "spectrum", "#1f5fbf"));
      const double top = *std::max_element(a.begin(), a.end());
      for (const double e : ch.expected) {
        const double peak = rig::PeakIn(a, f, 0.85 * e, 1.15 * e);
        plot::Series mark = Line({e, e}, {0, top}, "closed form (standstill)", "#808080");
        mark.dashed = true;
        p.series.push_back(mark);
        const auto k = static_cast<std::size_t>(std::lower_bound(f.begin(), f.end(), peak) - f.begin());
        plot::Series at = Line({peak}, {k < a.size() ? a[k] : 0.0}, "peak", "#d0402a");
        at.markers = true;
        p.series.push_back(at);
        body += "| " + name + " | " + ch.label + " | " + Format("%.2f | %.2f |", e, peak, 0) + "\n";
        if (!rolling)
          checks.push_back({std::string("standstill ") + ch.label + " peak within 3 % of the closed form",
                            std::abs(peak / e - 1) < 0.03, Format("peak %.2f Hz, closed form %.2f Hz", peak, e, 0)});
      }
      fig.panels.push_back(std::move(p));
    }
  }
  if (!WriteText(o.out + "/ring-modes.svg", plot::Render(fig))) return 2;
  return Finish(o, "ring-modes", checks, body);
}

int CleatDrum(const Options& o, const Common& c) {
  crg::CrgRoad road;
  std::string error;
  roads::CamGeometry geo;
  if (!LoadGridRoad(o.road, false, road, error) || !CamsFromTyre(c.tyre, geo, error)) {
    std::cerr << "rtire rig: " << error << "\n";
    return 2;
  }
  const auto point = std::make_unique<roads::ContactSetup>();
  const auto envelope = std::make_unique<roads::ContactSetup>();
  if (roads::ConfigureContact(roads::ContactMethod::kPoint, geo, *point) != Status::kOk ||
      roads::ConfigureContact(roads::ContactMethod::kEnvelope, geo, *envelope) != Status::kOk) {
    std::cerr << "rtire rig: " << o.tir << ": the cam geometry is out of range\n";
    return 2;
  }
  const roads::GridRoad& g = road.grid();
  const roads::Road r = roads::MakeGridRoad(g);
  const double r0 = static_cast<double>(Geometry(c.tyre.model).R0_m);
  const double u0 = static_cast<double>(g.u_first_m), u1 = u0 + static_cast<double>(g.u_inc_m) * (g.n_u - 1);
  const double x_from = u0 + 1.5 * r0, x_to = u1 - 1.5 * r0;
  std::vector<Check> checks;
  plot::Figure fig;
  fig.title = "Cleat on a drum: axle forces, point vs envelope, relaxation vs ring";
  fig.subtitle = c.tyre.name + " on " + o.road;
  fig.x_label = "wheel-centre x (m)";
  fig.columns = 2;
  std::string body = "Tyre `" + c.tyre.name + "`, road `" + o.road + "`, dt = " + FormatExact(o.dt_s) +
                     " s. Axle height of F_z = " + FormatExact(c.Fz_N) + " N at rest: " + FormatExact(c.h_relax_m) +
                     " m (relaxation), " + FormatExact(c.h_ring_m) +
                     " m (ring). Peaks: largest F_z and largest |F_x - F_x(start)| at the axle.\n\n"
                     "| speed (m/s) | run | peak F_z (N) | peak dF_x (N) |\n|---|---|---|---|\n";
  struct Run {
    const char* name;
    RingMode mode;
    const roads::ContactSetup* setup;
    const char* colour;
  };
  const Run runs[] = {{"point + relaxation", RingMode::kOff, point.get(), "#d0402a"},
                      {"envelope + relaxation", RingMode::kOff, envelope.get(), "#e0a020"},
                      {"point + ring", RingMode::kOn, point.get(), "#208040"},
                      {"envelope + ring", RingMode::kOn, envelope.get(), "#1f5fbf"}};
  for (const double v : o.speeds_mps) {
    std::vector<std::vector<rig::AxleSample>> res;
    double peak_fz[4] = {0, 0, 0, 0};
    bool finite = true;
    for (std::size_t k = 0; k < 4; ++k) {
      bool ok = true;
      const double h = runs[k].mode == RingMode::kOn ? c.h_ring_m : c.h_relax_m;
      res.push_back(rig::CleatDrumRun(c.tyre.model, runs[k].mode, *runs[k].setup, r, h, x_from, x_to, v, o.dt_s, ok));
      finite = finite && ok && !res.back().empty();
      double dfx = 0;
      for (const rig::AxleSample& a : res.back()) {
        peak_fz[k] = std::max(peak_fz[k], a.fz_N);
        dfx = std::max(dfx, std::abs(a.fx_N - res.back().front().fx_N));
      }
      body += "| " + FormatExact(v) + " | " + runs[k].name + " | " + Format("%.1f | %.1f |", peak_fz[k], dfx, 0) + "\n";
    }
    const std::string at = " at " + FormatExact(v) + " m/s";
    checks.push_back({"every run finite and accepted" + at, finite, finite ? "yes" : "a step was rejected or not finite"});
    checks.push_back({"ring + envelope peak F_z below point + relaxation" + at, finite && peak_fz[3] < peak_fz[0],
                      Format("%.1f N < %.1f N", peak_fz[3], peak_fz[0], 0)});
    std::string csv = "t_s,x_m";
    for (const Run& run : runs) {
      std::string n = run.name;  // "point + relaxation" -> "point_relaxation"
      n.replace(n.find(" + "), 3, "_");
      csv += ",fz_" + n + "_N,fx_" + n + "_N";
    }
    csv += "\n";
    std::size_t n = res[0].size();
    for (const auto& rr : res) n = std::min(n, rr.size());
    for (std::size_t i = 0; i < n; ++i) {
      csv += FormatExact(res[0][i].t_s) + "," + FormatExact(res[0][i].x_m);
      for (const auto& rr : res) csv += "," + FormatExact(rr[i].fz_N) + "," + FormatExact(rr[i].fx_N);
      csv += "\n";
    }
    if (!WriteText(o.out + "/cleat-drum_" + FormatExact(v) + "mps.csv", csv)) return 2;
    for (const auto& [field, quantity] : {std::pair{&rig::AxleSample::fz_N, "F_z"}, std::pair{&rig::AxleSample::fx_N, "F_x"}}) {
      plot::Panel p;
      p.title = std::string(quantity) + " at the axle, " + FormatExact(v) + " m/s";
      p.y_label = std::string(quantity) + " (N)";
      // the window: 0.6 m either side of the point + relaxation run's peak F_z (the obstacle)
      double x_peak = 0, fz_max = -1;
      for (const rig::AxleSample& a : res[0])
        if (a.fz_N > fz_max) {
          fz_max = a.fz_N;
          x_peak = a.x_m;
        }
      for (std::size_t k = 0; k < 4; ++k) {
        std::vector<double> x, y;
        for (const rig::AxleSample& a : res[k])
          if (std::abs(a.x_m - x_peak) < 0.6) {
            x.push_back(a.x_m);
            y.push_back(a.*field);
          }
        p.series.push_back(Line(x, y, runs[k].name, runs[k].colour));
      }
      fig.panels.push_back(std::move(p));
    }
  }
  if (!WriteText(o.out + "/cleat-drum.svg", plot::Render(fig))) return 2;
  return Finish(o, "cleat-drum", checks, body);
}

// The brake-judder check's bound on the peak's frequency against the linear model: the rig's
// 2.5 Hz grid interpolated, the law's non-linearity at a 50 N m torque amplitude and the
// integrator's frequency error, well inside it at 0.5 ms and 1 ms (docs/comfort.md).
constexpr double kJudderPeakBound = 0.03;

int BrakeJudder(const Options& o, const Common& c) {
  const std::vector<double> f = Grid(5, 60, 2.5);
  bool ok_ring = true, ok_relax = true;
  const double I_rim_ring = rig::RimSpinInertia(c.tyre.model, c.ring);
  const double I_wheel = rig::RimSpinInertia(c.tyre.model, RingPrepared{});
  if (!(I_rim_ring > 0)) {
    std::cerr << "rtire rig: " << o.tir << ": IYY " << I_wheel << " kg m^2 is not above BELT_IYY "
              << static_cast<double>(c.ring.Iyy_kgm2) << " kg m^2: no rim left to spin\n";
    return 2;
  }
  const auto ring =
      rig::BrakeJudderTransfer(c.tyre.model, RingMode::kOn, c.h_ring_m, 20, I_rim_ring, 200, 50, f, o.dt_s, ok_ring);
  const auto relax =
      rig::BrakeJudderTransfer(c.tyre.model, RingMode::kOff, c.h_relax_m, 20, I_wheel, 200, 50, f, o.dt_s, ok_relax);
  const rig::JudderModel jm = rig::JudderModelOf(c.tyre.model, c.ring, c.Fz_N, c.h_ring_m, 20, I_rim_ring);
  const double f_model = rig::JudderPeak(jm, f.front(), f.back());
  const double f_peak = rig::InterpolatedPeak(f, ring);
  std::vector<double> model;
  for (const double fk : f) model.push_back(rig::JudderGain(jm, fk));
  std::string csv = "f_Hz,ring_N_per_Nm,relaxation_N_per_Nm,ring_model_N_per_Nm\n";
  for (std::size_t k = 0; k < f.size() && k < ring.size() && k < relax.size(); ++k)
    csv += FormatExact(f[k]) + "," + FormatExact(ring[k]) + "," + FormatExact(relax[k]) + "," + FormatExact(model[k]) +
           "\n";
  if (!WriteText(o.out + "/brake-judder.csv", csv)) return 2;
  const double top = std::max(*std::max_element(model.begin(), model.end()),
                              ring.empty() ? 0.0 : *std::max_element(ring.begin(), ring.end()));
  plot::Figure fig;
  fig.title = "Brake judder: F_x per brake-torque amplitude";
  fig.subtitle = c.tyre.name + ", 20 m/s, brake torque 200 + 50 sin(2 pi f t) N m";
  fig.x_label = "frequency (Hz)";
  fig.columns = 1;
  plot::Panel p;
  p.title = "F_x transfer";
  p.y_label = "|F_x| / |T| (N/(N m))";
  p.series.push_back(Line(f, ring, "rigid ring", "#1f5fbf"));
  p.series.push_back(Line(f, model, "rigid ring, linear model", "#208040"));
  p.series.push_back(Line(f, relax, "relaxation", "#d0402a"));
  plot::Series mark = Line({f_model, f_model}, {0, top}, "linear model's peak", "#808080");
  mark.dashed = true;
  p.series.push_back(mark);
  fig.panels.push_back(std::move(p));
  if (!WriteText(o.out + "/brake-judder.svg", plot::Render(fig))) return 2;
  std::vector<Check> checks;
  checks.push_back({"both runs finite and accepted", ok_ring && ok_relax, ok_ring && ok_relax ? "yes" : "no"});
  const bool low = !ring.empty() && !relax.empty();
  checks.push_back({"below the belt's modes (5 Hz) the ring's transfer is the relaxation tyre's within 5 %",
                    low && std::abs(ring.front() / relax.front() - 1) < 0.05,
                    low ? Format("%.3f vs %.3f N/(N m)", ring.front(), relax.front(), 0) : std::string("no data")});
  checks.push_back({"the ring's transfer peaks within 3 % of the rim + belt + tread model's peak",
                    low && std::abs(f_peak / f_model - 1) < kJudderPeakBound,
                    Format("%.2f Hz vs %.2f Hz", f_peak, f_model, 0)});
  const std::string body =
      "Tyre `" + c.tyre.name + "`, dt = " + FormatExact(o.dt_s) + " s, rim at z = " + FormatExact(c.h_ring_m) +
      " m (ring) / " + FormatExact(c.h_relax_m) + " m (relaxation), its spin integrated with " +
      Format("%.3f kg m^2 (IYY - BELT_IYY) on the ring, %.3f kg m^2 (IYY) on the relaxation tyre. ", I_rim_ring,
             I_wheel, 0) +
      "Table: brake-judder.csv. " +
      Format("The ring's transfer peaks at %.2f Hz (parabola through the grid's largest value); the linear rim + "
             "belt + tread model (docs/comfort.md) peaks at %.2f Hz. ",
             f_peak, f_model, 0) +
      "The belt's inertia loads the rim through the wind-up sidewall: the mode is the wheel (rim and belt) turning "
      "on the tread's residual spring in series with the sidewalls, damped by the patch's slip.\n";
  return Finish(o, "brake-judder", checks, body);
}

}  // namespace

int RunRigRing(int argc, char** argv) {
  Options o;
  if (const int status = ParseArgs(argc, argv, o); status >= 0) return status;
  Common c;
  if (!Prepare(o, c)) return 2;
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) {
    std::cerr << "rtire rig: cannot create " << o.out << "\n";
    return 2;
  }
  if (o.scenario == "ring-modes") return RingModes(o, c);
  if (o.scenario == "cleat-drum") return CleatDrum(o, c);
  return BrakeJudder(o, c);
}

}  // namespace rtire::tools
