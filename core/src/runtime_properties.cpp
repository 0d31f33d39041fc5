// The laws' runtime properties at zero slip (models.h ZeroSlipProperties). The tyre runtime needs
// R_e, the relaxation lengths, the zero-slip stiffnesses and the saturation slips before each
// step's evaluation. It used to evaluate the whole law at zero slip for them (a second law call
// per step); these are the same expressions, in the same order, as each law's extras, so the
// values are bit-identical (tests/models/test_runtime_properties.cpp checks every shipped tyre
// against Evaluate(...).extras at several loads). A law that changes its extras must change its
// function here too; that test fails otherwise.
#include <cmath>

#include "models/law_common.h"
#include "rmath_inline.h"
#include "rtire/models.h"

namespace rtire {
namespace {

// SanitizeSlipInput's per-field rule (model.cpp Clean): in range as is, non-finite -> safe,
// else clamped. The runtime passes finite in-range values, so this is two compares per field.
Real Clean(Real v, Real safe, Real lo, Real hi) noexcept {
  if (v >= lo && v <= hi) return v;
  if (!std::isfinite(v)) return safe;
  return v < lo ? lo : hi;
}

// Harty (core/src/models/harty.cpp, "Extras"): the loaded radius as R_e, constant lengths and
// saturation slips, stiffnesses proportional to the load (B: the lateral scale, floored), from
// the constants Prepare derives at load.
RuntimeProperties HartyPrepared(const harty::Params& p, const ZeroSlipPoint& z) noexcept {
  const harty::Params::Derived& k = p.derived;
  RuntimeProperties r;
  const Real absFZ = std::abs(-z.Fz_N);
  const Real defl = std::min(absFZ * k.inv_Kz, p.R0_m);
  r.Re_m = p.R0_m - defl;
  Real B = p.B0 + (absFZ - p.Fr_N) * p.kB_pN;
  if (B < p.B_min) B = p.B_min;
  r.Kxk_N = z.mu_road * absFZ * k.Kxk_per_load;
  r.Kya_Nprad = z.mu_road * B * absFZ * k.Kya_per_load;
  r.sigma_x_m = p.sigma_m;
  r.sigma_y_m = p.sigma_m;
  r.kappa_sat = k.kappa_sat;
  r.alpha_sat_rad = k.alpha_sat_rad;
  return r;
}

RuntimeProperties Harty(const harty::Params& p, const ZeroSlipPoint& z) noexcept {
  if (p.derived.ready) return HartyPrepared(p, z);
  harty::Params q = p;  // hand-built parameters: prepared on a copy, as harty::Evaluate does
  harty::Prepare(q);
  return HartyPrepared(q, z);
}

RuntimeProperties Linear(const linear::Params& p, const ZeroSlipPoint& z) noexcept {
  RuntimeProperties r;
  r.Re_m = p.R0_m - laws::Deflection(z.Fz_N, p.Kz_Npm, p.R0_m);
  r.sigma_x_m = p.sigma_x_m;
  r.sigma_y_m = p.sigma_y_m;
  r.kappa_sat = Real(1);
  r.alpha_sat_rad = laws::kHalfPi;
  if (!(z.Fz_N > 0)) return r;  // the law reports no stiffness without load
  const Real g = linear::LoadFactor(p, z.Fz_N);
  r.Kxk_N = g * p.Ckappa_N;
  r.Kya_Nprad = -g * p.Calpha_Nprad;
  return r;
}

RuntimeProperties Hsri(const hsri::Params& p, const ZeroSlipPoint& z) noexcept {
  RuntimeProperties r;
  const Real Fz = z.Fz_N;
  r.Re_m = p.R0_m - hsri::DeflectionAt(p, Fz);
  const Real Ca = hsri::CorneringStiffness(p, Fz);
  const Real muFz = p.mu * z.mu_road * Fz;
  r.Kxk_N = p.Ckappa_N;
  r.Kya_Nprad = -Ca;
  r.sigma_x_m = p.sigma_x_m;
  r.sigma_y_m = p.sigma_y_given ? p.sigma_y_m : Ca / p.cy_Npm;
  r.kappa_sat = Real(2) * muFz / (p.Ckappa_N + Real(2) * muFz);
  r.alpha_sat_rad = Ca > 0 ? rmath::inl::Atan(Real(2) * muFz / Ca) : laws::kHalfPi;
  return r;
}

RuntimeProperties Fiala(const fiala::Params& p, const ZeroSlipPoint& z) noexcept {
  RuntimeProperties r;
  const Real Fz = z.Fz_N;
  r.Re_m = p.R0_m - laws::Deflection(Fz, p.Kz_Npm, p.R0_m);
  r.sigma_x_m = p.sigma_x_m;
  r.sigma_y_m = p.sigma_y_m;
  r.kappa_sat = Real(1);
  Real U = fiala::Friction(p, Real(0), Real(0), z.mu_road);
  if (U < 0) U = 0;
  r.Kxk_N = p.Cslip_N;
  r.Kya_Nprad = -p.Calpha_Nprad;
  r.alpha_sat_rad = rmath::inl::Atan(Real(3) * (U * Fz) / p.Calpha_Nprad);
  return r;
}

RuntimeProperties Foundation(const foundation::Params& p, const ZeroSlipPoint& z) noexcept {
  RuntimeProperties r;
  const Real Fz = z.Fz_N;
  r.Re_m = p.R0_m - laws::Deflection(Fz, p.Kz_Npm, p.R0_m);
  const Real l = foundation::ContactLength(p, Fz);
  const Real muFz = p.mu * z.mu_road * Fz;
  const Real l2 = l * l;
  r.Kxk_N = Real(0.5) * p.cx_Npm2 * l2;
  r.Kya_Nprad = -Real(0.5) * p.cy_Npm2 * l2;
  r.sigma_x_m = p.sigma_given ? p.sigma_x_m : Real(0.5) * l;
  r.sigma_y_m = p.sigma_given ? p.sigma_y_m : Real(0.5) * l;
  r.kappa_sat = l2 > 0 ? Real(4) * muFz / (p.cx_Npm2 * l2) : Real(1);
  r.alpha_sat_rad = l2 > 0 ? rmath::inl::Atan(Real(4) * muFz / (p.cy_Npm2 * l2)) : laws::kHalfPi;
  if (r.kappa_sat > 1) r.kappa_sat = 1;
  return r;
}

RuntimeProperties Brush(const brush::Params& p, const ZeroSlipPoint& z) noexcept {
  RuntimeProperties r;
  const Real Fz = z.Fz_N;
  r.Re_m = p.R0_m - laws::Deflection(Fz, p.Kz_Npm, p.R0_m);
  const Real a = brush::HalfLength(p, Fz);
  const Real muFz = p.mu * z.mu_road * Fz;
  const Real a2 = a * a;
  r.Kxk_N = Real(2) * p.cpx_Npm2 * a2;
  r.Kya_Nprad = -Real(2) * p.cpy_Npm2 * a2;
  r.sigma_x_m = p.sigma_given ? p.sigma_x_m : a;
  r.sigma_y_m = p.sigma_given ? p.sigma_y_m : a;
  r.kappa_sat = Real(1);
  r.alpha_sat_rad = laws::kHalfPi;
  if (!(Fz > 0) || !(a > 0) || !(muFz > 0)) return r;  // the law stops before its limits
  const Real th_x = Real(2) * p.cpx_Npm2 * a2 / (Real(3) * muFz);
  const Real th_y = Real(2) * p.cpy_Npm2 * a2 / (Real(3) * muFz);
  const Real sx_sl = Real(1) / th_x;
  r.kappa_sat = sx_sl < 1 ? sx_sl / (Real(1) - sx_sl) : Real(1);
  r.alpha_sat_rad = rmath::inl::Atan(Real(1) / th_y);
  return r;
}

}  // namespace

RuntimeProperties ZeroSlipProperties(const Model& m, Real Fz_N, Real gamma_rad, Real vx_mps,
                                     Real omega_radps, Real p_pa, Real mu_road) noexcept {
  constexpr InputLimits lim{};  // every law sanitises with the default limits
  ZeroSlipPoint z;
  z.Fz_N = Clean(Fz_N, Real(0), Real(0), lim.Fz_max_N);
  z.mu_road = Clean(mu_road, Real(1), Real(0), lim.mu_road_max);
  // Only the Magic Formula's properties depend on camber, speed, spin and pressure.
  if (m.kind == ModelKind::kMagicFormula) {
    z.gamma_rad = Clean(gamma_rad, Real(0), -lim.gamma_max_rad, lim.gamma_max_rad);
    z.vx_mps = Clean(vx_mps, Real(0), -lim.vx_max_mps, lim.vx_max_mps);
    z.omega_radps = Clean(omega_radps, Real(0), -lim.omega_max_radps, lim.omega_max_radps);
    z.p_pa = Clean(p_pa, Real(0), -lim.p_max_pa, lim.p_max_pa);
  }
  switch (m.kind) {
    case ModelKind::kHarty: return Harty(m.harty, z);
    case ModelKind::kMagicFormula: return mf::ZeroSlipProperties(m.mf, z, m.mf.options);
    case ModelKind::kLinear: return Linear(m.linear, z);
    case ModelKind::kHsri: return Hsri(m.hsri, z);
    case ModelKind::kFiala: return Fiala(m.fiala, z);
    case ModelKind::kFoundation: return Foundation(m.foundation, z);
    case ModelKind::kBrush: return Brush(m.brush, z);
    case ModelKind::kNone: break;
  }
  return RuntimeProperties{};
}

}  // namespace rtire
