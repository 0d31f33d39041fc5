#include "report/seed002.h"

#include <cstdio>

namespace rtire::report {

Typical TypicalFor(const std::string& key) {
  // Seed 002: "typical values for the cornering stiffness coefficient are 0.12/deg for bias-ply
  // tires and 0.16/deg for radial ply tires"; "a typical CC value would be 0.018/deg for bias-ply
  // tires and 0.008/deg for radial ply tires"; longitudinal force peaks "in a range of 0.10 to
  // 0.15 slip ratio"; a racing tyre peaks "at slip angles in the range of 3-7 deg"; cornering
  // stiffness "around 867 N/deg" (734 N/deg for an FSAE tyre at 1.5 kN); friction above unity
  // (1.6 in its example); the foundation model's trail is l/6.
  if (key == "CS_pdeg") return {"0.12 (bias-ply) to 0.16 (radial)", true, 0.12, 0.16};
  if (key == "CC_pdeg") return {"0.008 (radial) to 0.018 (bias-ply)", true, 0.008, 0.018};
  if (key == "kappa_at_mu_x") return {"0.10 to 0.15", true, 0.10, 0.15};
  if (key == "alpha_at_mu_y_deg") return {"3 to 7 (racing tyre)", true, 3.0, 7.0};
  if (key == "Calpha_Npdeg") return {"about 867 (FSAE: 734 at 1.5 kN)", false, 0, 0};
  if (key == "mu_x_peak" || key == "mu_y_peak") return {"above 1 is common (1.6 in its example)", false, 0, 0};
  if (key == "KCSFV") return {"C_α is largest at F_z = F_nom/KCSFV", false, 0, 0};
  if (key == "trail0_m") return {"l/6 (foundation model); larger at small slip", false, 0, 0};
  return {};
}

std::string OutsideNote(const Typical& t, double v) {
  if (!t.has_range) return "";
  char b[64];
  if (v < t.lo) {
    std::snprintf(b, sizeof b, "below the seed's %g", t.lo);
    return b;
  }
  if (v > t.hi) {
    std::snprintf(b, sizeof b, "above the seed's %g", t.hi);
    return b;
  }
  return "";
}

}  // namespace rtire::report
