#include "fit/fit_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace rtire::fit {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

struct Table {
  std::vector<std::string> head;
  std::vector<std::vector<std::string>> rows;
};

std::string Fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
std::string Sig(double v) { return std::isfinite(v) ? Fmt("%.5g", v) : "n/a"; }

std::string Md(const Table& t) {
  std::string o = "|";
  for (const std::string& h : t.head) o += " " + h + " |";
  o += "\n|";
  for (std::size_t i = 0; i < t.head.size(); ++i) o += "---|";
  o += "\n";
  for (const auto& r : t.rows) {
    o += "|";
    for (const std::string& c : r) o += " " + c + " |";
    o += "\n";
  }
  return o + "\n";
}

std::string Esc(const std::string& s) {
  std::string o;
  for (const char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

std::string Html(const Table& t) {
  std::string o = "<table><tr>";
  for (const std::string& h : t.head) o += "<th>" + Esc(h) + "</th>";
  o += "</tr>\n";
  for (const auto& r : t.rows) {
    o += "<tr>";
    for (const std::string& c : r) o += "<td>" + Esc(c) + "</td>";
    o += "</tr>\n";
  }
  return o + "</table>\n";
}

// Both documents built side by side from the same pieces.
struct Doc {
  std::string md, html;
  void H(int level, const std::string& s) {
    md += std::string(static_cast<std::size_t>(level), '#') + " " + s + "\n\n";
    html += "<h" + std::to_string(level) + ">" + Esc(s) + "</h" + std::to_string(level) + ">\n";
  }
  void P(const std::string& s) {
    md += s + "\n\n";
    html += "<p>" + Esc(s) + "</p>\n";
  }
  void List(const std::vector<std::string>& items) {
    if (items.empty()) return;
    html += "<ul>";
    for (const std::string& s : items) {
      md += "- " + s + "\n";
      html += "<li>" + Esc(s) + "</li>";
    }
    md += "\n";
    html += "</ul>\n";
  }
  void T(const Table& t) {
    md += Md(t);
    html += Html(t);
  }
};

// Sample indices of one bin with one sweep kind, sorted by the sweep's slip.
std::vector<std::size_t> SweepIndices(const Prepared& d, const BinSummary& b, std::uint8_t kind, int alpha_level) {
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < d.samples.size(); ++i)
    if (d.load.of_sample[i] == b.load && d.camber.of_sample[i] == b.camber && d.pressure.of_sample[i] == b.pressure &&
        (d.kind[i] & kind) && (alpha_level < 0 || d.combined_alpha.of_sample[i] == alpha_level))
      idx.push_back(i);
  const bool by_alpha = kind == kPureLateral;
  std::sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t c) {
    return by_alpha ? d.samples[a].alpha_rad < d.samples[c].alpha_rad : d.samples[a].kappa < d.samples[c].kappa;
  });
  return idx;
}

const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2", "#17becf"};

void AddOverlay(const Model& m, const Prepared& d, const std::vector<std::size_t>& idx, bool x_alpha, Channel c,
                const std::string& label, const char* colour, plot::Panel& panel, bool legend) {
  plot::Series data, fit;
  data.label = label + " data";
  fit.label = label + " fit";
  data.colour = fit.colour = colour;
  data.markers = true;
  data.in_legend = fit.in_legend = legend;
  for (const std::size_t i : idx) {
    const Sample& s = d.samples[i];
    if (!(s.measured & c)) continue;
    const double x = x_alpha ? s.alpha_rad * kRadToDeg : s.kappa;
    data.x.push_back(x);
    data.y.push_back(Measured(s, c));
    fit.x.push_back(x);
    fit.y.push_back(ModelValue(m, s, c));
  }
  if (data.x.empty()) return;
  panel.series.push_back(std::move(data));
  panel.series.push_back(std::move(fit));
}

