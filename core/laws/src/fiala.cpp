// Fiala (ADAMS) force law: see rtire/laws/fiala.h and docs/models.md §3.
#include "rtire/laws/fiala.h"

#include <cmath>

#include "law_common.h"
#include "runtime_entries.h"
#include "rmath_inline.h"

namespace rtire::fiala {

Status Validate(const Params& p, LoadError& err) noexcept {
  err = LoadError{};
  const Real v[] = {p.R0_m, p.width_m, p.Kz_Npm, p.Cz_Nspm, p.crr_m, p.Cslip_N, p.Calpha_Nprad,
                    p.Cgamma_Nprad, p.mu_min, p.mu_max, p.sigma_x_m, p.sigma_y_m};
  if (!laws::AllSane(v)) return laws::Reject(err, "", laws::kInsaneParameter);
  const bool c = p.classic;
  if (!(p.R0_m > 0)) return laws::Reject(err, c ? "R1" : "UNLOADED_RADIUS", "must be > 0");
  if (!(p.width_m > 0)) return laws::Reject(err, c ? "R2" : "WIDTH", "must be > 0");
  if (!(p.Kz_Npm > 0)) return laws::Reject(err, c ? "CNORMAL" : "VERTICAL_STIFFNESS", "must be > 0");
  if (!(p.Cz_Nspm >= 0)) return laws::Reject(err, c ? "RDR" : "VERTICAL_DAMPING", "must be >= 0");
  if (!(p.crr_m >= 0)) return laws::Reject(err, c ? "CRR" : "ROLLING_RESISTANCE", "must be >= 0");
  if (!(p.Cslip_N > 0)) return laws::Reject(err, "CSLIP", "must be > 0 (S* = U F_z / (2 CSLIP))");
  if (!(p.Calpha_Nprad > 0)) return laws::Reject(err, "CALPHA", "must be > 0 (alpha* = atan(3 U F_z / CALPHA))");
  if (!(p.mu_max > 0)) return laws::Reject(err, c ? "U0" : "UMAX", "must be > 0");
  if (!(p.mu_min >= 0)) return laws::Reject(err, c ? "U1" : "UMIN", "must be >= 0");
  if (!(p.sigma_x_m >= 0)) return laws::Reject(err, "RELAX_LENGTH_X", "must be >= 0");
  if (!(p.sigma_y_m >= 0)) return laws::Reject(err, "RELAX_LENGTH_Y", "must be >= 0");
  return Status::kOk;
}

Real VerticalForce(const Params& p, Real pen_m, Real pen_rate_mps) noexcept {
  return laws::SpringDamperLoad(p.Kz_Npm, p.Cz_Nspm, pen_m, pen_rate_mps);
}

namespace {

// Friction's value from tan(alpha).
Real FrictionOfTan(const Params& p, Real kappa, Real t, Real mu_road) noexcept {
  const Real s = std::sqrt(kappa * kappa + t * t);
  const Real S = s < Real(1) ? s : Real(1);
  return mu_road * (p.mu_max - (p.mu_max - p.mu_min) * S);
}

}  // namespace

Real Friction(const Params& p, Real kappa, Real alpha_rad, Real mu_road) noexcept {
  return FrictionOfTan(p, kappa, rmath::inl::Tan(alpha_rad), mu_road);
}

namespace {

// The law on a sane input (laws::EvaluateChecked): F_z already in out, out.health holding the
// sanitiser's bits.
// tan_a: tan(alpha_t), the slip the lateral force reads (the runtime's LawInput gives it; a
// SlipInput's is taken by the caller). The saturation test |alpha_t| <= alpha_sat is made on the
// tangents (tan is monotone below pi/2).
// Outputs::kWrench: the extras but R_e and R_l left 0 (the contact length's sqrt and
// alpha_sat's atan are the extras' cost).
template <class In>
void EvaluateSane(const Params& p, const In& in, Real tan_a, Outputs outputs, ForceOutput& out) noexcept {
  const Real Fz = in.Fz_N;
  const Real rho = laws::Deflection(Fz, p.Kz_Npm, p.R0_m);
  const Real Rl = laws::SetLoadedRadius(out.extras, p.R0_m, rho, p.Kz_Npm);
  const bool extras = outputs == Outputs::kAll;
  ModelExtras& x = out.extras;
  if (extras) {
    x.contact_length_m = laws::ContactLength(p.R0_m, rho);
    x.contact_width_m = p.width_m;
    x.sigma_x_m = p.sigma_x_m;
    x.sigma_y_m = p.sigma_y_m;
    x.kappa_sat = Real(1);  // F_x keeps growing towards U F_z up to the locked wheel
  }

  Real U = FrictionOfTan(p, in.kappa_t, tan_a, in.mu_road);
  if (U < 0) {  // UMIN >= 0 is validated; mu_road >= 0 sanitised: defensive only
    out.health.Raise(Health::kFrictionFloored);
    U = 0;
  }
  const Real UFz = U * Fz;
  const Real tan_sat = Real(3) * UFz / p.Calpha_Nprad;
  if (extras) {
    x.mu_x = U;
    x.mu_y = U;
    x.Kxk_N = p.Cslip_N;
    x.Kya_Nprad = -p.Calpha_Nprad;
    x.alpha_sat_rad = rmath::inl::Atan(tan_sat);
  }
  if (!(Fz > 0)) {
    out.health.Raise(Health::kAirborne);
    return;
  }

  // Longitudinal: linear up to S*, then the sliding branch (C1 at S*).
  const Real abs_k = std::abs(in.kappa_t);
  const Real S_star = UFz / (Real(2) * p.Cslip_N);
  if (abs_k <= S_star) {
    out.Fx_N = p.Cslip_N * in.kappa_t;
  } else {  // abs_k > S_star >= 0, so abs_k > 0
    out.Fx_N = laws::Sgn(in.kappa_t) * (UFz - UFz * UFz / (Real(4) * abs_k * p.Cslip_N));
  }

  // Lateral and aligning moment: the parabolic brush law with C_Falpha = CALPHA, lever WIDTH.
  const Real abs_tan_a = std::abs(tan_a);
  const Real sa = laws::Sign0(tan_a);
  if (abs_tan_a <= tan_sat && UFz > 0) {
    const Real H = Real(1) - p.Calpha_Nprad * abs_tan_a / (Real(3) * UFz);
    const Real H3 = H * H * H;
    out.Fy_N = -UFz * (Real(1) - H3) * sa;
    out.Mz_Nm = UFz * p.width_m * (Real(1) - H) * H3 * sa;
    const Real Fy_abs = std::abs(out.Fy_N);
    if (extras) x.trail_m = Fy_abs > 0 ? std::abs(out.Mz_Nm) / Fy_abs : p.width_m / Real(3);
  } else {
    out.Fy_N = -UFz * sa;
    out.Mz_Nm = 0;
    if (UFz > 0) out.health.Raise(Health::kSaturated);
  }
  out.My_Nm = -p.crr_m * Fz * laws::RollingDirection(in, Rl);
}

}  // namespace

ForceOutput Evaluate(const Params& p, const SlipInput& raw, Outputs outputs) noexcept {
  return laws::EvaluateChecked(raw, [&p, outputs](const SlipInput& in, ForceOutput& out) noexcept {
    EvaluateSane(p, in, rmath::inl::Tan(in.alpha_t_rad), outputs, out);
  });
}

ForceOutput EvaluateInRuntime(const Params& p, const LawInput& in, Outputs outputs) noexcept {
  return laws::EvaluateWithin(in, [&p, outputs](const LawInput& s, ForceOutput& out) noexcept {
    EvaluateSane(p, s, s.tan_alpha_t, outputs, out);
  });
}

RuntimeProperties ZeroSlipProperties(const Params& p, const ZeroSlipPoint& z) noexcept {
  RuntimeProperties r;
  const Real Fz = z.Fz_N;
  r.Re_m = p.R0_m - laws::Deflection(Fz, p.Kz_Npm, p.R0_m);
  r.sigma_x_m = p.sigma_x_m;
  r.sigma_y_m = p.sigma_y_m;
  r.kappa_sat = Real(1);
  Real U = Friction(p, Real(0), Real(0), z.mu_road);
  if (U < 0) U = 0;
  r.Kxk_N = p.Cslip_N;
  r.Kya_Nprad = -p.Calpha_Nprad;
  r.alpha_sat_rad = rmath::inl::Atan(Real(3) * (U * Fz) / p.Calpha_Nprad);
  return r;
}

ModelGeometry Geometry(const Params& p) noexcept {
  return laws::RigidRingGeometry(p.R0_m, p.width_m, p.Kz_Npm, p.Cz_Nspm);
}

}  // namespace rtire::fiala
