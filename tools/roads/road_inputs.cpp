#include "roads/road_inputs.h"

#include <cstdint>

#include "roads/road_make.h"

namespace rtire::tools {

bool LoadGridRoad(const std::string& source, bool mods, crg::CrgRoad& road, std::string& error) {
  crg::CrgData d;
  if (!LoadRoadSource(source, d, error)) return false;
  crg::CrgError err;
  crg::CrgLoadOptions opts;
  opts.default_modifiers = mods;
  if (!road.Build(d, opts, err)) {
    error = source + ": " + err.Format();
    return false;
  }
  return true;
}

bool CamsFromTyre(const LoadedTyre& t, roads::CamGeometry& geo, std::string& error) {
  const auto num = [&](const char* key, double fallback) {
    const tir::Entry* e = t.doc->Find("", key);
    return e != nullptr && e->kind == tir::ValueKind::kNumber ? e->number : fallback;
  };
  // Radius, width, stiffness and rated load as the law read them (SI whatever the file's units).
  const ModelGeometry g = Geometry(t.model);
  const double r0 = static_cast<double>(g.R0_m), width = g.width_m > 0 ? static_cast<double>(g.width_m) : 0.2;
  const double fz = g.Fz_rated_N > 0 ? static_cast<double>(g.Fz_rated_N) : num("FNOMIN", 4000);
  const double cz = g.Kz_Npm > 0 ? static_cast<double>(g.Kz_Npm) : 2e5;
  if (!(r0 > 0) || !(cz > 0) || !(fz > 0)) {
    error = t.name + " needs an unloaded radius, a rated load and a vertical stiffness > 0";
    return false;
  }
  roads::EllipsFactors f;
  f.shift = static_cast<Real>(num("ELLIPS_SHIFT", static_cast<double>(f.shift)));
  f.length = static_cast<Real>(num("ELLIPS_LENGTH", static_cast<double>(f.length)));
  f.height = static_cast<Real>(num("ELLIPS_HEIGHT", static_cast<double>(f.height)));
  f.order = static_cast<Real>(num("ELLIPS_ORDER", static_cast<double>(f.order)));
  f.max_step_m = static_cast<Real>(num("ELLIPS_MAX_STEP", static_cast<double>(f.max_step_m)));
  f.n_width = static_cast<std::int32_t>(num("ELLIPS_NWIDTH", f.n_width));
  f.n_length = static_cast<std::int32_t>(num("ELLIPS_NLENGTH", f.n_length));
  const tir::Entry* q1 = t.doc->Find("", "Q_RA1");
  const tir::Entry* q2 = t.doc->Find("", "Q_RA2");
  const Real a_c = q1 != nullptr && q2 != nullptr
                       ? roads::MfContactHalfLength(static_cast<Real>(r0), static_cast<Real>(fz), static_cast<Real>(cz),
                                                    static_cast<Real>(q1->number), static_cast<Real>(q2->number))
                       : roads::DiscContactHalfLength(static_cast<Real>(r0), static_cast<Real>(fz), static_cast<Real>(cz));
  geo = roads::CamGeometryFromFactors(f, static_cast<Real>(r0), static_cast<Real>(width), a_c);
  return true;
}

}  // namespace rtire::tools
