// The report's plots: steady-state curves of one tyre (pure functions of the law) and the
// figures that overlay several tyres (rendered by plot/svg.h). ISO-W signs throughout; every
// evaluation at forward running (see characteristics.h on the slip convention).
#pragma once

#include <string>
#include <vector>

#include "report/characteristics.h"
#include "plot/svg.h"

namespace rtire::report {

struct Curve {
  std::vector<double> x, y;
};

/// The curves at one load.
struct LoadCurves {
  double Fz_N = 0;
  Curve fy_alpha;         ///< F_y (N) vs alpha (deg), gamma 0
  Curve fy_alpha_camber;  ///< F_y (N) vs alpha (deg) at the plot camber
  Curve fx_kappa;         ///< F_x (N) vs kappa (-)
  Curve mz_alpha;         ///< M_z (N m) vs alpha (deg)
  Curve trail_alpha;      ///< -M_z/F_y (mm) vs alpha (deg), alpha > 0 where |F_y| > 1e-3 F_z
};

/// F_x vs F_y at one kappa, alpha swept (the combined-slip friction ellipse).
struct EllipseCurve {
  double kappa = 0;
  Curve fx_fy;  ///< x: F_y (N), y: F_x (N)
};

struct TyreCurves {
  std::string name;
  double camber_rad = 0;             ///< camber of fy_alpha_camber, rad
  double ellipse_Fz_N = 0;           ///< load of the ellipse, N
  std::vector<LoadCurves> loads;
  std::vector<EllipseCurve> ellipse;
  Curve Calpha_Fz;   ///< C_alpha (N/deg) vs F_z (N)
  Curve CS_Fz;       ///< CS (1/deg) vs F_z (N)
  Curve mux_Fz;      ///< peak mu_x vs F_z (N); only the loads with an interior peak
  Curve muy_Fz;      ///< peak mu_y vs F_z (N); the same
  Curve Fz_defl;     ///< F_z (N) vs deflection (mm)
};

/// Every curve of one tyre: at `loads` (N), the ellipse at `Fz_nom_N`, the F_z sweeps from 0.25
/// to 2 x Fz_nom_N (or to the largest of `loads` when that is higher).
TyreCurves ComputeCurves(const std::string& name, const Model& m, const Conditions& c,
                         const std::vector<double>& loads, double Fz_nom_N, double camber_rad);

struct NamedFigure {
  std::string file;  ///< e.g. "fy_alpha.svg"
  plot::Figure figure;
};

/// The report's figures, several tyres overlaid (colour: load or slip; dash: tyre).
std::vector<NamedFigure> BuildFigures(const std::vector<TyreCurves>& tyres);

}  // namespace rtire::report