plot::Figure BinFigure(const Model& m, const Prepared& d, const BinSummary& b) {
  plot::Figure f;
  f.title = "rtire fit: data and fit, " + BinLabel(d, b);
  f.subtitle = "points: measured; lines: the fitted model at the measured operating points (ISO-W)";
  f.x_label = "slip: alpha (deg) in the pure lateral panels, kappa (-) in the others";
  f.columns = 3;
  plot::Panel fy{"F_y(alpha), pure lateral", "F_y (N)", {}}, mz{"M_z(alpha), pure lateral", "M_z (N m)", {}},
      fx{"F_x(kappa), pure longitudinal", "F_x (N)", {}}, cfx{"F_x(kappa), combined", "F_x (N)", {}},
      cfy{"F_y(kappa), combined", "F_y (N)", {}}, cmz{"M_z(kappa), combined", "M_z (N m)", {}};
  const std::vector<std::size_t> lat = SweepIndices(d, b, kPureLateral, -1);
  const std::vector<std::size_t> lon = SweepIndices(d, b, kPureLongitudinal, -1);
  AddOverlay(m, d, lat, true, kFy, "pure", kColours[0], fy, true);
  AddOverlay(m, d, lat, true, kMz, "pure", kColours[0], mz, false);
  AddOverlay(m, d, lon, false, kFx, "pure", kColours[0], fx, false);
  for (std::size_t a = 0; a < d.combined_alpha.size(); ++a) {
    const std::vector<std::size_t> idx = SweepIndices(d, b, kCombined, static_cast<int>(a));
    if (idx.empty()) continue;
    const std::string label = "alpha " + Fmt("%.1f", d.combined_alpha.values[a] * kRadToDeg) + " deg";
    const char* col = kColours[(a + 1) % std::size(kColours)];
    AddOverlay(m, d, idx, false, kFx, label, col, cfx, false);
    AddOverlay(m, d, idx, false, kFy, label, col, cfy, false);
    AddOverlay(m, d, idx, false, kMz, label, col, cmz, false);
  }
  for (plot::Panel* p : {&fy, &mz, &fx, &cfx, &cfy, &cmz})
    if (!p->series.empty()) f.panels.push_back(*p);
  // The legend comes from the first panel: list the combined sweeps' colours there too.
  if (!f.panels.empty())
    for (const plot::Panel& p : {cfx, cfy})
      for (const plot::Series& s : p.series)
        if (!s.markers && f.panels[0].series.size() < 12) {
          plot::Series key = s;
          key.x.clear();
          key.y.clear();
          key.in_legend = true;
          f.panels[0].series.push_back(key);
        }
  return f;
}

}  // namespace

Characteristics Characterise(const Model& m, double Fz_N, double vx_mps) {
  Characteristics c;
  auto at = [&](double kappa, double alpha) {
    Sample s;
    s.Fz_N = Fz_N;
    s.kappa = kappa;
    s.alpha_rad = alpha;
    s.vx_mps = vx_mps;
    return s;
  };
  const double h = 1e-5;
  c.C_alpha_Nprad = -(ModelValue(m, at(0, h), kFy) - ModelValue(m, at(0, -h), kFy)) / (2 * h);
  c.C_kappa_N = (ModelValue(m, at(h, 0), kFx) - ModelValue(m, at(-h, 0), kFx)) / (2 * h);
  for (int i = -700; i <= 700; ++i) {
    c.mu_y_peak = std::max(c.mu_y_peak, std::fabs(ModelValue(m, at(0, 0.35 * i / 700.0), kFy)) / Fz_N);
    c.mu_x_peak = std::max(c.mu_x_peak, std::fabs(ModelValue(m, at(0.5 * i / 700.0, 0), kFx)) / Fz_N);
  }
  return c;
}

double ResidualRms(const Model& m, const Prepared& d, const std::vector<std::size_t>& idx, Channel c, int& count) {
  double ss = 0;
  count = 0;
  for (const std::size_t i : idx) {
    const Sample& s = d.samples[i];
    if (!(s.measured & c)) continue;
    const double r = ModelValue(m, s, c) - Measured(s, c);
    ss += r * r;
    ++count;
  }
  return count ? std::sqrt(ss / count) : 0.0;
}

