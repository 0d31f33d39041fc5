#include "report/curves.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rtire::report {
namespace {

constexpr double kAlphaPlotDeg = 15;   // F_y, M_z plots: alpha in [-15, 15] deg
constexpr double kKappaPlot = 0.5;     // F_x plot: kappa in [-0.5, 0.5]
constexpr int kPlotSamples = 241;
constexpr int kLoadSweepSamples = 15;  // F_z sweeps of the stiffness and friction plots
constexpr double kEllipseKappas[] = {-0.2, -0.1, -0.05, 0.0, 0.05, 0.1, 0.2};

const char* const kLoadColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
                                    "#e377c2", "#17becf"};
const char* const kTyreDashes[] = {"", "7,4", "2,2", "9,3,2,3"};

// n samples of [lo, hi].
std::vector<double> Linspace(double lo, double hi, int n) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v[static_cast<std::size_t>(i)] = lo + (hi - lo) * i / (n - 1);
  return v;
}

LoadCurves CurvesAtLoad(const Model& m, const Conditions& c, double Fz_N, double camber_rad) {
  LoadCurves r;
  r.Fz_N = Fz_N;
  for (const double a_deg : Linspace(-kAlphaPlotDeg, kAlphaPlotDeg, kPlotSamples)) {
    const double a = a_deg * kRadPerDeg;
    const ForceOutput f = SteadyState(m, c, Fz_N, 0, a, 0);
    r.fy_alpha.x.push_back(a_deg);
    r.fy_alpha.y.push_back(f.Fy_N);
    r.fy_alpha_camber.x.push_back(a_deg);
    r.fy_alpha_camber.y.push_back(SteadyState(m, c, Fz_N, 0, a, camber_rad).Fy_N);
    r.mz_alpha.x.push_back(a_deg);
    r.mz_alpha.y.push_back(f.Mz_Nm);
    if (a_deg > 0 && std::abs(f.Fy_N) > 1e-3 * Fz_N) {
      r.trail_alpha.x.push_back(a_deg);
      r.trail_alpha.y.push_back(-f.Mz_Nm / f.Fy_N * 1e3);
    }
  }
  for (const double k : Linspace(-kKappaPlot, kKappaPlot, kPlotSamples)) {
    r.fx_kappa.x.push_back(k);
    r.fx_kappa.y.push_back(SteadyState(m, c, Fz_N, k, 0, 0).Fx_N);
  }
  return r;
}

EllipseCurve Ellipse(const Model& m, const Conditions& c, double Fz_N, double kappa) {
  EllipseCurve e;
  e.kappa = kappa;
  for (const double a_deg : Linspace(-kAlphaPlotDeg, kAlphaPlotDeg, kPlotSamples)) {
    const ForceOutput f = SteadyState(m, c, Fz_N, kappa, a_deg * kRadPerDeg, 0);
    e.fx_fy.x.push_back(f.Fy_N);
    e.fx_fy.y.push_back(f.Fx_N);
  }
  return e;
}

void LoadSweeps(const Model& m, const Conditions& c, double Fz_lo_N, double Fz_hi_N, TyreCurves& t) {
  for (const double Fz : Linspace(Fz_lo_N, Fz_hi_N, kLoadSweepSamples)) {
    const double Ca_Npdeg = CorneringStiffness(m, c, Fz).v * kRadPerDeg;
    t.Calpha_Fz.x.push_back(Fz);
    t.Calpha_Fz.y.push_back(Ca_Npdeg);
    t.CS_Fz.x.push_back(Fz);
    t.CS_Fz.y.push_back(Ca_Npdeg / Fz);
    const FrictionPeak px = PeakMuX(m, c, Fz), py = PeakMuY(m, c, Fz);
    if (px.mu.source == Source::kSearch) {
      t.mux_Fz.x.push_back(Fz);
      t.mux_Fz.y.push_back(px.mu.v);
    }
    if (py.mu.source == Source::kSearch) {
      t.muy_Fz.x.push_back(Fz);
      t.muy_Fz.y.push_back(py.mu.v);
    }
  }
}

