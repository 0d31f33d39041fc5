// Preparation of measured data for the fit (docs/fit.md): the warm-up of each file dropped
// (--skip-seconds), points classified into sweeps (pure lateral |kappa| <= 0.005, pure
// longitudinal |alpha| <= 0.3 deg, combined otherwise; a point with both small is in both pure
// sets), and binned by load, camber and pressure (levels found by clustering).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fit/data.h"

namespace rtire::fit {

inline constexpr double kPureKappa = 0.005;                              ///< |kappa| of a pure lateral point
inline constexpr double kPureAlphaRad = 0.3 * 3.14159265358979323846 / 180.0;  ///< |alpha| of a pure longitudinal point
inline constexpr double kMinLoadN = 50;  ///< points below this load (wheel lifted) are dropped

enum SweepKind : std::uint8_t { kPureLateral = 1, kPureLongitudinal = 2, kCombined = 4 };

/// Levels of a quantity (cluster means, ascending) and each sample's level index.
struct Levels {
  std::vector<double> values;
  std::vector<int> of_sample;
  std::size_t size() const { return values.size(); }
};

struct BinSummary {
  int load = 0, camber = 0, pressure = 0;  ///< level indices
  int lateral = 0, longitudinal = 0, combined = 0;  ///< points of each kind
};

struct Prepared {
  std::vector<Sample> samples;      ///< the points kept
  std::vector<std::uint8_t> kind;   ///< SweepKind bits of each kept point
  Levels load, camber, pressure, speed;
  Levels combined_alpha;            ///< slip-angle level of each combined point (others -1)
  std::vector<BinSummary> bins;     ///< load x camber x pressure bins that hold points
  int dropped_warmup = 0;
  int dropped_low_load = 0;
  std::uint16_t channels = 0;       ///< Channel bits measured anywhere
};

/// Clusters `v` into levels: a new level starts where a value exceeds the running level's mean
/// by more than `tol`.
Levels ClusterLevels(const std::vector<double>& v, double tol);

/// Prepares the data set. skip_seconds >= 0.
Prepared Prepare(const Dataset& data, double skip_seconds);

/// "Fz 4500 N, camber 0.0 deg, p 230 kPa" for a bin.
std::string BinLabel(const Prepared& p, const BinSummary& b);

}  // namespace rtire::fit
