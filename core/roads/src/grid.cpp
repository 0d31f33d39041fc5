#include "rtire/roads/grid.h"

#include <cmath>

#include "rmath_inline.h"  // deterministic elementary functions (rtire/rmath.h), inline

namespace rtire::roads {
namespace {

// OpenCRG's tolerance for a position on an explicit long section's border (crgEvalz.c).
constexpr Real kVBorderSnap_m = Real(1e-8);

bool Finite(Real x) noexcept { return std::isfinite(x); }

Real ZAt(const GridRoad& g, std::int32_t iu, std::int32_t iv) noexcept {
  const std::int64_t k = static_cast<std::int64_t>(iu) * g.n_v + iv;
  return g.z_f32_m != nullptr ? static_cast<Real>(g.z_f32_m[k]) : static_cast<Real>(g.z_f64_m[k]);
}

Real VAt(const GridRoad& g, std::int32_t iv) noexcept {
  return g.v_m != nullptr ? g.v_m[iv] : g.v_first_m + static_cast<Real>(iv) * g.v_inc_m;
}

bool KnownMode(BorderMode m) noexcept { return static_cast<std::uint8_t>(m) <= 4; }

// The cell index and fraction along a uniform axis: OpenCRG clamps the index to the last cell
// (fraction 1 there) and a negative fraction to 0.
void UniformCell(Real frac, std::int32_t n, std::int32_t& index, Real& frac_in_cell) noexcept {
  if (frac < 0) frac = 0;
  if (frac >= static_cast<Real>(n - 1)) {
    index = n - 2;
    frac_in_cell = 1;
    return;
  }
  index = static_cast<std::int32_t>(frac);
  frac_in_cell = frac - static_cast<Real>(index);
}

// Border handling along one uniform axis (u, or v with uniform long sections), crgEvalz.c.
// pos is moved into the grid for repeat and reflect; frac is (pos - first) / inc.
struct AxisState {
  bool in_core = true;     // inside [first, last] (or brought back by repeat / reflect)
  bool keep_low = false;   // keep-last below the first node: index 0, fraction 0
  bool zero = false;       // zero mode beyond the border
};

bool UniformBorder(BorderMode mode, Real first, Real last, Real inc, Real& pos, Real& frac,
                   AxisState& st) noexcept {
  if (pos >= first && pos <= last) return true;
  st.in_core = false;
  const Real size = last - first;
  const Real max_frac = size / inc;
  switch (mode) {
    case BorderMode::kNone:
      return false;
    case BorderMode::kKeepLast:
      if (frac < 0) {
        frac = 0;
        st.keep_low = true;
      }
      return true;
    case BorderMode::kZero:
      st.zero = true;
      return true;
    case BorderMode::kRepeat:
      frac = std::fmod((pos - first) / inc, max_frac);
      if (frac < 0) frac += max_frac;
      st.in_core = true;
      pos = first + frac * inc;
      return true;
    case BorderMode::kReflect: {
      const Real rep = std::trunc((pos - first) / size);
      const bool revert = std::fmod(std::abs(rep), Real(2)) > Real(0.5);
      frac = std::abs(frac) - std::abs(rep) * max_frac;
      if (revert) frac = max_frac - frac;
      st.in_core = true;
      pos = first + frac * inc;
      return true;
    }
  }
  return false;
}

}  // namespace

Real GridULast(const GridRoad& grid) noexcept {
  return grid.u_first_m + static_cast<Real>(grid.n_u - 1) * grid.u_inc_m;
}

Real GridVLast(const GridRoad& grid) noexcept { return VAt(grid, grid.n_v - 1); }

Status ValidateGrid(const GridRoad& g, std::int64_t* nan_cells) noexcept {
  if (nan_cells != nullptr) *nan_cells = 0;
  if (g.n_u < 2 || g.n_v < 2) return Status::kInvalidArgument;
  if (!Finite(g.u_first_m) || !Finite(g.u_inc_m) || !(g.u_inc_m > 0)) return Status::kInvalidArgument;
  if ((g.z_f32_m == nullptr) == (g.z_f64_m == nullptr)) return Status::kInvalidArgument;
  if (g.v_m == nullptr) {
    if (!Finite(g.v_first_m) || !Finite(g.v_inc_m) || !(g.v_inc_m > 0)) return Status::kInvalidArgument;
  } else {
    for (std::int32_t i = 0; i < g.n_v; ++i) {
      if (!Finite(g.v_m[i])) return Status::kNonFinite;
      if (i > 0 && !(g.v_m[i] > g.v_m[i - 1])) return Status::kInvalidArgument;
    }
  }
  if ((g.ref_x_m == nullptr) != (g.ref_y_m == nullptr)) return Status::kInvalidArgument;
  const Real scalars[] = {g.x0_m, g.y0_m, g.cos_phi0, g.sin_phi0, g.cos_phi_end, g.sin_phi_end,
                          g.bank_const, g.z_mean_m, g.border_offset_u_m, g.border_offset_v_m, g.mu_scale};
  for (const Real s : scalars)
    if (!Finite(s)) return Status::kNonFinite;
  if (g.mu_scale < 0) return Status::kInvalidArgument;
  if (!KnownMode(g.border_u) || !KnownMode(g.border_v)) return Status::kInvalidArgument;
  for (std::int32_t i = 0; i < g.n_u; ++i) {
    if (g.ref_x_m != nullptr && (!Finite(g.ref_x_m[i]) || !Finite(g.ref_y_m[i]))) return Status::kNonFinite;
    if (g.ref_z_m != nullptr && !Finite(g.ref_z_m[i])) return Status::kNonFinite;
    if (g.bank != nullptr && !Finite(g.bank[i])) return Status::kNonFinite;
  }
  if (g.ref_x_m != nullptr) {
    // Consecutive rows must be distinct points (the search divides by their distance).
    for (std::int32_t i = 1; i < g.n_u; ++i) {
      const Real dx = g.ref_x_m[i] - g.ref_x_m[i - 1];
      const Real dy = g.ref_y_m[i] - g.ref_y_m[i - 1];
      if (!(dx * dx + dy * dy > 0)) return Status::kInvalidArgument;
    }
  }
  if (nan_cells != nullptr) {
    std::int64_t n = 0;
    for (std::int32_t iu = 0; iu < g.n_u; ++iu)
      for (std::int32_t iv = 0; iv < g.n_v; ++iv)
        if (std::isnan(ZAt(g, iu, iv))) ++n;
    *nan_cells = n;
  }
  return Status::kOk;
}

Status PrepareGrid(GridRoad& g, std::int64_t* nan_cells) noexcept {
  g.prepared = false;
  if (const Status st = ValidateGrid(g, nan_cells); st != Status::kOk) return st;
  g.inv_u_inc = 1 / g.u_inc_m;
  g.inv_v_inc = g.v_m == nullptr ? 1 / g.v_inc_m : Real(0);
  g.u_cells = static_cast<Real>(g.n_u - 1);
  g.v_cells = static_cast<Real>(g.n_v - 1);
  g.prepared = true;
  g.plain = g.v_m == nullptr && g.ref_z_m == nullptr && !g.has_bank && !(g.z_mean_m < 0) && !(g.z_mean_m > 0);
  return Status::kOk;
}

namespace {

// The row interval of a curved line for (x, y): OpenCRG's walk (crgEvalxy2uv.c). Returns the
// index i >= 1 of the interval's upper row (the interval is rows i-1 .. i) and, in dprod_lower,
// the walk's last product (P - P[i-1]).(P[i] - P[i-2]): OpenCRG's ta numerator.
RTIRE_RMATH_INLINE std::int32_t CurvedInterval(const GridRoad& g, Real x, Real y, const GridHint* hint,
                                               Real& dprod_lower) noexcept {
  const Real* X = g.ref_x_m;
  const Real* Y = g.ref_y_m;
  const std::int32_t n = g.n_u;
  std::int32_t i = 0;
  if (hint != nullptr && hint->row >= 0 && hint->row < n) {
    i = hint->row;
  } else {
    // The closest of every tenth row and the last one.
    Real best = 0;
    std::int32_t k = 0;
    for (;;) {
      const Real dx = x - X[k];
      const Real dy = y - Y[k];
      const Real d2 = dx * dx + dy * dy;
      if (k == 0 || d2 < best) {
        best = d2;
        i = k;
      }
      if (k < n - 10) k += 10;
      else if (k < n - 1) k = n - 1;
      else break;
    }
  }
  if (i < 1) i = 1;
  // Up while P lies beyond the normal through row i (direction rows i-1 -> i+1).
  for (;;) {
    const std::int32_t ip1 = i + 1 < n ? i + 1 : n - 1;
    const Real dprod = (x - X[i]) * (X[ip1] - X[i - 1]) + (y - Y[i]) * (Y[ip1] - Y[i - 1]);
    if (dprod > 0 && i < n - 1) ++i;
    else break;
  }
  // Down while P lies before the normal through row i-1 (direction rows i-2 -> i).
  for (;;) {
    const std::int32_t im2 = i > 1 ? i - 2 : 0;
    const Real dprod = (x - X[i - 1]) * (X[i] - X[im2]) + (y - Y[i - 1]) * (Y[i] - Y[im2]);
    if (dprod < 0 && i > 1) {
      --i;
    } else {
      dprod_lower = dprod;
      break;
    }
  }
  return i;
}

}  // namespace

namespace {

// A point against a curved line: the row interval i-1 .. i OpenCRG's walk finds, the fraction of
// the interval at the point between the normals at its rows, ta / (ta + tb) (crgEvalxy2uv.c), v
// and the interval's chord direction (tx, ty).
struct CurvedPos {
  std::int32_t i = 1;
  Real frac = 0, v_m = 0, tx = 1, ty = 0;
};

RTIRE_RMATH_INLINE CurvedPos CurvedPosition(const GridRoad& g, Real x, Real y, GridHint* hint) noexcept {
  const Real* X = g.ref_x_m;
  const Real* Y = g.ref_y_m;
  const std::int32_t n = g.n_u;
  Real dprod_lower = 0;
  CurvedPos p;
  const std::int32_t i = CurvedInterval(g, x, y, hint, dprod_lower);
  if (hint != nullptr) hint->row = i;
  const std::int32_t im2 = i > 1 ? i - 2 : 0;
  const std::int32_t ip1 = i + 1 < n ? i + 1 : n - 1;
  const Real x0 = X[im2], x1 = X[i - 1], x2 = X[i], x3 = X[ip1];
  const Real y0 = Y[im2], y1 = Y[i - 1], y2 = Y[i], y3 = Y[ip1];
  const Real x2x1 = x2 - x1, y2y1 = y2 - y1;
  const Real xxx1 = x - x1, yyy1 = y - y1;
  const Real inv_len = 1 / std::sqrt(x2x1 * x2x1 + y2y1 * y2y1);
  p.i = i;
  p.v_m = (x2x1 * yyy1 - y2y1 * xxx1) * inv_len;
  p.tx = x2x1 * inv_len;
  p.ty = y2y1 * inv_len;
  const Real x2x0 = x2 - x0, y2y0 = y2 - y0;
  const Real x3x1 = x3 - x1, y3y1 = y3 - y1;
  const Real ta = dprod_lower / (x2x0 * x2x1 + y2y0 * y2y1);  // (xxx1 x2x0 + yyy1 y2y0) / ...
  const Real tb = (x3x1 * (x2 - x) + y3y1 * (y2 - y)) / (x3x1 * x2x1 + y3y1 * y2y1);
  p.frac = ta / (ta + tb);
  return p;
}

// (x, y) to (u, v) and the line's unit direction (tx, ty) there: the start heading (straight,
// and before the start), the end heading beyond the end, else the row interval's chord.
RTIRE_RMATH_INLINE void XYToUVDir(const GridRoad& g, Real x, Real y, Real& u, Real& v, Real& tx, Real& ty,
                                  GridHint* hint) noexcept {
  if (g.ref_x_m == nullptr) {
    // Straight: the projection onto the line through the start along phi0.
    const Real dx = x - g.x0_m;
    const Real dy = y - g.y0_m;
    u = g.u_first_m + (dx * g.cos_phi0 + dy * g.sin_phi0);
    v = dy * g.cos_phi0 - dx * g.sin_phi0;
    tx = g.cos_phi0;
    ty = g.sin_phi0;
    return;
  }
  const CurvedPos p = CurvedPosition(g, x, y, hint);
  const Real* X = g.ref_x_m;
  const Real* Y = g.ref_y_m;
  const std::int32_t n = g.n_u;
  v = p.v_m;
  tx = p.tx;
  ty = p.ty;
  u = static_cast<Real>(p.i - 1) * g.u_inc_m + p.frac * g.u_inc_m + g.u_first_m;
  const Real u_last = GridULast(g);
  if (u < g.u_first_m) {
    const Real dx = x - X[0], dy = y - Y[0];
    u = g.u_first_m + dx * g.cos_phi0 + dy * g.sin_phi0;
    v = dy * g.cos_phi0 - dx * g.sin_phi0;
    tx = g.cos_phi0;
    ty = g.sin_phi0;
  } else if (u > u_last) {
    const Real dx = x - X[n - 1], dy = y - Y[n - 1];
    u = u_last + dx * g.cos_phi_end + dy * g.sin_phi_end;
    v = dy * g.cos_phi_end - dx * g.sin_phi_end;
    tx = g.cos_phi_end;
    ty = g.sin_phi_end;
  }
}

// Inside the grid with uniform long sections (the common case), on a prepared grid: the
// bilinear height plus the channels, and the gradient in (u, v) when asked. false: the general
// path decides (a border, explicit v, an unprepared grid, a NaN cell).
template <typename Z>
RTIRE_RMATH_INLINE bool FastCell(const GridRoad& g, const Z* zs, Real u, Real v, Real& z, Real* dz_du,
                                 Real* dz_dv) noexcept {
  const Real fu = (u - g.u_first_m) * g.inv_u_inc;
  const Real fv = (v - g.v_first_m) * g.inv_v_inc;
  if (!(fu >= 0 && fu < g.u_cells && fv >= 0 && fv < g.v_cells)) return false;
  const std::int32_t iu = static_cast<std::int32_t>(fu), iv = static_cast<std::int32_t>(fv);
  const Real t = fu - static_cast<Real>(iu), s = fv - static_cast<Real>(iv);
  const Z* c = zs + (static_cast<std::int64_t>(iu) * g.n_v + iv);
  const Real z00 = static_cast<Real>(c[0]), z01 = static_cast<Real>(c[1]);
  const Real z10 = static_cast<Real>(c[g.n_v]), z11 = static_cast<Real>(c[g.n_v + 1]);
  const Real a = z00 + t * (z10 - z00), b = z01 + t * (z11 - z01);
  Real h = a + s * (b - a) + g.z_mean_m;
  if (std::isnan(h)) return false;
  Real dzu = 0, bank = 0;
  if (g.ref_z_m != nullptr) {
    const Real d = g.ref_z_m[iu + 1] - g.ref_z_m[iu];
    h += g.ref_z_m[iu] + t * d;
    dzu = d;
  }
  if (g.has_bank) {
    bank = g.bank != nullptr ? g.bank[iu] + t * (g.bank[iu + 1] - g.bank[iu]) : g.bank_const;
    h += bank * v;
  }
  z = h;
  if (dz_du != nullptr) {
    *dz_du = ((z10 - z00) + s * ((z11 - z01) - (z10 - z00)) + dzu) * g.inv_u_inc;
    *dz_dv = (b - a) * g.inv_v_inc + bank;
  }
  return true;
}

RTIRE_RMATH_INLINE bool FastCell(const GridRoad& g, Real u, Real v, Real& z, Real* dz_du, Real* dz_dv) noexcept {
  if (!g.prepared || g.v_m != nullptr) return false;
  return g.z_f32_m != nullptr ? FastCell(g, g.z_f32_m, u, v, z, dz_du, dz_dv)
                              : FastCell(g, g.z_f64_m, u, v, z, dz_du, dz_dv);
}

}  // namespace

void GridXYToUV(const GridRoad& g, Real x, Real y, Real& u, Real& v, GridHint* hint) noexcept {
  Real tx = 0, ty = 0;
  XYToUVDir(g, x, y, u, v, tx, ty, hint);
}

namespace {

// The height by the general path (borders, explicit v, NaN cells): out of line, so that the fast
// path's frame stays small.
[[gnu::noinline]] bool GeneralHeight(const GridRoad& g, Real u, Real v, Real& z) noexcept {
  const GridPoint p = EvaluateGridUV(g, u, v);
  z = p.z_m;
  return p.status == GridEval::kOk;
}

RTIRE_RMATH_INLINE bool HeightAtUV(const GridRoad& g, Real u, Real v, Real& z) noexcept {
  return FastCell(g, u, v, z, nullptr, nullptr) || GeneralHeight(g, u, v, z);
}

}  // namespace

namespace {

// A plain grid's height at the fractional cell position (fu, fv): false outside the cells or on
// a NaN cell (the general path then decides).
template <typename Z>
RTIRE_RMATH_INLINE bool PlainHeight(const GridRoad& g, const Z* zs, Real fu, Real fv, Real& z) noexcept {
  if (!(fu >= 0 && fu < g.u_cells && fv >= 0 && fv < g.v_cells)) return false;
  const std::int32_t iu = static_cast<std::int32_t>(fu), iv = static_cast<std::int32_t>(fv);
  const Real t = fu - static_cast<Real>(iu), s = fv - static_cast<Real>(iv);
  const Z* c = zs + (static_cast<std::int64_t>(iu) * g.n_v + iv);
  const Real z00 = static_cast<Real>(c[0]), z01 = static_cast<Real>(c[1]);
  const Real z10 = static_cast<Real>(c[g.n_v]), z11 = static_cast<Real>(c[g.n_v + 1]);
  const Real a = z00 + t * (z10 - z00), b = z01 + t * (z11 - z01);
  const Real h = a + s * (b - a);
  z = h;
  return !std::isnan(h);
}

// A curved line's height: out of line, so that the straight line's path needs no frame. On a
// plain grid the cell position comes straight from the walk's row interval, (i - 1) + frac,
// XYToUVDir's u without its metres; beyond the rows, on a NaN cell or on any other grid
// XYToUVDir and the general path decide.
[[gnu::noinline]] bool CurvedHeight(const GridRoad& g, Real x, Real y, Real& z, GridHint* hint) noexcept {
  if (g.plain) {
    const CurvedPos p = CurvedPosition(g, x, y, hint);
    const Real fu = static_cast<Real>(p.i - 1) + p.frac, fv = (p.v_m - g.v_first_m) * g.inv_v_inc;
    if (g.z_f32_m != nullptr ? PlainHeight(g, g.z_f32_m, fu, fv, z) : PlainHeight(g, g.z_f64_m, fu, fv, z))
      return true;
  }
  Real u = 0, v = 0, tx = 0, ty = 0;
  XYToUVDir(g, x, y, u, v, tx, ty, hint);
  return HeightAtUV(g, u, v, z);
}

}  // namespace

bool GridHeight(const GridRoad& g, Real x, Real y, Real& z, GridHint* hint) noexcept {
  if (g.ref_x_m == nullptr) {
    // Straight (the common case), inline: the projection onto the line.
    const Real dx = x - g.x0_m, dy = y - g.y0_m;
    const Real along = dx * g.cos_phi0 + dy * g.sin_phi0, v = dy * g.cos_phi0 - dx * g.sin_phi0;
    if (g.plain) {
      const Real fu = along * g.inv_u_inc, fv = (v - g.v_first_m) * g.inv_v_inc;
      if (g.z_f32_m != nullptr ? PlainHeight(g, g.z_f32_m, fu, fv, z) : PlainHeight(g, g.z_f64_m, fu, fv, z))
        return true;
    }
    return HeightAtUV(g, g.u_first_m + along, v, z);
  }
  return CurvedHeight(g, x, y, z, hint);
}


namespace {

// GridProfile's row crossings on a plain grid: count rows from k0 in steps of dk, the first at
// s_first with the fraction fv_first across the long sections, ds_m and dfv apart, appended to
// s_m[], z_m[] from index n. false on a NaN cell or beyond the long sections.
template <typename Z>
bool PlainRowNodes(const GridRoad& g, const Z* zs, std::int32_t k0, std::int32_t dk, std::int32_t count,
                   Real s_first, Real ds_m, Real fv_first, Real dfv, std::int32_t& n, Real* s_m,
                   Real* z_m) noexcept {
  const Z* row = zs + static_cast<std::int64_t>(k0) * g.n_v;
  const std::int64_t row_step = static_cast<std::int64_t>(dk) * g.n_v;
  // fv is linear in the step: inside the long sections at both ends, inside at every node.
  const Real fv_last = fv_first + static_cast<Real>(count - 1) * dfv;
  if (count > 0 && !(fv_first >= 0 && fv_first < g.v_cells && fv_last >= 0 && fv_last < g.v_cells)) return false;
  Real step = 0;
  for (std::int32_t i = 0; i < count; ++i, step += 1, row += row_step) {
    const Real fv = fv_first + step * dfv;  // a rounding below 0 truncates to cell 0
    std::int32_t iv = static_cast<std::int32_t>(fv);
    if (iv > g.n_v - 2) iv = g.n_v - 2;  // a rounding up to the last long section
    const Real z0 = static_cast<Real>(row[iv]);
    const Real z = z0 + (fv - static_cast<Real>(iv)) * (static_cast<Real>(row[iv + 1]) - z0);
    if (std::isnan(z)) return false;
    s_m[n] = s_first + step * ds_m;
    z_m[n] = z;
    ++n;
  }
  return true;
}

}  // namespace

std::int32_t GridProfile(const GridRoad& g, Real x, Real y, Real dir_x, Real dir_y, Real s_from, Real s_to,
                         std::int32_t max_nodes, Real* s_m, Real* z_m) noexcept {
  if (!g.prepared || g.ref_x_m != nullptr || g.v_m != nullptr || max_nodes < 2 || !(s_to > s_from)) return 0;
  // u and v at s = 0 and their rates along the line.
  const Real dx = x - g.x0_m, dy = y - g.y0_m;
  const Real u0 = g.u_first_m + (dx * g.cos_phi0 + dy * g.sin_phi0);
  const Real v0 = dy * g.cos_phi0 - dx * g.sin_phi0;
  const Real du_ds = dir_x * g.cos_phi0 + dir_y * g.sin_phi0;
  const Real dv_ds = dir_y * g.cos_phi0 - dir_x * g.sin_phi0;
  // Rows crossed per metre against long sections crossed per metre (false for NaN too).
  if (!(std::abs(du_ds) > 0) || !(std::abs(du_ds) * g.inv_u_inc >= std::abs(dv_ds) * g.inv_v_inc)) return 0;
  const Real fu_from = (u0 + s_from * du_ds - g.u_first_m) * g.inv_u_inc;
  const Real fu_to = (u0 + s_to * du_ds - g.u_first_m) * g.inv_u_inc;
  const Real f_lo = fu_from < fu_to ? fu_from : fu_to, f_hi = fu_from < fu_to ? fu_to : fu_from;
  if (!(f_lo >= 0 && f_hi < g.u_cells)) return 0;
  // The rows strictly between the ends: k_first .. k_last.
  const std::int32_t k_first = static_cast<std::int32_t>(f_lo) + 1;
  std::int32_t k_last = static_cast<std::int32_t>(f_hi);
  if (!(static_cast<Real>(k_last) < f_hi)) --k_last;
  const std::int32_t crossings = k_last >= k_first ? k_last - k_first + 1 : 0;
  if (crossings > max_nodes - 2) return 0;
  std::int32_t n = 0;
  const auto node = [&](Real s) {
    Real z = 0;
    if (!FastCell(g, u0 + s * du_ds, v0 + s * dv_ds, z, nullptr, nullptr)) return false;
    s_m[n] = s;
    z_m[n] = z;
    ++n;
    return true;
  };
  if (!node(s_from)) return 0;
  const Real s_per_row = g.u_inc_m / du_ds;  // signed: s increases with k when du_ds > 0
  std::int32_t k0 = du_ds > 0 ? k_first : k_last, count = crossings;
  const std::int32_t dk = du_ds > 0 ? 1 : -1;
  const auto crossing_s = [&](std::int32_t k) { return s_from + (static_cast<Real>(k) - fu_from) * s_per_row; };
  // Rounding: the nodes strictly increasing, the crossings strictly inside (s_from, s_to).
  while (count > 0 && !(crossing_s(k0) > s_from)) {
    k0 += dk;
    --count;
  }
  while (count > 0 && !(crossing_s(k0 + (count - 1) * dk) < s_to)) --count;
  const Real s_first = crossing_s(k0), ds_m = s_per_row * static_cast<Real>(dk);
  if (g.plain) {
    // Heights only: a node on row k is the row's linear interpolation in v.
    const Real fv_first = (v0 + s_first * dv_ds - g.v_first_m) * g.inv_v_inc, dfv = ds_m * dv_ds * g.inv_v_inc;
    const bool ok = g.z_f32_m != nullptr
                        ? PlainRowNodes(g, g.z_f32_m, k0, dk, count, s_first, ds_m, fv_first, dfv, n, s_m, z_m)
                        : PlainRowNodes(g, g.z_f64_m, k0, dk, count, s_first, ds_m, fv_first, dfv, n, s_m, z_m);
    if (!ok) return 0;
  } else {
    for (std::int32_t i = 0; i < count; ++i)
      if (!node(s_first + static_cast<Real>(i) * ds_m)) return 0;
  }
  return node(s_to) ? n : 0;
}

GridPoint EvaluateGridUV(const GridRoad& g, Real u, Real v) noexcept {
  GridPoint p;
  p.u_m = u;
  p.v_m = v;
  const Real u_last = GridULast(g);
  const Real v_first = VAt(g, 0);
  const Real v_last = GridVLast(g);
  Real z_offset = 0;

  // u: the row interval and the fraction in it. The border offsets add up as in crgEvalz.c:
  // each axis outside its range adds its offset, whatever its mode.
  Real frac_u = (u - g.u_first_m) / g.u_inc_m;
  AxisState su;
  const bool u_out = !(u >= g.u_first_m && u <= u_last);
  if (!UniformBorder(g.border_u, g.u_first_m, u_last, g.u_inc_m, u, frac_u, su)) {
    p.status = GridEval::kOutside;
    return p;
  }
  if (u_out) z_offset += g.border_offset_u_m;
  std::int32_t iu = 0;
  if (su.keep_low) frac_u = 0;
  else UniformCell(frac_u, g.n_u, iu, frac_u);

  // v: the long-section interval and the fraction in it.
  AxisState sv;
  BorderMode mode_v = g.border_v;  // the mode the final offset follows
  std::int32_t iv = 0;
  Real frac_v = 0;
  if (g.v_m == nullptr) {
    frac_v = (v - g.v_first_m) / g.v_inc_m;
    const bool v_out = !(v >= g.v_first_m && v <= v_last);
    if (!UniformBorder(g.border_v, g.v_first_m, v_last, g.v_inc_m, v, frac_v, sv)) {
      p.status = GridEval::kOutside;
      return p;
    }
    if (v_out) z_offset += g.border_offset_v_m;
    if (sv.keep_low) frac_v = 0;
    else UniformCell(frac_v, g.n_v, iv, frac_v);
  } else {
    Real v_pos = v;
    if (v_pos < v_first || v_pos > v_last) {
      sv.in_core = false;
      mode_v = BorderMode::kKeepLast;
      // A position within kVBorderSnap_m of a border is taken as on it (keep-last, offset added).
      if (std::abs(v_pos - v_first) < kVBorderSnap_m) v_pos = v_first;
      else if (std::abs(v_pos - v_last) < kVBorderSnap_m) v_pos = v_last;
      else {
        mode_v = g.border_v;
        if (mode_v == BorderMode::kNone) {
          p.status = GridEval::kOutside;
          return p;
        }
        if (mode_v == BorderMode::kZero) sv.zero = true;
      }
      const Real range = v_last - v_first;
      if (mode_v == BorderMode::kRepeat) {
        if (v_pos > v_last) v_pos = v_first + std::fmod(v_pos - v_last, range);
        else if (v_pos < v_first) v_pos = v_last + std::fmod(v_pos - v_first, range);
        sv.in_core = true;
        if (std::abs(v_pos - v_first) < kVBorderSnap_m) v_pos = v_first;
        else if (std::abs(v_pos - v_last) < kVBorderSnap_m) v_pos = v_last;
      } else if (mode_v == BorderMode::kReflect) {
        if (v_pos > v_last) {
          const Real rem = std::fmod(v_pos - v_last, range);
          const Real rep = std::trunc((v_pos - v_last) / range);
          const bool revert = !(std::fmod(std::abs(rep), Real(2)) > Real(0.5));
          v_pos = revert ? v_last - rem : v_first + rem;
        } else if (v_pos < v_first) {
          const Real rem = std::fmod(v_pos - v_first, range);
          const Real rep = std::trunc((v_pos - v_first) / range);
          const bool revert = std::fmod(std::abs(rep), Real(2)) > Real(0.5);
          v_pos = revert ? v_last + rem : v_first - rem;
        }
        sv.in_core = true;
      }
      z_offset += g.border_offset_v_m;
    }
    // Binary search for v_m[iv] <= v_pos < v_m[iv + 1], iv in [0, n_v - 2].
    std::int32_t lo = 0, hi = g.n_v - 1;
    for (;;) {
      const std::int32_t mid = (lo + hi) / 2;
      if (mid <= lo) break;
      if (v_pos < g.v_m[mid]) hi = mid;
      else lo = mid;
    }
    iv = lo;
    frac_v = (v_pos - g.v_m[iv]) / (g.v_m[iv + 1] - g.v_m[iv]);
    if (frac_v > 1) frac_v = 1;
    else if (frac_v < 0) frac_v = 0;
  }
  Real v_bank = v;  // the v banking multiplies: v (moved by a uniform repeat / reflect), clipped

  // The bilinear height in the cell, in OpenCRG's order of operations.
  const bool zero_value = su.zero || sv.zero;
  Real dz_dfu = 0, dz_dfv = 0;
  Real z = 0;
  if (!zero_value) {
    const Real z00 = ZAt(g, iu, iv);
    const Real z10 = ZAt(g, iu + 1, iv) - z00;
    Real z01 = ZAt(g, iu, iv + 1);
    const Real z11 = ZAt(g, iu + 1, iv + 1) - (z10 + z01);
    z01 -= z00;
    z = (z11 * frac_v + z10) * frac_u + z01 * frac_v + z00;
    if (std::isnan(z)) {
      p.status = GridEval::kNaNCell;
      return p;
    }
    z += g.z_mean_m;
    dz_dfu = z11 * frac_v + z10;
    dz_dfv = z11 * frac_u + z01;
  }
  if (frac_u < 0) frac_u = 0;
  else if (frac_u > 1) frac_u = 1;
  Real dz_du_extra = 0;
  if (g.ref_z_m != nullptr) {
    const Real dz = g.ref_z_m[iu + 1] - g.ref_z_m[iu];
    z += g.ref_z_m[iu] + frac_u * dz;
    dz_du_extra += dz / g.u_inc_m;
  }
  Real bank = 0;
  if (g.has_bank && !su.zero) {
    bank = g.bank != nullptr ? g.bank[iu] + frac_u * (g.bank[iu + 1] - g.bank[iu]) : g.bank_const;
    if (v_bank < v_first) v_bank = v_first;
    else if (v_bank > v_last) v_bank = v_last;
    z += bank * v_bank;
  }
  if (!su.in_core) {
    if (g.border_u == BorderMode::kZero) z = z_offset;
    else if (g.border_u == BorderMode::kKeepLast) z += z_offset;
  } else if (!sv.in_core) {
    if (mode_v == BorderMode::kZero) z = z_offset;
    else if (mode_v == BorderMode::kKeepLast) z += z_offset;
  }
  p.z_m = z;
  // The gradient in (u, v) within the cell; zero along an axis held at its border.
  const Real v_cell = VAt(g, iv + 1) - VAt(g, iv);
  Real dz_du = su.in_core && !zero_value ? dz_dfu / g.u_inc_m + dz_du_extra : Real(0);
  Real dz_dv = sv.in_core && !zero_value ? dz_dfv / v_cell + bank : Real(0);
  if (!su.in_core && g.border_u == BorderMode::kZero) dz_du = dz_dv = 0;
  p.dz_dx = dz_du;  // in (u, v) here; EvaluateGrid turns them into E
  p.dz_dy = dz_dv;
  return p;
}

GridPoint EvaluateGrid(const GridRoad& g, Real x, Real y, GridHint* hint) noexcept {
  Real u = 0, v = 0, tx = 0, ty = 0;
  XYToUVDir(g, x, y, u, v, tx, ty, hint);
  GridPoint p;
  Real dz_du = 0, dz_dv = 0;
  if (FastCell(g, u, v, p.z_m, &dz_du, &dz_dv)) {
    p.status = GridEval::kOk;
  } else {
    p = EvaluateGridUV(g, u, v);
    dz_du = p.dz_dx;  // EvaluateGridUV leaves the (u, v) gradient there
    dz_dv = p.dz_dy;
  }
  p.u_m = u;
  p.v_m = v;
  p.dz_dx = dz_du * tx - dz_dv * ty;
  p.dz_dy = dz_du * ty + dz_dv * tx;
  return p;
}

Status PrepareReferenceLine(const Real* phi, std::int32_t n, Real inc, Real x0, Real y0, bool has_end,
                            Real x_end, Real y_end, Real* x, Real* y) noexcept {
  if (phi == nullptr || x == nullptr || y == nullptr || n < 2 || !(inc > 0)) return Status::kInvalidArgument;
  for (std::int32_t i = 0; i < n; ++i)
    if (!Finite(phi[i])) return Status::kNonFinite;
  x[0] = x0;
  y[0] = y0;
  if (!has_end) {
    for (std::int32_t i = 0; i + 1 < n; ++i) {
      x[i + 1] = x[i] + inc * rmath::inl::Cos(phi[i + 1]);
      y[i + 1] = y[i] + inc * rmath::inl::Sin(phi[i + 1]);
    }
    return Status::kOk;
  }
  // Backward from the end, then forward from the start blended with it (crgLoader.c calcRefLine).
  x[n - 1] = x_end;
  y[n - 1] = y_end;
  for (std::int32_t i = n - 1; i > 0; --i) {
    x[i - 1] = x[i] - inc * rmath::inl::Cos(phi[i]);
    y[i - 1] = y[i] - inc * rmath::inl::Sin(phi[i]);
  }
  x[0] = x0;
  y[0] = y0;
  for (std::int32_t i = 0; i + 1 < n; ++i) {
    const Real f = static_cast<Real>(i + 1) / static_cast<Real>(n - 1);
    x[i + 1] = (1 - f) * (x[i] + inc * rmath::inl::Cos(phi[i + 1])) + f * x[i + 1];
    y[i + 1] = (1 - f) * (y[i] + inc * rmath::inl::Sin(phi[i + 1])) + f * y[i + 1];
  }
  return Status::kOk;
}

Status IntegrateSlope(const Real* slope, std::int32_t n, Real inc, Real z0, bool has_end, Real z_end,
                      Real* z) noexcept {
  if (slope == nullptr || z == nullptr || n < 2 || !(inc > 0)) return Status::kInvalidArgument;
  for (std::int32_t i = 0; i < n; ++i)
    if (!Finite(slope[i])) return Status::kNonFinite;
  z[0] = z0;
  if (!has_end) {
    for (std::int32_t i = 0; i + 1 < n; ++i) z[i + 1] = z[i] + slope[i + 1] * inc;
    return Status::kOk;
  }
  // crgLoader.c calcRefLineZ: backward from the end, then forward blended (its weights as written).
  z[n - 1] = z_end;
  for (std::int32_t i = n - 1; i > 0; --i) z[i - 1] = z[i] - slope[i] * inc;
  z[0] = z0;
  for (std::int32_t i = 0; i + 2 < n; ++i) {
    const Real f = static_cast<Real>(i) / static_cast<Real>(n - 1);
    z[i + 1] = (1 - f) * (z[i] + slope[i + 1] * inc) + f * z[i + 1];
  }
  return Status::kOk;
}

}  // namespace rtire::roads
