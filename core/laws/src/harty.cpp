// Harty (TYR501) force law. Section letters (D, V, M, X, ...) follow ../shared/specs/harty.md §3;
// Q-numbers are the quirks of §7. Internally the original's SAE contact frame is used (x forward,
// y right, z down, F_Z <= 0); the ISO-W mapping is applied once at the end (§1.3).
#include "rtire/laws/harty.h"

#include <algorithm>
#include <cmath>

#include "rmath_inline.h"
#include "law_common.h"  // AllSane, Reject
#include "runtime_entries.h"

namespace rtire::harty {
namespace {

constexpr Real kDeadBandDeg = Real(1e-10);   // |a| below this: no slip-angle force (original)
constexpr Real kClampDeg = Real(80);         // slip-angle clamp of the Fy formula, degrees
constexpr Real kNoLagSigma_m = Real(1e-4);   // relaxation below this length: no lag
constexpr Real kDeepSlipLo = Real(50);       // deep-slip blend STEP on |s| from 50 %...
constexpr Real kDeepSlipHi = Real(100);      // ...to 100 %
constexpr Real kOffGroundFz_N = Real(448);   // original's (unused) off-ground STEP end
constexpr Real kHalfPi = Real(1.5707963267948966);  // camber: tan is monotone below this
constexpr InputLimits kLimits{};             // built once, not per call

// Fortran SIGN(1, x): +1 for x > 0 or +0, -1 for x < 0 or -0.
inline Real Sgn(Real x) noexcept { return std::copysign(Real(1), x); }

// ADAMS cubic STEP weight in [0, 1] (spec §4); callers never evaluate a branch whose weight is 0.
inline Real StepWeight(Real x, Real x0, Real x1) noexcept {
  if (x <= x0) return Real(0);
  if (x >= x1) return Real(1);
  const Real xi = (x - x0) / (x1 - x0);
  return xi * xi * (Real(3) - Real(2) * xi);
}

using laws::Reject;

}  // namespace

Status Validate(const Params& p, LoadError& err) noexcept {
  err = LoadError{};
  const Real fields[] = {p.R0_m, p.width_m, p.Kz_Npm, p.Cz_Nspm, p.crr_m, p.Cmx, p.Cgamma,
                         p.mu_min, p.mu_max, p.sigma_m, p.alpha_c_deg, p.Ay, p.B0, p.Fr_N,
                         p.kB_pN, p.sc_pct, p.Ax, p.tp, p.lgamma_m, p.T};
  if (!laws::AllSane(fields)) return Reject(err, "", laws::kInsaneParameter);
  if (!(p.R0_m > 0)) return Reject(err, "UNLOADED_RADIUS", "must be > 0");
  if (!(p.width_m > 0)) return Reject(err, "WIDTH", "must be > 0");
  if (!(p.Kz_Npm > 0)) return Reject(err, "VERTICAL_STIFFNESS", "must be > 0");
  if (!(p.Cz_Nspm >= 0)) return Reject(err, "VERTICAL_DAMPING", "must be >= 0");
  if (!(p.sigma_m >= 0)) return Reject(err, "RELAXATION_LENGTH", "must be >= 0 (0: no lag)");
  if (!(p.mu_max > 0)) return Reject(err, "UMAX", "must be > 0");
  if (!(p.mu_min >= 0)) return Reject(err, "UMIN", "must be >= 0");
  if (!(p.Cgamma >= 0)) return Reject(err, "CGAMMA", "must be >= 0");
  if (!(p.sc_pct > 0)) return Reject(err, "SLIP_RATIO_CRITICAL", "must be > 0 (0/0 at zero slip, Q25)");
  if (!(p.alpha_c_deg > 0)) return Reject(err, "ALPHA_CRITICAL", "must be > 0 (0/0 at zero slip, Q25)");
  if (!(p.T > 0)) return Reject(err, "LIMIT_CAMBER_ONSET_FRIC", "must be > 0 (camber clip 0/0 at gamma = 0, Q9)");
  if (!(p.T * p.Cgamma < 1))
    return Reject(err, "LIMIT_CAMBER_ONSET_FRIC", "LIMIT_CAMBER_ONSET_FRIC * CGAMMA must be < 1 (Q9)");
  if (!(p.B0 - p.Fr_N * p.kB_pN > 0) && !p.signed_kB)
    return Reject(err, "SCALE_FACTOR_LATERAL", "lateral scale B must be > 0 at zero load (Q26)");
  if (p.signed_kB && !(p.B0 + p.Fr_N * std::abs(p.kB_pN) > 0))
    return Reject(err, "SCALE_FACTOR_LATERAL", "lateral scale B must be > 0 at zero load (Q26)");
  return Status::kOk;
}

namespace {

Derived MakeDerived(const Params& p) noexcept {
  Derived d;
  d.shape_x_sat = -rmath::inl::Expm1(-p.Ax);
  d.shape_y_sat = -rmath::inl::Expm1(-p.Ay);
  d.Ax_per_sc = p.Ax / p.sc_pct;
  d.Ay_per_ac = p.Ay / p.alpha_c_deg;
  d.inv_ac = Real(1) / p.alpha_c_deg;
  d.inv_Kz = Real(1) / p.Kz_Npm;
  d.R0_sq = p.R0_m * p.R0_m;
  d.dmu = p.mu_min - p.mu_max;
  d.tan_c_per_mu = p.Cgamma > 0 ? p.T / p.Cgamma : Real(0);
  d.clip_gain = Real(1) / (Real(1) - p.T * p.Cgamma);
  d.one_m_T = Real(1) - p.T;
  d.one_m_T_Cg = d.one_m_T * p.Cgamma;
  d.T_sq = p.T * p.T;
  d.half_w = p.width_m / Real(2);
  d.e_per_gamma = Real(2) * d.half_w * (p.Cmx - Real(1));
  d.Kxk_per_load = p.mu_max * p.Ax * Real(100) / p.sc_pct;
  d.Kya_per_load = -p.mu_max * p.Ay * kDegPerRad / p.alpha_c_deg;
  d.kappa_sat = p.sc_pct / Real(100);
  d.alpha_sat_rad = p.alpha_c_deg / kDegPerRad;
  return d;
}

}  // namespace

void PrepareInPlace(Prepared& p) noexcept { p.derived = MakeDerived(p); }

Prepared Prepare(const Params& p) noexcept {
  Prepared out;
  static_cast<Params&>(out) = p;
  PrepareInPlace(out);
  return out;
}

Real VerticalForce(const Params& p, Real pen_m, Real pen_rate_mps) noexcept {
  // (V): F_Z = min(0, -Kz*rho - Cz*rho_dot) in SAE, i.e. the load max(0, ...) in ISO.
  const Real load = p.Kz_Npm * pen_m + p.Cz_Nspm * pen_rate_mps;
  return load > 0 ? load : Real(0);
}

Real RawFriction(const Params& p, Real kappa_t, Real alpha_t_rad, Real mu_road) noexcept {
  const Real ta = rmath::inl::Tan(-alpha_t_rad);  // SAE angle; squared below, so the sign is moot
  return mu_road * (p.mu_max + (p.mu_min - p.mu_max) * std::sqrt(kappa_t * kappa_t + ta * ta));
}

LagRates LaggedSlipRates(const Params& p, const SlipInput& in) noexcept {
  LagRates r;
  if (p.sigma_m < kNoLagSigma_m) return r;
  const Real gain = std::abs(in.vx_mps) / p.sigma_m;
  r.dkappa_t_ps = gain * (in.kappa - in.kappa_t);
  r.dalpha_t_radps = gain * (in.alpha_rad - in.alpha_t_rad);
  return r;
}

namespace {

// The SAE slip angle of the force (lagged when the law lags) and its tangent. A public call gives
// the angle (the tangent is taken here); the runtime's LawInput the tangent (the angle is taken).
struct SlipAngle {
  Real alpha_L_rad = 0;  // SAE slip angle, rad (-alpha_t, or -alpha without lag)
  Real tan_alpha_L = 0;  // tan(alpha_L_rad)
};

// tan(gamma), for |gamma| < pi/2: of a public call's angle, or the runtime's sin/cos quotient.
inline Real TanGamma(const SlipInput& in) noexcept { return rmath::inl::Tan(in.gamma_rad); }
inline Real TanGamma(const LawInput& in) noexcept { return in.sin_gamma / in.cos_gamma; }

// (C) Camber force, SAE F_Y gamma part, for mu > 0 and F_Z < 0 (caller guarantees).
// Clip branch in the reduced form of the spec: sgn(g)|F_Z| mu [(1-T) Cg E + T^2/((1-T)E + T)],
// identical to the original's A_INT/B_INT/C_INT expression for mu > 0 and free of its 0/0 (Q2).
// Cost: the onset gamma_c = atan(x), x = T mu / Cg, is compared through tan (monotone on
// [0, pi/2)), so the linear branch needs only the tan(gamma) it uses anyway; the clip branch uses
// 1/cos^2(gamma_c) = 1 + x^2 instead of a cos call. Same values to rounding (bench/README.md).
// `in`: a SlipInput or the runtime's LawInput (TanGamma).
template <class In>
Real CamberForce(const Params& p, const Derived& k, Real FZ, Real mu, const In& in) noexcept {
  if (!(p.Cgamma > 0)) return Real(0);
  const Real gamma = in.gamma_rad;
  const Real tan_c = k.tan_c_per_mu * mu;  // tan(gamma_c), >= 0
  const Real abs_g = std::abs(gamma);
  if (abs_g < kHalfPi) {
    const Real tan_g = TanGamma(in);
    if (std::abs(tan_g) < tan_c) return -FZ * p.Cgamma * tan_g;  // |gamma| < gamma_c
  }
  const Real gamma_c = rmath::inl::Atan(tan_c);
  const Real A = (Real(1) + tan_c * tan_c) * k.clip_gain;  // 1/((1-T Cg) cos^2)
  const Real E = -rmath::inl::Expm1(-A * (abs_g - gamma_c));
  return Sgn(gamma) * std::abs(FZ) * mu * (k.one_m_T_Cg * E + k.T_sq / (k.one_m_T * E + p.T));
}

// Contact length 2 sqrt(R0^2 - (R0 - rho)^2) with the deflection clamped to [0, R0] (Q10: the
// length never turns NaN or shrinks).
Real ContactLength(const Params& p, const Derived& k, Real defl) noexcept {
  const Real r = p.R0_m - defl;
  return Real(2) * std::sqrt(k.R0_sq - r * r);
}

// The runtime's properties at zero slip, which the extras report too: the loaded radius as R_e,
// constant lengths and saturation slips, stiffnesses proportional to the load (B: the lateral
// scale, floored), from the constants Prepare derives at load.
RuntimeProperties HartyPrepared(const Params& p, const Derived& k, const ZeroSlipPoint& z) noexcept {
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

}  // namespace

RuntimeProperties ZeroSlipProperties(const Prepared& p, const ZeroSlipPoint& z) noexcept {
  return HartyPrepared(p, p.derived, z);
}

namespace {

// A public call's slip angle of the force (D: lagged when the law lags) and its tangent.
SlipAngle SlipAngleOf(const Params& p, const SlipInput& in) noexcept {
  SlipAngle an;
  an.alpha_L_rad = p.sigma_m >= kNoLagSigma_m ? -in.alpha_t_rad : -in.alpha_rad;
  an.tan_alpha_L = rmath::inl::Tan(an.alpha_L_rad);
  return an;
}

// The runtime's: the angle from the tangent it gives.
SlipAngle SlipAngleOf(const Params& p, const LawInput& in) noexcept {
  SlipAngle an;
  an.tan_alpha_L = p.sigma_m >= kNoLagSigma_m ? -in.tan_alpha_t : -in.tan_alpha;
  an.alpha_L_rad = rmath::inl::Atan(an.tan_alpha_L);
  return an;
}

// The law on a sanitised input (a SlipInput, or the runtime's LawInput: the fields of the same
// name, and the slip angle by SlipAngleOf), with p's derived constants k (a Prepared's, or
// derived for plain parameters); `out` holds the sanitiser's health bits.
template <class In>
void EvaluateSane(const Params& p, const Derived& k, const In& in, Outputs outputs,
                  ForceOutput& out) noexcept {
  const SlipAngle an = SlipAngleOf(p, in);
  const Real d = in.vx_mps >= 0 ? Real(1) : Real(-1);  // Q21: exactly 0 (and -0) is forward

  // Inputs in the original's SAE frame; its slip is the running-direction one, -V_sx/V_x = d
  // times the ISO slip -V_sx/|V_x| the law is given (ADAMS' ACTCLC).
  const Real FZ = -in.Fz_N;                           // <= 0
  const Real kappa = d * in.kappa;                    // unlagged
  const bool lag = p.sigma_m >= kNoLagSigma_m;        // (D)
  const Real kappa_L = lag ? d * in.kappa_t : kappa;
  const Real alpha_L = an.alpha_L_rad;                // SAE slip angle, lagged
  const Real gamma = in.gamma_rad;                    // same in SAE and ISO
  const Real absFZ = std::abs(FZ);
  const Real defl = std::min(absFZ * k.inv_Kz, p.R0_m);  // Q10

  // (M) friction; rtire floors it at zero (Q1/Q2: the original changes sign and runs away).
  const Real ta_L = an.tan_alpha_L;
  Real mu = in.mu_road * (p.mu_max + k.dmu * std::sqrt(kappa_L * kappa_L + ta_L * ta_L));
  if (!(mu > 0)) {
    if (mu < 0) out.health.Raise(Health::kFrictionFloored);
    mu = 0;
  }

  // (B) lateral scale, floored only in the signed-kB option (Q26).
  Real B = p.B0 + (absFZ - p.Fr_N) * p.kB_pN;
  if (B < p.B_min) B = p.B_min;

  // (A) degrees and clamp.
  const Real a = std::clamp(alpha_L * kDegPerRad, -kClampDeg, kClampDeg);
  const Real abs_a = std::abs(a);

  Real FX = 0, FY = 0, FYs = 0, FYg = 0, TZt = 0;
  const bool grip = mu > 0 && absFZ > 0;  // Q2/Q3: no friction or no load -> no horizontal force
  if (grip) {
    // (X) longitudinal force on the unlagged slip in percent.
    const Real s = Real(100) * kappa;
    const Real abs_s = std::abs(s);
    const Real shape_x = abs_s <= p.sc_pct ? -rmath::inl::Expm1(-k.Ax_per_sc * abs_s) : k.shape_x_sat;
    FX = Sgn(s) * mu * absFZ * shape_x;

    // (Y) lateral force from slip angle and (L, Z) the trail moment.
    if (abs_a > kDeadBandDeg) {
      const bool rising = abs_a <= p.alpha_c_deg;
      const Real shape_y = rising ? -rmath::inl::Expm1(-k.Ay_per_ac * abs_a) : k.shape_y_sat;
      FYs = Sgn(a) * mu * B * FZ * shape_y;
      if (rising) {  // the contact length only where it is used (saves a sqrt otherwise)
        const Real L = ContactLength(p, k, defl);
        TZt = -FYs * (L / Real(6)) * (Real(1) - abs_a * k.inv_ac) * p.tp;
      }
    }

    // (C) camber force; total lateral force before truncation.
    FYg = CamberForce(p, k, FZ, mu, in);
    const Real FY0 = FYs + FYg;
    FY = FY0;

    // (E) friction ellipse and deep slip.
    const Real muFZ = mu * FZ;
    const Real ux = FX / muFZ;
    const Real uy = FY0 / (muFZ * B);
    const Real phi = ux * ux + uy * uy;
    if (phi > 1) {
      out.health.Raise(Health::kSaturated);
      const Real root = std::sqrt(phi);
      const Real FX1 = FX / root;  // Q4: the ratio-preserving projection without dividing by F_X
      const Real FY1 = FY0 / root;
      const Real w = StepWeight(abs_s, kDeepSlipLo, kDeepSlipHi);
      Real FXn = FX1, FYn = FY1;
      if (w > 0) {  // Q5: the Coulomb branch is evaluated only where it is used (kappa != 0 here)
        // tan of the clamped angle: the friction's tan(alpha_L) unless the +-80 deg clamp acted
        // (a / kDegPerRad == alpha_L to rounding when |alpha_L| <= 80 deg).
        const Real tan_a = abs_a < kClampDeg ? ta_L : rmath::inl::Tan(a / kDegPerRad);
        const Real kap = s / Real(100);
        const Real r = std::sqrt(kap * kap + tan_a * tan_a);
        const Real abs_muFZ = std::abs(muFZ);
        const Real FX2 = Sgn(FX) * abs_muFZ * (std::abs(kap) / r);
        const Real FY2 = Sgn(FY0) * abs_muFZ * (std::abs(tan_a) / r);
        FXn = w >= 1 ? FX2 : FX1 + (FX2 - FX1) * w;
        FYn = w >= 1 ? FY2 : FY1 + (FY2 - FY1) * w;
      }
      if (std::abs(FY0) > 0) FYg = FYg * FYn / FY0;  // Q16 guard (phi > 1 implies FY0 != 0)
      FX = FXn;
      FY = FYn;
    }
  }

  // (R) rolling resistance, (O) overturning moment and contact-point shift, (P) camber lead.
  const Real TY = p.crr_m * FZ;
  const Real e = gamma * k.e_per_gamma;
  const Real e_used = std::abs(e) < k.half_w ? e : k.half_w * Sgn(e);
  const Real TX = FZ * e_used;
  Real TZ = TZt - FX * e_used;  // Q32: the unflipped model F_X, as the original
  TZ = TZ + FYg * p.lgamma_m;

  // §1.3 to ISO-W: F_x = d F_X, F_y = -F_Y, F_z = -F_Z, M_x = T_X, M_y = d T_Y, M_z = -T_Z.
  out.Fx_N = d * FX;
  out.Fy_N = -FY;
  out.Fz_N = absFZ;
  out.Mx_Nm = TX;
  out.My_Nm = d * TY;
  out.Mz_Nm = -TZ;
  if (p.offground_fade) {  // optional MSC-template fade (spec §6), off by default
    const Real fade = StepWeight(absFZ, Real(0), kOffGroundFz_N);
    out.Fx_N *= fade;
    out.Fy_N *= fade;
    out.Mx_Nm *= fade;
    out.My_Nm *= fade;
    out.Mz_Nm *= fade;
  }
  if (absFZ <= 0) out.health.Raise(Health::kAirborne);

  // Extras.
  ModelExtras& x = out.extras;
  x.Rl_m = p.R0_m - defl;
  x.Re_m = x.Rl_m;  // Harty 2013 (ACTCLC) forms kappa with the loaded radius
  if (outputs == Outputs::kWrench) return;
  x.rho_m = defl;
  x.contact_length_m = ContactLength(p, k, defl);
  x.contact_width_m = p.width_m;
  x.trail_m = std::abs(FYs) > 0 ? TZt / FYs : Real(0);
  x.mu_x = mu;
  x.mu_y = mu * B;
  x.Cz_Npm = p.Kz_Npm;
  ZeroSlipPoint z;
  z.Fz_N = in.Fz_N;
  z.mu_road = in.mu_road;
  const RuntimeProperties zp = HartyPrepared(p, k, z);  // the extras that equal them: one source
  x.Kxk_N = zp.Kxk_N;
  x.Kya_Nprad = zp.Kya_Nprad;
  x.sigma_x_m = zp.sigma_x_m;
  x.sigma_y_m = zp.sigma_y_m;
  x.kappa_sat = zp.kappa_sat;
  x.alpha_sat_rad = zp.alpha_sat_rad;
}

}  // namespace

ModelGeometry Geometry(const Params& p) noexcept {
  ModelGeometry g;
  g.R0_m = p.R0_m;
  g.width_m = p.width_m;
  g.Kz_Npm = p.Kz_Npm;
  g.Cz_Nspm = p.Cz_Nspm;
  g.Fz_rated_N = p.Fr_N;
  g.Fz_rated_key = "RATED_LOAD";
  return g;
}

// The prepared parameters' constants (the Model's, the common case).
ForceOutput Evaluate(const Prepared& p, const SlipInput& raw, Outputs outputs) noexcept {
  ForceOutput out;
  if (SlipInputWithin(raw, kLimits)) {
    EvaluateSane(p, p.derived, raw, outputs, out);  // no copy of the input
  } else {
    EvaluateSane(p, p.derived, SanitizeSlipInput(raw, kLimits, out.health), outputs, out);
  }
  return out;
}

ForceOutput EvaluateInRuntime(const Prepared& p, const LawInput& in, Outputs outputs) noexcept {
  ForceOutput out;  // the one return value: built in the caller's slot, never copied
  EvaluateSane(p, p.derived, in, outputs, out);
  return out;
}

}  // namespace rtire::harty
