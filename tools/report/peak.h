// Maximum of a function of one variable on an interval: a dense sweep finds the best sample,
// golden-section search refines it between its two neighbours. Used for the report's friction
// and aligning-moment peaks.
#pragma once

#include <functional>

namespace rtire::report {

struct PeakResult {
  double x = 0;           ///< where the maximum is
  double f = 0;           ///< the maximum
  bool interior = false;  ///< false: the best sample is an end of the interval (no peak inside)
};

/// Maximum of f on [lo, hi]: `samples` (>= 3) equally spaced samples, then golden-section search
/// on the bracket around the best one until it is narrower than x_tol. With the best sample at an
/// end, or the end of the interval as high as it (to 1e-9 relative: a saturating curve), the
/// end (interior = false).
PeakResult FindPeak(const std::function<double(double)>& f, double lo, double hi, int samples,
                    double x_tol = 1e-12);

}  // namespace rtire::report
