// Which physical properties each force law has, for the rig's checks (docs/rig.md, "Which checks
// apply to which law"). One table, one place: a check whose property the law does not have is
// reported "n/a (reason)", never dropped and never counted as a pass; a check that applies stays
// as strict as for the Harty law. What a law mirrors between forward and reverse is not a trait:
// the rig measures it on the law itself (law_reference.h). The reasons quote docs/models.md and
// docs/magic-formula.md.
#pragma once

#include <cstdint>

#include "rtire/models.h"
#include "rtire/types.h"

namespace rtire::rig {

/// How the law bounds the combined force.
enum class FrictionBound : std::uint8_t {
  kNone = 0,  ///< no bound: the force grows without limit (linear law)
  kEllipse,   ///< (F_x/mu_x F_z)^2 + (F_y/mu_y F_z)^2 <= 1 (a circle when mu_x = mu_y)
  kPerAxis,   ///< |F_x| <= mu_x F_z and |F_y| <= mu_y F_z separately (Fiala: resultant up to sqrt 2)
  kWeighting, ///< the Magic Formula's: weighting functions G_xa, G_yk <= 1, each combined force
              ///< within its pure-slip force (|F_x| <= |F_x0|, |F_y - S_Vyk| <= |F_y0|)
};

struct LawTraits {
  bool camber_force = true;        ///< F_y responds to camber (sign towards the lean)
  const char* no_camber_why = "";  ///< why not, when !camber_force
  FrictionBound bound = FrictionBound::kEllipse;
  const char* no_bound_why = "";   ///< why not, when bound == kNone
  bool flags_saturation = true;    ///< the law raises Health::kSaturated where it truncates; else
                                   ///< "truncation reached" means the bound is approached (>= 90 %)
  bool contact_mx_zero_without_camber = false;  ///< contact M_x is exactly 0 at zero camber
  Real mz_mirror_sign = 1;         ///< reverse M_z = sign * forward M_z; -1: the law keeps its
                                   ///< trail in the wheel's frame, +1: the trail follows the motion
  const char* mz_why = "";         ///< why M_z mirrors with that sign
};

/// The traits of the law `m` runs (pure; from the kind and, where it matters, the parameters).
LawTraits TraitsOf(const Model& m) noexcept;

}  // namespace rtire::rig
