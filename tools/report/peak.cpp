#include "report/peak.h"

#include <algorithm>
#include <cmath>

namespace rtire::report {
namespace {

constexpr double kPlateauTol = 1e-9;  // relative: the end of the sweep is as high as the best sample

// Golden-section search for the maximum of f on [a, b] (f unimodal there).
PeakResult GoldenSection(const std::function<double(double)>& f, double a, double b, double x_tol) {
  const double inv_phi = (std::sqrt(5.0) - 1.0) / 2.0;  // 1/phi = 0.618...
  double c = b - inv_phi * (b - a), d = a + inv_phi * (b - a);
  double fc = f(c), fd = f(d);
  for (int i = 0; i < 200 && b - a > x_tol; ++i) {
    if (fc >= fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - inv_phi * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + inv_phi * (b - a);
      fd = f(d);
    }
  }
  return fc >= fd ? PeakResult{c, fc, true} : PeakResult{d, fd, true};
}

}  // namespace

PeakResult FindPeak(const std::function<double(double)>& f, double lo, double hi, int samples,
                    double x_tol) {
  const int n = std::max(3, samples);
  const double step = (hi - lo) / (n - 1);
  int best = 0;
  double f_best = f(lo);
  for (int i = 1; i < n; ++i) {
    const double fi = f(lo + step * i);
    if (fi > f_best) {
      best = i;
      f_best = fi;
    }
  }
  if (best == 0 || best == n - 1) return PeakResult{lo + step * best, f_best, false};
  // A saturating curve (the brush law at full sliding) reaches its maximum and stays there: no
  // peak to locate, so the end of the sweep is reported as for a curve still rising.
  const double f_end = f(hi);
  if (f_end >= f_best - kPlateauTol * std::abs(f_best)) return PeakResult{hi, f_end, false};
  PeakResult r = GoldenSection(f, lo + step * (best - 1), lo + step * (best + 1), x_tol);
  if (r.f < f_best) r = PeakResult{lo + step * best, f_best, true};  // rounding-flat top
  return r;
}

}  // namespace rtire::report