Report BuildReport(const Prepared& d, const FitResult& r, const ReportInput& in) {
  Report rep;
  Doc doc;
  doc.H(1, "rtire fit: " + in.model_name);
  std::string files;
  for (const std::string& f : in.data_files) files += (files.empty() ? "" : ", ") + f;
  doc.P("Data: " + files + ". Points kept: " + std::to_string(d.samples.size()) + "; dropped: " +
        std::to_string(d.dropped_warmup) + " in the first " + Fmt("%g", in.skip_seconds) + " s of a file (--skip-seconds), " +
        std::to_string(d.dropped_low_load) + " below " + Fmt("%.0f", kMinLoadN) + " N. Property file: " + in.tir_path +
        ". Fit time " + Fmt("%.2f", r.seconds) + " s.");
  doc.P(in.template_name.empty() ? "Starting values: from the data (below); other parameters at rtire's MF defaults "
                                   "(MFeval's), or the law's built-in file."
                                 : "Starting values and the sections not fitted: template " + in.template_name + ".");
  doc.H(2, "Prerequisites and where each came from");
  Table pre{{"key", "value (SI)", "source"}, {}};
  for (const auto& [k, v] : in.prerequisites) {
    const std::size_t cut = v.find(" (");
    pre.rows.push_back({k, v.substr(0, cut), cut == std::string::npos ? "" : v.substr(cut + 2, v.size() - cut - 3)});
  }
  doc.T(pre);
  if (!in.start_notes.empty()) {
    doc.H(2, "Starting values from the data");
    doc.List(in.start_notes);
  }
  doc.H(2, "Bins (load x camber x pressure) and sweeps found");
  Table bins{{"bin", "pure lateral", "pure longitudinal", "combined"}, {}};
  for (const BinSummary& b : d.bins)
    bins.rows.push_back({BinLabel(d, b), std::to_string(b.lateral), std::to_string(b.longitudinal), std::to_string(b.combined)});
  doc.T(bins);
  doc.H(2, "Stages");
  Table st{{"stage", "points", "iterations", "time (s)", "RMS at start", "RMS fitted", "result"}, {}};
  for (const StageResult& s : r.stages)
    st.rows.push_back({s.name + " (" + s.title + ")", std::to_string(s.points), std::to_string(s.iterations),
                       Fmt("%.2f", s.seconds),
                       s.ran ? Sig(s.rms_start) : "-", s.ran ? Sig(s.rms) : "-",
                       !s.ran ? "not run: " + s.reason : s.converged ? "converged" : "NOT CONVERGED: " + s.reason});
  doc.T(st);
  for (const StageResult& s : r.stages) {
    if (!s.ran) continue;
    doc.H(3, "Stage " + s.name + ": " + s.title);
    Table t{{"key", "start", "fitted", "standard error", "note"}, {}};
    for (const ParamResult& p : s.params)
      t.rows.push_back({p.key, Sig(p.start), Sig(p.value), p.fitted ? Sig(p.std_error) : "-", p.note});
    doc.T(t);
    doc.List(s.warnings);
  }
  doc.H(2, "Residual RMS per channel and bin (model - data)");
  Table res{{"bin", "Fx (N)", "Fy (N)", "Mz (N m)", "Mx (N m)", "My (N m)"}, {}};
  for (const BinSummary& b : d.bins) {
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < d.samples.size(); ++i)
      if (d.load.of_sample[i] == b.load && d.camber.of_sample[i] == b.camber && d.pressure.of_sample[i] == b.pressure)
        idx.push_back(i);
    std::vector<std::string> row{BinLabel(d, b)};
    for (const Channel c : {kFx, kFy, kMz, kMx, kMy}) {
      int n = 0;
      const double rms = ResidualRms(r.model, d, idx, c, n);
      row.push_back(n ? Sig(rms) : "-");
    }
    res.rows.push_back(row);
  }
  doc.T(res);
  doc.H(2, "The fitted tyre at each load level (camber 0)");
  Table ch{{"F_z (N)", "C_alpha (N/rad)", "C_kappa (N)", "mu_y peak", "mu_x peak"}, {}};
  const double vx = d.speed.size() ? d.speed.values[d.speed.size() / 2] : 16.7;
  for (const double Fz : d.load.values) {
    const Characteristics c = Characterise(r.model, Fz, vx);
    ch.rows.push_back({Fmt("%.0f", Fz), Sig(c.C_alpha_Nprad), Sig(c.C_kappa_N), Fmt("%.4f", c.mu_y_peak), Fmt("%.4f", c.mu_x_peak)});
  }
  doc.T(ch);
  std::vector<std::string> warnings = r.warnings;
  for (const std::string& f : in.check_findings) warnings.push_back("coefficient check: " + f);
  doc.H(2, "Warnings");
  if (warnings.empty()) doc.P("None.");
  doc.List(warnings);
  doc.H(2, "Overlays: data and fit per bin");
  std::string html_figs;
  for (std::size_t i = 0; i < d.bins.size(); ++i) {
    const std::string name = "fit_bin" + std::to_string(i + 1) + ".svg";
    rep.svgs.emplace_back(name, plot::Render(BinFigure(r.model, d, d.bins[i])));
    doc.md += "![" + BinLabel(d, d.bins[i]) + "](" + name + ")\n\n";
    std::string svg = rep.svgs.back().second;
    if (svg.rfind("<?xml", 0) == 0) svg = svg.substr(svg.find('\n') + 1);
    doc.html += "<div>" + svg + "</div>\n";
  }
  rep.markdown = doc.md;
  rep.html = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>rtire fit</title><style>"
             "body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;margin-bottom:1em}"
             "td,th{border:1px solid #bbb;padding:2px 6px;font-size:13px}</style></head><body>\n" +
             doc.html + "</body></html>\n";
  return rep;
}

}  // namespace rtire::fit
