#include "rtire/roads/envelope.h"

#include <cmath>

#include "rmath_inline.h"  // deterministic elementary functions (rtire/rmath.h), inline

namespace rtire::roads {
namespace {

// 1 / golden ratio: each golden-section step keeps this fraction of the bracket.
constexpr Real kInvPhi = Real(0.6180339887498949);

bool PositiveFinite(Real x) noexcept { return std::isfinite(x) && x > 0; }

// Golden-section search for the maximum of f over [lo, hi] (f concave there): kCamRefineSteps
// evaluations; the best value seen is folded into best.
template <typename F>
bool GoldenMax(F&& f_at, Real lo, Real hi, Real& best) noexcept {
  Real c1 = hi - kInvPhi * (hi - lo);
  Real c2 = lo + kInvPhi * (hi - lo);
  Real f1 = 0, f2 = 0;
  if (!f_at(c1, f1) || !f_at(c2, f2)) return false;
  for (std::int32_t i = 2; i < kCamRefineSteps; ++i) {
    if (f1 > best) best = f1;
    if (f2 > best) best = f2;
    if (f1 < f2) {
      lo = c1;
      c1 = c2;
      f1 = f2;
      c2 = lo + kInvPhi * (hi - lo);
      if (!f_at(c2, f2)) return false;
    } else {
      hi = c2;
      c2 = c1;
      f2 = f1;
      c1 = hi - kInvPhi * (hi - lo);
      if (!f_at(c1, f1)) return false;
    }
  }
  if (f1 > best) best = f1;
  if (f2 > best) best = f2;
  return true;
}

// H = max over xi of [z(xi) - g(xi)]: the coarse offsets, then a golden-section refinement in
// the bracket of each of the two best local maxima of the coarse samples (an obstacle edge and
// the flat road beside it are two basins whose maxima can be close). z(xi) returns false where
// the road has no height.
template <typename HeightAt>
bool CamRest(const EnvelopeSetup& s, HeightAt&& z_at, Real& rest_m) noexcept {
  const std::int32_t n = s.geo.samples;
  Real f[kMaxCamSamples];
  for (std::int32_t k = 0; k < n; ++k) {
    Real z = 0;
    if (!z_at(s.xi_m[k], z)) return false;
    f[k] = z - s.g_m[k];
  }
  std::int32_t first = -1, second = -1;
  for (std::int32_t k = 0; k < n; ++k) {
    const bool peak = (k == 0 || f[k] >= f[k - 1]) && (k == n - 1 || f[k] >= f[k + 1]);
    if (!peak) continue;
    if (first < 0 || f[k] > f[first]) {
      second = first;
      first = k;
    } else if (second < 0 || f[k] > f[second]) {
      second = k;
    }
  }
  if (second < 0) second = first;
  Real best = f[first];
  const auto f_at = [&](Real xi, Real& value) {
    Real z = 0;
    if (!z_at(xi, z)) return false;
    value = z - CamContourTable(s, xi);
    return true;
  };
  for (const std::int32_t k : {first, second}) {
    const Real lo = s.xi_m[k > 0 ? k - 1 : 0];
    const Real hi = s.xi_m[k + 1 < n ? k + 1 : n - 1];
    if (!GoldenMax(f_at, lo, hi, best)) return false;
  }
  rest_m = best;
  return true;
}

}  // namespace

Real CamContour(const CamGeometry& geo, Real xi_m) noexcept {
  const Real t = std::abs(xi_m) / geo.half_length_m;
  if (!(t > 0)) return 0;
  if (t >= 1) return geo.half_height_m;
  const Real inner = 1 - rmath::inl::PowPos(t, geo.exponent);
  if (!(inner > 0)) return geo.half_height_m;
  return geo.half_height_m - geo.half_height_m * rmath::inl::PowPos(inner, 1 / geo.exponent);
}

Real CamContourTable(const EnvelopeSetup& s, Real xi_m) noexcept {
  Real f = std::abs(xi_m) * s.inv_table_step_1pm;
  const Real last = static_cast<Real>(kContourTable - 1);
  if (!(f < last)) f = last;
  std::int32_t i = static_cast<std::int32_t>(f);
  if (i >= kContourTable - 1) i = kContourTable - 2;
  const Real t = f - static_cast<Real>(i);
  return s.table_g_m[i] + t * (s.table_g_m[i + 1] - s.table_g_m[i]);
}

Real DiscContactHalfLength(Real r0, Real fz, Real cz) noexcept { return std::sqrt(r0 * fz / cz); }

Real MfContactHalfLength(Real r0, Real fz, Real cz, Real q_ra1, Real q_ra2) noexcept {
  const Real rho = fz / (cz * r0);
  return r0 * (q_ra2 * rho + q_ra1 * std::sqrt(rho));
}

CamGeometry CamGeometryFromFactors(const EllipsFactors& f, Real r0, Real width, Real a_c) noexcept {
  CamGeometry g;
  g.half_length_m = f.length * r0;
  g.half_height_m = f.height * r0;
  g.exponent = f.order;
  g.spacing_m = f.shift * 2 * a_c;
  g.rows = f.n_width < 1 ? 1 : (f.n_width > kMaxCamRows ? kMaxCamRows : f.n_width);
  g.width_m = width;
  g.max_step_m = f.max_step_m;
  const std::int32_t samples = 4 * f.n_length + 1;
  g.samples = samples < 3 ? 3 : (samples > kMaxCamSamples ? kMaxCamSamples : samples);
  return g;
}

Status ConfigureEnvelope(const CamGeometry& geo, EnvelopeSetup& out) noexcept {
  if (!PositiveFinite(geo.half_length_m) || !PositiveFinite(geo.half_height_m) ||
      !std::isfinite(geo.exponent) || geo.exponent < 1 || geo.exponent > 100 ||
      !PositiveFinite(geo.spacing_m) || !PositiveFinite(geo.max_step_m) || !std::isfinite(geo.width_m) ||
      geo.width_m < 0 || geo.rows < 1 || geo.rows > kMaxCamRows || geo.samples < 3 ||
      geo.samples > kMaxCamSamples)
    return Status::kInvalidArgument;
  EnvelopeSetup s;
  s.geo = geo;
  // The half-span where g reaches min(max_step, b): a (1 - (1 - h/b)^c)^(1/c).
  const Real h = geo.max_step_m < geo.half_height_m ? geo.max_step_m : geo.half_height_m;
  const Real rest = 1 - h / geo.half_height_m;
  const Real inner = 1 - (rest > 0 ? rmath::inl::PowPos(rest, geo.exponent) : Real(0));
  s.span_m = geo.half_length_m * (inner >= 1 ? Real(1) : rmath::inl::PowPos(inner, 1 / geo.exponent));
  for (std::int32_t k = 0; k < geo.samples; ++k) {
    s.xi_m[k] = -s.span_m + 2 * s.span_m * static_cast<Real>(k) / static_cast<Real>(geo.samples - 1);
    s.g_m[k] = CamContour(geo, s.xi_m[k]);
  }
  for (std::int32_t k = 0; k < kContourTable; ++k)
    s.table_g_m[k] = CamContour(geo, s.span_m * static_cast<Real>(k) / static_cast<Real>(kContourTable - 1));
  s.inv_table_step_1pm = static_cast<Real>(kContourTable - 1) / s.span_m;
  Real sxx = 0;
  for (std::int32_t j = 0; j < geo.rows; ++j) {
    const Real y = (static_cast<Real>(j) + Real(0.5)) * geo.width_m / static_cast<Real>(geo.rows) -
                   geo.width_m / 2;
    s.row_y_m[j] = y;
    sxx += y * y;
  }
  s.row_y_sxx_m2 = sxx;
  out = s;
  return Status::kOk;
}

Status EvaluateEnvelope(const EnvelopeSetup& s, const Road& road, Real x_m, Real y_m, Real heading_rad,
                        EffectiveRoad& out) noexcept {
  Real sin_h = 0, cos_h = 1;
  rmath::inl::SinCos(heading_rad, sin_h, cos_h);
  return EvaluateEnvelopeDir(s, road, x_m, y_m, cos_h, sin_h, out);
}

Status EvaluateEnvelopeDir(const EnvelopeSetup& s, const Road& road, Real x_m, Real y_m, Real cos_h, Real sin_h,
                           EffectiveRoad& out) noexcept {
  const Real half = s.geo.spacing_m / 2;
  const Real centres[3] = {half, 0, -half};  // front, middle, rear
  GridHint hint;
  Real sum_h = 0, sum_slope = 0, sum_curv = 0, sum_yh = 0;
  for (std::int32_t j = 0; j < s.geo.rows; ++j) {
    const Real yj = s.row_y_m[j];
    Real H[3] = {0, 0, 0};
    for (int c = 0; c < 3; ++c) {
      const Real d = centres[c];
      const auto z_at = [&](Real xi, Real& z) {
        const Real along = d + xi;
        return RoadHeight(road, x_m + cos_h * along - sin_h * yj, y_m + sin_h * along + cos_h * yj, z, &hint);
      };
      if (!CamRest(s, z_at, H[c])) return Status::kNonFinite;
    }
    const Real row_h = (H[0] + H[2]) / 2;
    sum_h += row_h;
    sum_slope += (H[0] - H[2]) / s.geo.spacing_m;
    sum_curv += (H[0] - 2 * H[1] + H[2]) / (half * half);
    sum_yh += yj * row_h;
  }
  const Real n = static_cast<Real>(s.geo.rows);
  EffectiveRoad e;
  e.height_m = sum_h / n;
  e.slope_x = sum_slope / n;
  e.curvature_1pm = sum_curv / n;
  e.slope_y = s.row_y_sxx_m2 > 0 ? sum_yh / s.row_y_sxx_m2 : Real(0);
  RoadPoint centre;
  if (QueryRoad(road, x_m, y_m, centre, &hint) != Status::kOk) return Status::kNonFinite;
  e.mu_scale = centre.mu_scale;
  out = e;
  return Status::kOk;
}

Real CamInclineOffset(const EnvelopeSetup& s, Real slope) noexcept {
  Real lift = 0;
  const auto z_at = [slope](Real xi, Real& z) {
    z = slope * xi;
    return true;
  };
  return CamRest(s, z_at, lift) ? lift : Real(0);
}

Status EnvelopeContact(const EnvelopeSetup& s, const Road& road, Real x_m, Real y_m, Real heading_rad,
                       RoadSample& out) noexcept {
  Real sin_h = 0, cos_h = 1;
  rmath::inl::SinCos(heading_rad, sin_h, cos_h);
  return EnvelopeContactDir(s, road, x_m, y_m, cos_h, sin_h, out);
}

Status EnvelopeContactDir(const EnvelopeSetup& s, const Road& road, Real x_m, Real y_m, Real cos_h, Real sin_h,
                          RoadSample& out) noexcept {
  EffectiveRoad e;
  if (const Status st = EvaluateEnvelopeDir(s, road, x_m, y_m, cos_h, sin_h, e); st != Status::kOk) return st;
  // The effective gradient in E, and the normal (-dz/dx, -dz/dy, 1) normalised.
  const Real gx = e.slope_x * cos_h - e.slope_y * sin_h;
  const Real gy = e.slope_x * sin_h + e.slope_y * cos_h;
  const Vec3 n(-gx, -gy, 1);
  out.point_E_m = Vec3(x_m, y_m, e.height_m - CamInclineOffset(s, e.slope_x));
  out.normal_E = n / n.norm();
  out.velocity_E_mps = Vec3::Zero();
  out.mu_scale = e.mu_scale;
  return Status::kOk;
}

}  // namespace rtire::roads
