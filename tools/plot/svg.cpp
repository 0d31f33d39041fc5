#include "plot/svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rtire::plot {
namespace {

constexpr int kMarginL = 70, kMarginR = 15, kMarginT = 30, kMarginB = 42;
constexpr int kHeaderH = 70;

std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

std::string Tick(double v, double step) {
  if (std::abs(v) < step * 1e-9) v = 0;
  char b[32];
  const double a = std::abs(step);
  if (a >= 1) std::snprintf(b, sizeof b, "%.0f", v);
  else if (a >= 0.1) std::snprintf(b, sizeof b, "%.1f", v);
  else if (a >= 0.01) std::snprintf(b, sizeof b, "%.2f", v);
  else std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

std::string Esc(const std::string& s) {
  std::string o;
  for (const char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else o += c;
  }
  return o;
}

// 1-2-5 step for about n intervals over span.
double NiceStep(double span, int n) {
  if (!(span > 0)) return 1;
  const double raw = span / n;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

void Range(const Panel& p, bool xaxis, double& lo, double& hi) {
  lo = 1e300;
  hi = -1e300;
  for (const Series& s : p.series)
    for (const double v : xaxis ? s.x : s.y)
      if (std::isfinite(v)) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
  if (lo > hi) lo = hi = 0;
  if (hi - lo < 1e-9 * std::max(1.0, std::abs(hi))) {
    const double pad = std::max(1.0, std::abs(hi) * 0.1);
    lo -= pad;
    hi += pad;
  }
}

// The stroke-dasharray attribute of a series ("" for a solid line).
std::string DashAttr(const Series& s) {
  if (!s.dash.empty()) return " stroke-dasharray=\"" + s.dash + "\"";
  return s.dashed ? " stroke-dasharray=\"5,3\"" : "";
}

// Width a legend entry takes, px (about 7 px per character of the label).
int LegendEntryWidth(const Series& s) { return 60 + static_cast<int>(s.label.size()) * 7; }

// Number of legend lines the first panel's series need in a figure `width_px` wide.
int LegendLines(const Figure& f, int width_px) {
  if (f.panels.empty()) return 1;
  int lines = 1, lx = 12;
  for (const Series& s : f.panels[0].series) {
    if (!s.in_legend) continue;
    if (lx > 12 && lx + LegendEntryWidth(s) > width_px) {
      ++lines;
      lx = 12;
    }
    lx += LegendEntryWidth(s);
  }
  return lines;
}

void RenderPanel(const Panel& p, const Figure& f, int ox, int oy, std::string& o) {
  const std::string& x_label = f.x_label;
  const int w = f.panel_width_px - kMarginL - kMarginR, h = f.panel_height_px - kMarginT - kMarginB;
  const int x0 = ox + kMarginL, y0 = oy + kMarginT;
  double xl, xh, yl, yh;
  Range(p, true, xl, xh);
  Range(p, false, yl, yh);
  const double ys = NiceStep(yh - yl, 5);
  yl = std::floor(yl / ys) * ys;
  yh = std::ceil(yh / ys) * ys;
  const double xs = NiceStep(xh - xl, 5);
  auto X = [&](double v) { return x0 + (v - xl) / (xh - xl) * w; };
  auto Y = [&](double v) { return y0 + h - (v - yl) / (yh - yl) * h; };

  o += "<text x=\"" + Num(x0 + w / 2.0) + "\" y=\"" + Num(oy + 18) +
       "\" text-anchor=\"middle\" font-size=\"13\" font-weight=\"bold\">" + Esc(p.title) + "</text>\n";
  o += "<rect x=\"" + Num(x0) + "\" y=\"" + Num(y0) + "\" width=\"" + Num(w) + "\" height=\"" + Num(h) +
       "\" fill=\"white\" stroke=\"#444\"/>\n";
  for (double v = yl; v <= yh + ys * 1e-6; v += ys) {
    o += "<line x1=\"" + Num(x0) + "\" y1=\"" + Num(Y(v)) + "\" x2=\"" + Num(x0 + w) + "\" y2=\"" +
         Num(Y(v)) + "\" stroke=\"#ddd\"/>\n";
    o += "<text x=\"" + Num(x0 - 4) + "\" y=\"" + Num(Y(v) + 4) + "\" text-anchor=\"end\" font-size=\"10\">" +
         Tick(v, ys) + "</text>\n";
  }
  for (double v = std::ceil(xl / xs) * xs; v <= xh + xs * 1e-6; v += xs) {
    o += "<line x1=\"" + Num(X(v)) + "\" y1=\"" + Num(y0) + "\" x2=\"" + Num(X(v)) + "\" y2=\"" +
         Num(y0 + h) + "\" stroke=\"#eee\"/>\n";
    o += "<text x=\"" + Num(X(v)) + "\" y=\"" + Num(y0 + h + 14) + "\" text-anchor=\"middle\" font-size=\"10\">" +
         Tick(v, xs) + "</text>\n";
  }
  if (yl < 0 && yh > 0)
    o += "<line x1=\"" + Num(x0) + "\" y1=\"" + Num(Y(0)) + "\" x2=\"" + Num(x0 + w) + "\" y2=\"" + Num(Y(0)) +
         "\" stroke=\"#888\"/>\n";
  o += "<text x=\"" + Num(x0 + w / 2.0) + "\" y=\"" + Num(y0 + h + 32) +
       "\" text-anchor=\"middle\" font-size=\"11\">" + Esc(x_label) + "</text>\n";
  o += "<text transform=\"translate(" + Num(ox + 16) + "," + Num(y0 + h / 2.0) +
       ") rotate(-90)\" text-anchor=\"middle\" font-size=\"11\">" + Esc(p.y_label) + "</text>\n";
  for (const Series& s : p.series) {
    // Decimate to about one point per pixel column so files stay small (deterministic).
    const std::size_t n = std::min(s.x.size(), s.y.size());
    if (s.markers) {  // every point (measured data are not decimated): a circle of radius 1.5 px
      for (std::size_t i = 0; i < n; ++i)
        if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
          o += "<circle cx=\"" + Num(X(s.x[i])) + "\" cy=\"" + Num(Y(s.y[i])) + "\" r=\"1.5\" fill=\"" + s.colour +
               "\" fill-opacity=\"0.45\"/>\n";
      continue;
    }
    const std::size_t stride = std::max<std::size_t>(1, n / static_cast<std::size_t>(w));
    o += "<polyline fill=\"none\" stroke=\"" + s.colour + "\" stroke-width=\"1.4\"" + DashAttr(s) +
         " points=\"";
    for (std::size_t i = 0; i < n; i += stride) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      o += Num(X(s.x[i])) + "," + Num(Y(s.y[i])) + " ";
    }
    if (n > 0 && (n - 1) % stride != 0 && std::isfinite(s.y[n - 1]))
      o += Num(X(s.x[n - 1])) + "," + Num(Y(s.y[n - 1]));
    o += "\"/>\n";
  }
}

}  // namespace

std::string Render(const Figure& f) {
  constexpr int kLegendLineH = 18;  // px per extra legend line
  const int cols = std::max(1, f.columns);
  const int rows = static_cast<int>((f.panels.size() + static_cast<std::size_t>(cols) - 1) / static_cast<std::size_t>(cols));
  const int W = cols * f.panel_width_px;
  const int header_h = kHeaderH + (LegendLines(f, W) - 1) * kLegendLineH;
  const int H = header_h + rows * f.panel_height_px;
  std::string o;
  o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(W) + "\" height=\"" +
       std::to_string(H) + "\" viewBox=\"0 0 " + std::to_string(W) + " " + std::to_string(H) +
       "\" font-family=\"sans-serif\">\n";
  o += "<rect width=\"100%\" height=\"100%\" fill=\"#fafafa\"/>\n";
  o += "<text x=\"12\" y=\"22\" font-size=\"16\" font-weight=\"bold\">" + Esc(f.title) + "</text>\n";
  o += "<text x=\"12\" y=\"40\" font-size=\"12\">" + Esc(f.subtitle) + "</text>\n";
  // Legend from the first panel's series, wrapped onto as many lines as it needs.
  if (!f.panels.empty()) {
    int lx = 12, ly = 56;
    for (const Series& s : f.panels[0].series) {
      if (!s.in_legend) continue;
      if (lx > 12 && lx + LegendEntryWidth(s) > W) {
        lx = 12;
        ly += kLegendLineH;
      }
      const std::string y = std::to_string(ly), ty = std::to_string(ly + 4);
      o += "<line x1=\"" + std::to_string(lx) + "\" y1=\"" + y + "\" x2=\"" + std::to_string(lx + 30) +
           "\" y2=\"" + y + "\" stroke=\"" + s.colour + "\" stroke-width=\"2\"" + DashAttr(s) + "/>\n";
      o += "<text x=\"" + std::to_string(lx + 36) + "\" y=\"" + ty + "\" font-size=\"12\">" + Esc(s.label) + "</text>\n";
      lx += LegendEntryWidth(s);
    }
  }
  for (std::size_t i = 0; i < f.panels.size(); ++i) {
    const int c = static_cast<int>(i) % cols, r = static_cast<int>(i) / cols;
    RenderPanel(f.panels[i], f, c * f.panel_width_px, header_h + r * f.panel_height_px, o);
  }
  o += "</svg>\n";
  return o;
}

}  // namespace rtire::plot
