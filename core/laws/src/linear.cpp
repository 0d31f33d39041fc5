// Linear tyre law: see rtire/laws/linear.h and docs/models.md §1.
#include "rtire/laws/linear.h"

#include <cmath>

#include "law_common.h"
#include "runtime_entries.h"
#include "rmath_inline.h"

namespace rtire::linear {

Status Validate(const Params& p, LoadError& err) noexcept {
  err = LoadError{};
  const Real v[] = {p.R0_m, p.width_m, p.Kz_Npm, p.Cz_Nspm, p.Fz_nom_N, p.Ckappa_N,
                    p.Calpha_Nprad, p.Cgamma_Nprad, p.CMalpha_Nmprad, p.CMgamma_Nmprad,
                    p.K_load, p.Fx0_N, p.Fy0_N, p.crr_m, p.sigma_x_m, p.sigma_y_m};
  if (!laws::AllSane(v)) return laws::Reject(err, "", laws::kInsaneParameter);
  if (!(p.R0_m > 0)) return laws::Reject(err, "UNLOADED_RADIUS", "must be > 0");
  if (!(p.width_m > 0)) return laws::Reject(err, "WIDTH", "must be > 0");
  if (!(p.Kz_Npm > 0)) return laws::Reject(err, "VERTICAL_STIFFNESS", "must be > 0");
  if (!(p.Cz_Nspm >= 0)) return laws::Reject(err, "VERTICAL_DAMPING", "must be >= 0");
  if (!(p.Fz_nom_N > 0)) return laws::Reject(err, "FNOMIN", "must be > 0");
  if (!(p.Ckappa_N >= 0)) return laws::Reject(err, "LONGITUDINAL_STIFFNESS", "must be >= 0");
  if (!(p.Calpha_Nprad >= 0)) return laws::Reject(err, "CORNERING_STIFFNESS", "must be >= 0 (ISO: F_y = -C_alpha alpha)");
  if (!(p.K_load >= 0)) return laws::Reject(err, "LOAD_SENSITIVITY", "must be >= 0");
  if (!(p.crr_m >= 0)) return laws::Reject(err, "ROLLING_RESISTANCE", "must be >= 0");
  if (!(p.sigma_x_m >= 0)) return laws::Reject(err, "RELAX_LENGTH_X", "must be >= 0");
  if (!(p.sigma_y_m >= 0)) return laws::Reject(err, "RELAX_LENGTH_Y", "must be >= 0");
  return Status::kOk;
}

Real VerticalForce(const Params& p, Real pen_m, Real pen_rate_mps) noexcept {
  return laws::SpringDamperLoad(p.Kz_Npm, p.Cz_Nspm, pen_m, pen_rate_mps);
}

Real LoadFactor(const Params& p, Real Fz_N) noexcept {
  const Real r = Fz_N / p.Fz_nom_N;
  switch (p.load_law) {
    case LoadLaw::kConstant: return Real(1);
    case LoadLaw::kLoadProportional: return r;
    case LoadLaw::kExponential: return r * rmath::inl::Exp(-p.K_load * (r - Real(1)));
  }
  return Real(1);
}

namespace {

// The law on a sane input (laws::EvaluateChecked): F_z already in out, out.health holding the
// sanitiser's bits.
// The law on a sane input: a SlipInput, or the runtime's LawInput (the fields of the same name);
// s_alpha the slip term of F_y and M_z, tan(alpha_t) or alpha_t (Params::use_tan_alpha).
template <class In>
void EvaluateSane(const Params& p, const In& in, Real s_alpha, Outputs outputs, ForceOutput& out) noexcept {
  const Real Fz = in.Fz_N;
  const Real rho = laws::Deflection(Fz, p.Kz_Npm, p.R0_m);
  const Real Rl = laws::SetLoadedRadius(out.extras, p.R0_m, rho, p.Kz_Npm);
  const bool extras = outputs == Outputs::kAll;  // kWrench: the extras but R_e and R_l left 0
  ModelExtras& x = out.extras;
  if (extras) {
    x.contact_length_m = laws::ContactLength(p.R0_m, rho);
    x.contact_width_m = p.width_m;
    laws::SetZeroSlipExtras(ZeroSlipProperties(p, laws::PointAt(Fz, in.mu_road)), x);
  }
  if (!(Fz > 0)) {
    out.health.Raise(Health::kAirborne);
    return;
  }
  const Real g = LoadFactor(p, Fz);
  out.Fx_N = g * p.Ckappa_N * in.kappa_t + p.Fx0_N;
  out.Fy_N = -g * (p.Calpha_Nprad * s_alpha + p.Cgamma_Nprad * in.gamma_rad) + p.Fy0_N;
  out.Mz_Nm = g * (p.CMalpha_Nmprad * s_alpha + p.CMgamma_Nmprad * in.gamma_rad);
  out.My_Nm = -p.crr_m * Fz * laws::RollingDirection(in, Rl);
  if (!extras) return;
  x.trail_m = p.Calpha_Nprad > 0 ? p.CMalpha_Nmprad / p.Calpha_Nprad : Real(0);
  x.mu_x = in.mu_road;
  x.mu_y = in.mu_road;
}

}  // namespace

ForceOutput Evaluate(const Params& p, const SlipInput& raw, Outputs outputs) noexcept {
  return laws::EvaluateChecked(raw, [&p, outputs](const SlipInput& in, ForceOutput& out) noexcept {
    // tan(alpha) is finite for |alpha| <= pi/2 in floating point (sanitised bound).
    const Real s_alpha = p.use_tan_alpha ? rmath::inl::Tan(in.alpha_t_rad) : in.alpha_t_rad;
    EvaluateSane(p, in, s_alpha, outputs, out);
  });
}

ForceOutput EvaluateInRuntime(const Params& p, const LawInput& in, Outputs outputs) noexcept {
  return laws::EvaluateWithin(in, [&p, outputs](const LawInput& s, ForceOutput& out) noexcept {
    const Real s_alpha = p.use_tan_alpha ? s.tan_alpha_t : rmath::inl::Atan(s.tan_alpha_t);
    EvaluateSane(p, s, s_alpha, outputs, out);
  });
}

RuntimeProperties ZeroSlipProperties(const Params& p, const ZeroSlipPoint& z) noexcept {
  RuntimeProperties r;
  r.Re_m = p.R0_m - laws::Deflection(z.Fz_N, p.Kz_Npm, p.R0_m);
  r.sigma_x_m = p.sigma_x_m;
  r.sigma_y_m = p.sigma_y_m;
  r.kappa_sat = Real(1);            // no saturation: the slip limit of the definition
  r.alpha_sat_rad = laws::kHalfPi;  // no saturation
  if (!(z.Fz_N > 0)) return r;  // the law reports no stiffness without load
  const Real g = LoadFactor(p, z.Fz_N);
  r.Kxk_N = g * p.Ckappa_N;
  r.Kya_Nprad = -g * p.Calpha_Nprad;
  return r;
}

ModelGeometry Geometry(const Params& p) noexcept {
  ModelGeometry g = laws::RigidRingGeometry(p.R0_m, p.width_m, p.Kz_Npm, p.Cz_Nspm);
  g.Fz_rated_N = p.Fz_nom_N;
  g.Fz_rated_key = "FNOMIN";
  return g;
}

}  // namespace rtire::linear
