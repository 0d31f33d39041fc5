// The rig's table of law properties (see law_traits.h). Each entry says why, from the law's docs.
#include "rig/law_traits.h"

namespace rtire::rig {
namespace {

// The five simple laws form kappa and alpha with |V_x| and return the moment of forward running
// in reverse too (docs/models.md "Reverse running"): M_z is odd in (alpha, gamma), so in the
// antiphase reverse it changes sign, like Harty's wheel-fixed trail.
constexpr const char* kSimpleMzWhy =
    "M_z is the forward-running moment in reverse too (docs/models.md, Reverse running): it changes sign";

}  // namespace

LawTraits TraitsOf(const Model& m) noexcept {
  LawTraits t;
  switch (m.kind) {
    case ModelKind::kNone:
      break;
    case ModelKind::kHarty:
      // harty.md: the contact point moves only with camber; Q33 keeps trail and lead in the
      // wheel's own frame; the combined force is truncated to the ellipse (mu, mu B).
      t.contact_mx_zero_without_camber = true;
      t.mz_mirror_sign = -1;
      t.mz_why = "Harty keeps trail and lead in the wheel's frame (Q33): M_z changes sign";
      break;
    case ModelKind::kMagicFormula:
      // The MF's trail follows the running direction (cos alpha' < 0 in reverse, MFeval): M_z is
      // kept. A file's shifts and PEY3/QEZ4 make the law itself asymmetric between the running
      // directions; the rig measures that on the law (law_reference.h), not here. Its combined
      // slip is not an ellipse: the weighting functions scale the pure-slip forces.
      t.mz_mirror_sign = 1;
      t.mz_why = "the MF's trail follows the running direction (MFeval's cos alpha'): M_z kept";
      t.bound = FrictionBound::kWeighting;
      t.flags_saturation = false;
      break;
    case ModelKind::kLinear:
      t.bound = FrictionBound::kNone;
      t.no_bound_why = "the linear law has no friction bound (docs/models.md section 1)";
      t.flags_saturation = false;
      t.mz_mirror_sign = -1;
      t.mz_why = kSimpleMzWhy;
      break;
    case ModelKind::kHsri:
      t.flags_saturation = false;  // approaches mu F_z asymptotically (docs/models.md section 2)
      t.mz_mirror_sign = -1;
      t.mz_why = kSimpleMzWhy;
      break;
    case ModelKind::kFiala:
      t.camber_force = false;
      t.no_camber_why = "Fiala has no camber force: CGAMMA is read and not used (docs/models.md section 3)";
      t.bound = FrictionBound::kPerAxis;  // no friction circle: |F_x|, |F_y| each <= U F_z
      t.flags_saturation = false;         // it flags only lateral full sliding (|alpha| > alpha*)
      t.mz_mirror_sign = -1;
      t.mz_why = kSimpleMzWhy;
      break;
    case ModelKind::kFoundation:
      t.flags_saturation = false;  // approaches mu F_z asymptotically (docs/models.md section 4)
      t.mz_mirror_sign = -1;
      t.mz_why = kSimpleMzWhy;
      break;
    case ModelKind::kBrush:
      t.mz_mirror_sign = -1;
      t.mz_why = kSimpleMzWhy;
      break;
  }
  return t;
}

}  // namespace rtire::rig
