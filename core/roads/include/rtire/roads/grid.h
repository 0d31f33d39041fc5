// rtire roads: a grid road in the OpenCRG model (roads.md §1), evaluated from caller-owned storage.
//
// Coordinates: u (m) runs along the reference line, v (m) to its left (v > 0 left of the line);
// x, y (m) are the E frame's (ISO 8855, z up). z (m) is up.
//   z(u, v) = bilinear(u, v) of the long sections + z_ref(u) (the slope channel, integrated)
//             + bank(u) * v (v clipped to the long sections' span)
// with OpenCRG's border modes beyond the grid in u and in v, and its z offsets there. A NaN
// cell is reported (GridEval::kNaNCell), never returned as a height.
//
// The grid never owns memory: every array is the caller's (a loaded .crg file, a generated
// road), shared by any number of tyres. Evaluation is pure: the same inputs give the same bits.
#pragma once

#include <cstdint>

#include "rtire/status.h"
#include "rtire/types.h"

namespace rtire::roads {

/// OpenCRG's border modes, with its numeric codes (crgBaseLib.h dCrgBorderMode*).
enum class BorderMode : std::uint8_t {
  kNone = 0,      ///< no height beyond the border (GridEval::kOutside)
  kZero = 1,      ///< height 0 (plus the border offset) beyond the border
  kKeepLast = 2,  ///< the border's value continued (OpenCRG's default)
  kRepeat = 3,    ///< the grid repeated
  kReflect = 4,   ///< the grid mirrored at its border
};

/// A grid road: views of caller-owned arrays and the numbers that describe them. Trivially
/// copyable; ValidateGrid says whether the views are consistent.
struct GridRoad {
  // u: the reference line, n_u rows ("cross sections") from u_first_m every u_inc_m.
  std::int32_t n_u = 0;     ///< number of rows (>= 2)
  Real u_first_m = 0;       ///< u of row 0, m
  Real u_inc_m = 1;         ///< row spacing along the reference line, m (> 0)
  // v: n_v long sections, either uniform (v_m == nullptr) or at explicit positions v_m[0..n_v).
  std::int32_t n_v = 0;     ///< number of long sections (>= 2)
  Real v_first_m = 0;       ///< v of long section 0 (uniform grid), m; the rightmost
  Real v_inc_m = 1;         ///< spacing of the long sections (uniform grid), m (> 0)
  const Real* v_m = nullptr;  ///< explicit positions, strictly increasing, m; nullptr: uniform
  // z: n_u * n_v heights, row by row (z[iu * n_v + iv]), in float or in double (one of them).
  const float* z_f32_m = nullptr;   ///< heights, m (float storage), NaN for a missing cell
  const double* z_f64_m = nullptr;  ///< heights, m (double storage), NaN for a missing cell
  // The reference line in E. Straight (ref_x_m == nullptr): from (x0_m, y0_m) along phi0_rad.
  // Curved: the E position of every row (PrepareReferenceLine integrates a heading channel).
  Real x0_m = 0;            ///< E x of the line's start (u = u_first_m), m
  Real y0_m = 0;            ///< E y of the line's start, m
  Real cos_phi0 = 1;        ///< cos of the heading at the start (from +x_E towards +y_E)
  Real sin_phi0 = 0;        ///< sin of the heading at the start
  Real cos_phi_end = 1;     ///< cos of the heading at the end (curved lines: beyond the end)
  Real sin_phi_end = 0;     ///< sin of the heading at the end
  const Real* ref_x_m = nullptr;  ///< E x of each row's reference point (n_u), m; nullptr: straight
  const Real* ref_y_m = nullptr;  ///< E y of each row's reference point (n_u), m
  // Optional channels, one value per row.
  const Real* ref_z_m = nullptr;  ///< elevation of the reference line (integrated slope), m; or nullptr
  const Real* bank = nullptr;     ///< banking (cross slope, dz/dv), -; nullptr: bank_const
  Real bank_const = 0;            ///< banking when bank == nullptr, -
  bool has_bank = false;          ///< banking applies (a channel or a constant)
  Real z_mean_m = 0;              ///< added to every interpolated height (OpenCRG's channel mean), m
  // Evaluation options ($ROAD_CRG_OPTS).
  BorderMode border_u = BorderMode::kKeepLast;
  BorderMode border_v = BorderMode::kKeepLast;
  Real border_offset_u_m = 0;     ///< z offset beyond the u border (keep-last, zero modes), m
  Real border_offset_v_m = 0;     ///< z offset beyond the v border, m
  Real mu_scale = 1;              ///< road friction scale, -, >= 0
  // Derived by PrepareGrid (the evaluation's fast path inside the grid); not prepared: every
  // query takes the general path, with the same result to rounding.
  bool prepared = false;
  bool plain = false;             ///< prepared, uniform v, no slope, banking or mean: heights only
  Real inv_u_inc = 0;             ///< 1 / u_inc_m, 1/m
  Real inv_v_inc = 0;             ///< 1 / v_inc_m (uniform long sections), 1/m
  Real u_cells = 0;               ///< n_u - 1
  Real v_cells = 0;               ///< n_v - 1
};

/// The outcome of one evaluation.
enum class GridEval : std::uint8_t {
  kOk = 0,
  kOutside,   ///< beyond a border whose mode is kNone: no height
  kNaNCell,   ///< the interpolation touched a NaN cell: no height
};

/// One evaluated point: its road coordinates, height and gradient.
struct GridPoint {
  Real u_m = 0;        ///< along the reference line, m
  Real v_m = 0;        ///< left of the reference line, m
  Real z_m = 0;        ///< height, m (0 unless status == kOk)
  Real dz_dx = 0;      ///< gradient of z along +x_E within the evaluated cell, -
  Real dz_dy = 0;      ///< gradient of z along +y_E, -
  GridEval status = GridEval::kOk;
};

/// A tyre's search hint for curved reference lines: the row interval of its last query. The
/// search converges to the same interval from any start wherever that interval is unique (the
/// point closer to the line than its smallest radius of curvature), so the result does not
/// depend on the hint; the hint only shortens the walk.
struct GridHint {
  std::int32_t row = -1;  ///< -1: no history (a coarse search over every tenth row)
};

/// kOk when every view is consistent: sizes >= 2, increments > 0 and finite, exactly one z
/// storage, explicit v strictly increasing, channels finite, border modes known, mu_scale >= 0.
/// NaN heights are allowed (they are reported per query); nan_cells (if given) counts them.
Status ValidateGrid(const GridRoad& grid, std::int64_t* nan_cells = nullptr) noexcept;

/// ValidateGrid, then the derived values of the fast path (grid.prepared). kOk or ValidateGrid's
/// status (the grid is then left unprepared).
Status PrepareGrid(GridRoad& grid, std::int64_t* nan_cells = nullptr) noexcept;

/// The height alone at (x, y) in E (what the enveloping contact queries): false where
/// EvaluateGrid's status would not be kOk.
bool GridHeight(const GridRoad& grid, Real x_m, Real y_m, Real& z_m, GridHint* hint = nullptr) noexcept;

/// u (m) of the last row.
Real GridULast(const GridRoad& grid) noexcept;
/// v (m) of the leftmost long section.
Real GridVLast(const GridRoad& grid) noexcept;

/// (x, y) in E to (u, v), OpenCRG's crgEvalxy2uv: a projection onto the reference line (for a
/// curved line, the row interval found by a walk, then u interpolated between the normals at
/// its ends), and beyond its ends the extension along the end headings.
void GridXYToUV(const GridRoad& grid, Real x_m, Real y_m, Real& u_m, Real& v_m,
                GridHint* hint = nullptr) noexcept;

/// The height at (u, v), OpenCRG's crgEvaluv2z (border modes, offsets, slope, banking).
GridPoint EvaluateGridUV(const GridRoad& grid, Real u_m, Real v_m) noexcept;

/// The height at (x, y) in E: GridXYToUV then EvaluateGridUV; the gradient in E.
GridPoint EvaluateGrid(const GridRoad& grid, Real x_m, Real y_m, GridHint* hint = nullptr) noexcept;

/// The heights along the line (x_m, y_m) + s (dir_x, dir_y) in E (dir a unit vector), s from
/// s_from_m to s_to_m (m, s_to_m > s_from_m), as a profile linear between its nodes: s_from_m,
/// every crossing of a row (a line u = const) between, s_to_m, in increasing s, each node's
/// height exact. Between two nodes the line stays in one row interval, where the bilinear
/// surface is linear along u: the profile is exact along the reference line and differs from
/// the surface only by the cell's twist times the lateral travel in the interval elsewhere.
/// For a prepared grid with a straight reference line and uniform long sections, on a line
/// that crosses rows at least as often as long sections. Returns the number of nodes (2 ..
/// max_nodes) written to s_m[] and z_m[], or 0 when the grid cannot give the profile this way
/// (any other grid or line, a node beyond the grid or on a NaN cell, more than max_nodes
/// nodes): the caller then queries points.
std::int32_t GridProfile(const GridRoad& grid, Real x_m, Real y_m, Real dir_x, Real dir_y, Real s_from_m,
                         Real s_to_m, std::int32_t max_nodes, Real* s_m, Real* z_m) noexcept;

/// A curved reference line from its heading channel, as OpenCRG's loader builds it: row i+1
/// lies u_inc_m from row i along phi_rad[i+1] (phi_rad[0] is the start heading). With the end
/// point given (has_end), the backward integration from the end and the forward one from the
/// start are blended linearly in the row index. Writes x_m[0..n), y_m[0..n). rmath only.
Status PrepareReferenceLine(const Real* phi_rad, std::int32_t n, Real u_inc_m, Real x0_m, Real y0_m,
                            bool has_end, Real x_end_m, Real y_end_m, Real* x_m, Real* y_m) noexcept;

/// The reference line's elevation from its slope channel, as OpenCRG's loader integrates it:
/// z[i+1] = z[i] + slope[i+1] * u_inc_m from z0_m (has_end: blended with the backward integration
/// from z_end_m). Writes z_m[0..n).
Status IntegrateSlope(const Real* slope, std::int32_t n, Real u_inc_m, Real z0_m, bool has_end,
                      Real z_end_m, Real* z_m) noexcept;

}  // namespace rtire::roads