Curve LoadDeflection(const Model& m, const Conditions& c, double Fz_hi_N) {
  Curve r;
  SlipInput in;
  in.vx_mps = c.vx_mps;
  const double rho_max = DeflectionAtLoad(m, c, Fz_hi_N);
  for (const double rho : Linspace(0, rho_max, 101)) {
    in.Fz_N = VerticalForce(m, rho, 0, in);
    r.x.push_back(rho * 1e3);
    r.y.push_back(in.Fz_N);
  }
  return r;
}

std::string Format(const char* fmt, double v) {
  char b[64];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

plot::Series Line(const Curve& c, std::string label, const char* colour, std::size_t tyre) {
  plot::Series s;
  s.label = std::move(label);
  s.colour = colour;
  s.dash = kTyreDashes[tyre % 4];
  s.x = c.x;
  s.y = c.y;
  return s;
}

// One series per tyre and load of the curve `member`.
plot::Panel PerLoadPanel(const std::vector<TyreCurves>& tyres, Curve LoadCurves::*member,
                             std::string title, std::string y_label) {
  plot::Panel p{std::move(title), std::move(y_label), {}};
  for (std::size_t t = 0; t < tyres.size(); ++t)
    for (std::size_t i = 0; i < tyres[t].loads.size(); ++i) {
      const LoadCurves& l = tyres[t].loads[i];
      const std::string label = tyres[t].name + " " + Format("%.0f N", l.Fz_N);
      p.series.push_back(Line(l.*member, label, kLoadColours[i % 8], t));
    }
  return p;
}

// One series per tyre of the F_z curve `member`.
plot::Panel PerTyrePanel(const std::vector<TyreCurves>& tyres, Curve TyreCurves::*member,
                             std::string title, std::string y_label) {
  plot::Panel p{std::move(title), std::move(y_label), {}};
  for (std::size_t t = 0; t < tyres.size(); ++t)
    p.series.push_back(Line(tyres[t].*member, tyres[t].name, kLoadColours[t % 8], t));
  return p;
}

std::string TyreNames(const std::vector<TyreCurves>& tyres) {
  std::string s;
  for (std::size_t t = 0; t < tyres.size(); ++t) {
    s += (t == 0 ? "" : ", ") + tyres[t].name;
    if (tyres.size() > 1) s += t == 0 ? " (solid)" : t == 1 ? " (dashed)" : t == 2 ? " (dotted)" : " (dash-dot)";
  }
  return s;
}

plot::Figure MakeFigure(std::string title, const std::vector<TyreCurves>& tyres, std::string x_label,
                            std::string note, std::vector<plot::Panel> panels) {
  plot::Figure f;
  f.title = std::move(title);
  f.subtitle = TyreNames(tyres) + "; steady state, forward running, ISO-W" + note;
  f.x_label = std::move(x_label);
  f.columns = static_cast<int>(std::min<std::size_t>(2, panels.size()));
  f.panel_width_px = panels.size() == 1 ? 640 : 460;
  f.panel_height_px = 320;
  f.panels = std::move(panels);
  return f;
}

plot::Figure EllipseFigure(const std::vector<TyreCurves>& tyres) {
  plot::Panel p{"F_x vs F_y, α swept ±15°, at each κ", "F_x (N)", {}};
  for (std::size_t t = 0; t < tyres.size(); ++t)
    for (std::size_t i = 0; i < tyres[t].ellipse.size(); ++i) {
      const EllipseCurve& e = tyres[t].ellipse[i];
      p.series.push_back(Line(e.fx_fy, Format("κ = %.2f", e.kappa), kLoadColours[i % 8], t));
      p.series.back().in_legend = t == 0;  // the colours are the same kappas for every tyre
    }
  std::string at = " at the nominal load";
  for (std::size_t t = 0; t < tyres.size(); ++t)
    at += (t == 0 ? " (" : ", ") + tyres[t].name + Format(" %.0f N", tyres[t].ellipse_Fz_N) + (t + 1 == tyres.size() ? ")" : "");
  return MakeFigure("Combined slip: friction ellipse", tyres, "F_y (N)", at, {p});
}

}  // namespace

