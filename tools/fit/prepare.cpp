#include "fit/prepare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <tuple>

namespace rtire::fit {
namespace {
constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
}

Levels ClusterLevels(const std::vector<double>& v, double tol) {
  Levels out;
  out.of_sample.assign(v.size(), -1);
  if (v.empty()) return out;
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  double sum = 0;
  std::size_t count = 0;
  for (const std::size_t i : order) {
    if (count > 0 && v[i] - sum / static_cast<double>(count) > tol) {
      out.values.push_back(sum / static_cast<double>(count));
      sum = 0;
      count = 0;
    }
    sum += v[i];
    ++count;
    out.of_sample[i] = static_cast<int>(out.values.size());
  }
  out.values.push_back(sum / static_cast<double>(count));
  return out;
}

Prepared Prepare(const Dataset& data, double skip_seconds) {
  Prepared p;
  for (const Sample& s : data.samples) {
    if (s.t_s < skip_seconds) {
      ++p.dropped_warmup;
      continue;
    }
    if (s.Fz_N < kMinLoadN) {
      ++p.dropped_low_load;
      continue;
    }
    p.samples.push_back(s);
    p.channels = static_cast<std::uint16_t>(p.channels | s.measured);
    std::uint8_t k = 0;
    if (std::fabs(s.kappa) <= kPureKappa) k |= kPureLateral;
    if (std::fabs(s.alpha_rad) <= kPureAlphaRad) k |= kPureLongitudinal;
    if (k == 0) k = kCombined;
    p.kind.push_back(k);
  }
  std::vector<double> Fz, gamma, pres, vx, alpha;
  for (const Sample& s : p.samples) {
    Fz.push_back(s.Fz_N);
    gamma.push_back(s.gamma_rad);
    pres.push_back(s.p_pa);
    vx.push_back(s.vx_mps);
  }
  // Tolerances: a load level spans +-10 % of a car tyre's nominal load, a camber level 0.5 deg, a
  // pressure level 10 kPa, a speed level 2 m/s: what a rig holds while it sweeps a slip.
  const double Fz_max = Fz.empty() ? 0 : *std::max_element(Fz.begin(), Fz.end());
  p.load = ClusterLevels(Fz, std::max(200.0, 0.08 * Fz_max));
  p.camber = ClusterLevels(gamma, 0.5 / kRadToDeg);
  p.pressure = ClusterLevels(pres, 10e3);
  p.speed = ClusterLevels(vx, 2.0);
  std::vector<double> comb_alpha;
  std::vector<std::size_t> comb_index;
  for (std::size_t i = 0; i < p.samples.size(); ++i)
    if (p.kind[i] & kCombined) {
      comb_alpha.push_back(p.samples[i].alpha_rad);
      comb_index.push_back(i);
    }
  const Levels ca = ClusterLevels(comb_alpha, 0.5 / kRadToDeg);
  p.combined_alpha.values = ca.values;
  p.combined_alpha.of_sample.assign(p.samples.size(), -1);
  for (std::size_t j = 0; j < comb_index.size(); ++j) p.combined_alpha.of_sample[comb_index[j]] = ca.of_sample[j];
  for (std::size_t i = 0; i < p.samples.size(); ++i) {
    const int l = p.load.of_sample[i], c = p.camber.of_sample[i], q = p.pressure.of_sample[i];
    auto it = std::find_if(p.bins.begin(), p.bins.end(),
                           [&](const BinSummary& b) { return b.load == l && b.camber == c && b.pressure == q; });
    if (it == p.bins.end()) {
      p.bins.push_back(BinSummary{l, c, q, 0, 0, 0});
      it = p.bins.end() - 1;
    }
    if (p.kind[i] & kPureLateral) ++it->lateral;
    if (p.kind[i] & kPureLongitudinal) ++it->longitudinal;
    if (p.kind[i] & kCombined) ++it->combined;
  }
  std::sort(p.bins.begin(), p.bins.end(), [](const BinSummary& a, const BinSummary& b) {
    return std::tie(a.pressure, a.camber, a.load) < std::tie(b.pressure, b.camber, b.load);
  });
  return p;
}

std::string BinLabel(const Prepared& p, const BinSummary& b) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "Fz %.0f N, camber %.1f deg, p %.0f kPa", p.load.values[static_cast<std::size_t>(b.load)],
                p.camber.values[static_cast<std::size_t>(b.camber)] * kRadToDeg,
                p.pressure.values[static_cast<std::size_t>(b.pressure)] / 1e3);
  return buf;
}

}  // namespace rtire::fit
