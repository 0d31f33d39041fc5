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
      // kept. Its fitted coefficients may describe a tyre that is not symmetric in the sign of the
      // slip angle: PEY3 (E_y with sgn alpha_y, A12) and QEZ4 (E_t with atan(B_t C_t alpha_t),
      // A59). rtire follows MFeval (alpha* = tan(alpha) sgn(V_x) in reverse), so a file with them
      // gives a reverse F_y, M_z that is not the forward one mirrored (M_x follows F_y through
      // QSX3): the tyre's fitted asymmetry, not an error. Measured on mf61_car (PEY3 = 0.05,
      // QEZ4 = 0.2): M_z up to 13 % of its peak, F_y and M_x 0.2 %; with both zero every channel
      // mirrors to 1e-6.
      t.mz_mirror_sign = 1;
      t.mz_why = "the MF's trail follows the running direction (MFeval's cos alpha'): M_z kept";
      // With camber, M_z also carries the residual torque's camber terms, which change sign with
      // gamma in the antiphase reverse while the trail term keeps its sign: no single mirror sign
      // (tests/rig: RigLaws.MagicFormulaMirrorExemptionIsExactlyThePey3AndQez4Asymmetry measures
      // up to 2.8e-2 of the M_z peak with PEY3 = QEZ4 = 0 in camber_slip, 0 without camber).
      t.mz_mirrors = false;
      t.no_mz_mirror_why =
          "the MF's trail term keeps its sign in reverse, its camber residual torque does not; docs/rig.md";
      if (m.mf.PEY3 < 0 || m.mf.PEY3 > 0 || m.mf.QEZ4 < 0 || m.mf.QEZ4 > 0) {
        t.lateral_mirrors = false;
        t.no_lateral_mirror_why =
            "the file's PEY3/QEZ4 make the MF asymmetric in the sign of the slip angle; docs/rig.md";
      }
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
      // models.md section 2: M_z = -F_y n_y - F_x y_c + C_Mgamma gamma. The trail and camber terms
      // are odd in (alpha, gamma) (they change sign in the antiphase reverse); -F_x y_c is a product
      // of two odd factors and keeps its sign: no single mirror sign exists once F_x != 0.
      t.mz_mirrors = false;
      t.no_mz_mirror_why =
          "HSRI's M_z = -F_y n_y - F_x y_c: the trail term changes sign in reverse, the F_x y_c term "
          "does not (docs/models.md section 2)";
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