TyreCurves ComputeCurves(const std::string& name, const Model& m, const Conditions& c,
                         const std::vector<double>& loads, double Fz_nom_N, double camber_rad) {
  TyreCurves t;
  t.name = name;
  t.camber_rad = camber_rad;
  t.ellipse_Fz_N = Fz_nom_N;
  for (const double Fz : loads) t.loads.push_back(CurvesAtLoad(m, c, Fz, camber_rad));
  for (const double k : kEllipseKappas) t.ellipse.push_back(Ellipse(m, c, Fz_nom_N, k));
  // F_z sweeps: 0.25 to 2 x nominal, stretched to the largest load asked for.
  const double Fz_max = loads.empty() ? Fz_nom_N : *std::max_element(loads.begin(), loads.end());
  const double Fz_hi = std::max(2 * Fz_nom_N, Fz_max);
  LoadSweeps(m, c, 0.25 * Fz_nom_N, Fz_hi, t);
  t.Fz_defl = LoadDeflection(m, c, Fz_hi);
  return t;
}

std::vector<NamedFigure> BuildFigures(const std::vector<TyreCurves>& tyres) {
  using plot::Panel;
  const double camber_deg = tyres.empty() ? 0.0 : tyres[0].camber_rad / kRadPerDeg;
  const std::string camber = Format("F_y at γ = %.1f°", camber_deg);
  std::vector<NamedFigure> figs;
  figs.push_back({"fy_alpha.svg", MakeFigure("Lateral force F_y(α)", tyres, "slip angle α (deg)", "",
      {PerLoadPanel(tyres, &LoadCurves::fy_alpha, "F_y at γ = 0", "F_y (N)"),
       PerLoadPanel(tyres, &LoadCurves::fy_alpha_camber, camber, "F_y (N)")})});
  figs.push_back({"fx_kappa.svg", MakeFigure("Longitudinal force F_x(κ)", tyres, "longitudinal slip κ (-)", "",
      {PerLoadPanel(tyres, &LoadCurves::fx_kappa, "F_x at α = 0, γ = 0", "F_x (N)")})});
  figs.push_back({"mz_alpha.svg", MakeFigure("Aligning moment M_z(α) and pneumatic trail t(α)", tyres,
      "slip angle α (deg)", "",
      {PerLoadPanel(tyres, &LoadCurves::mz_alpha, "M_z at γ = 0", "M_z (N m)"),
       PerLoadPanel(tyres, &LoadCurves::trail_alpha, "t = -M_z/F_y", "t (mm)")})});
  figs.push_back({"friction_ellipse.svg", EllipseFigure(tyres)});
  figs.push_back({"cornering_stiffness.svg", MakeFigure("Cornering stiffness vs load", tyres, "F_z (N)", "",
      {PerTyrePanel(tyres, &TyreCurves::Calpha_Fz, "C_α", "C_α (N/deg)"),
       PerTyrePanel(tyres, &TyreCurves::CS_Fz, "CS = C_α/F_z", "CS (1/deg)")})});
  figs.push_back({"peak_friction.svg", MakeFigure("Peak friction vs load", tyres, "F_z (N)",
      " (loads without a peak below κ = 1, α = 30° are left out)",
      {PerTyrePanel(tyres, &TyreCurves::mux_Fz, "peak μ_x (driving)", "μ_x (-)"),
       PerTyrePanel(tyres, &TyreCurves::muy_Fz, "peak μ_y", "μ_y (-)")})});
  figs.push_back({"vertical.svg", MakeFigure("Vertical load vs deflection", tyres, "deflection ρ (mm)",
      " (rtire::VerticalForce, zero rate)",
      {PerTyrePanel(tyres, &TyreCurves::Fz_defl, "F_z(ρ)", "F_z (N)")})});
  return figs;
}

}  // namespace rtire::report
