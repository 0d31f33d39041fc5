// Magic Formula evaluation, following MFeval 4.0's Solver.fullSteadyState point by point
// (../shared/specs/magic-formula.md §2-§10 give the equations and their sources). Where MFeval
// is not finite (0/0, x/0) rtire takes the limit instead; each such place says "rtire:" and is
// listed in docs/magic-formula.md with its test.
#include <algorithm>
#include <cmath>
#include <limits>

#include "rtire/models/mf.h"

namespace rtire::mf {
namespace {

constexpr Real kPi = Real(3.14159265358979323846);
constexpr Real kTiny = std::numeric_limits<Real>::min();  // floor of a denominator that must not be 0
constexpr Real kEps = Real(1e-6);          // MFeval's epsilon for the D, Kya and Vc guards (4.E6a)
constexpr Real kEpsWeight = Real(1e-12);   // rtire: floor of |Gxa0|, |Gyk0| (MFeval: none)
constexpr Real kEpsTurn = Real(1e-12);     // rtire: R0 |phit| below which zeta7 takes its limit
constexpr Real kRhoAtZeroLoad_m = Real(1e-6);  // MFeval: rho := 1e-6 m at Fz = 0 for Cz = Fz/rho
constexpr Real kDoubleEps = Real(2.220446049250313e-16);  // MATLAB eps added to a given omega
constexpr int kReMaxIter = 12;             // bound of MFeval's Re fixed point (|dRe| < 1e-9)
constexpr Real kReTol_m = Real(1e-9);
constexpr int kRlNewtonSteps = 5;          // fixed cost of the MF 6.2 loaded-radius solve
constexpr Real kMuScaleFloor = Real(1e-6);  // rtire: lambda*_muy floor where it divides (Bt, Br)

// MATLAB sign(): 0 at 0.
inline Real Sgn0(Real x) noexcept { return x > 0 ? Real(1) : (x < 0 ? Real(-1) : Real(0)); }
// MFeval's guarded sign: sign(0) := 1.
inline Real Sgn1(Real x) noexcept { return x < 0 ? Real(-1) : Real(1); }
inline bool IsZero(Real x) noexcept { return !(x < 0) && !(x > 0); }

// sin/cos Magic Formula shapes: D sin(C atan(Bx - E(Bx - atan Bx))) without D.
inline Real SinShape(Real B, Real C, Real E, Real x) noexcept {
  const Real bx = B * x;
  return std::sin(C * std::atan(bx - E * (bx - std::atan(bx))));
}
inline Real CosShape(Real B, Real C, Real E, Real x) noexcept {
  if (IsZero(x)) return 1;  // cos(C atan(0)) (saves the library calls at zero shifts)
  const Real bx = B * x;
  return std::cos(C * std::atan(bx - E * (bx - std::atan(bx))));
}
// cos(atan(x)) = 1/sqrt(1 + x^2) (MFeval writes the composition; equal to rounding).
inline Real CosAtan(Real x) noexcept { return 1 / std::sqrt(1 + x * x); }

// x^y for the MF's real exponents: exp(y log x) for x > 0 (a fraction of pow's cost; equal to
// rounding), pow's own special cases otherwise.
inline Real PowPos(Real x, Real y) noexcept { return x > 0 ? std::exp(y * std::log(x)) : std::pow(x, y); }

// Divides by den, floored at eps in magnitude (sign kept, sgn(0) := +).
inline Real SafeDiv(Real num, Real den, Real eps) noexcept {
  const Real mag = std::max(std::abs(den), eps);
  return num / (den < 0 ? -mag : mag);
}

// x, but at least eps in magnitude (sign kept, sgn(0) := +).
inline Real FloorMagnitude(Real x, Real eps) noexcept {
  return std::abs(x) < eps ? (x < 0 ? -eps : eps) : x;
}

// Everything the force functions share for one evaluation point.
struct Point {
  Real Fz = 0;       // load after FZMAX (forces), N
  Real Fz_M = 0;     // load for Dt/Dr/Mzp: FZMIN floor in limit mode, N
  Real dfz = 0, dpi = 0;
  Real kappa = 0;    // clipped, low-speed reduced
  Real alpha = 0;    // clipped, low-speed reduced, rad
  Real gamma = 0;    // clipped, rad
  Real alpha_s = 0;  // alpha* (rad or tan alpha)
  Real gamma_s = 0;  // gamma*
  Real vx = 0;       // m/s (unclipped)
  Real phi = 0;      // spin (turn slip), 1/m
  Real phit = 0;     // processed turn slip, 1/m
  Real tan_alpha = 0;
  Real eps_gamma = 0;
  Real smooth = 1;   // low-speed "reductionSmooth" (1 above VXLOW)
  Real lmux = 1, lmuy = 1;  // lambda*_mu (= lambda'_mu: LMUV = 0, A_mu = 1)
  bool low_speed = false;
  bool limits = true;
  bool star = false;
  bool turn = false;
  bool v52 = false;
};

struct Fy0Out {
  Real Fy0 = 0, muy = 0, Kya = 0, Kyg0 = 0, SHy = 0, SVy = 0, By = 0, Cy = 0, zeta2 = 1;
  Real kya_shape = 0;  // sin(PKY4 atan((Fz/Fz0')/((PKY2 + PKY5 gs^2)(1 + PPY2 dpi))))
};

// Pure lateral force (4.E19-4.E30 with MFeval's MF 5.2 branch and turn slip 4.77-4.89).
// kya_shape: sin(PKY4 atan(...)) of a previous call with the same atan argument, or NaN.
Fy0Out PureLateral(const Params& p, const Point& c, Real gs, bool turn, Real kya_shape) noexcept {
  Fy0Out o;
  const Real Fz0p = p.Fz0_prime_N;
  Real zeta3 = 1;
  if (turn) {
    zeta3 = CosAtan(p.PKYP1 * p.UNLOADED_RADIUS * p.UNLOADED_RADIUS * c.phi * c.phi);
    const Real Byp = p.PDYP1 * (1 + p.PDYP2 * c.dfz) * CosAtan(p.PDYP3 * c.tan_alpha);
    const Real r_phi = p.UNLOADED_RADIUS * std::abs(c.phi);
    o.zeta2 = CosAtan(Byp * (r_phi + p.PDYP4 * std::sqrt(r_phi)));
  }
  // rtire: the atan argument's denominator is floored (MFeval: 0/0 at Fz = 0 with PKY2 = 0).
  const Real kden = (p.PKY2 + p.PKY5 * gs * gs) * (1 + p.PPY2 * c.dpi);
  o.kya_shape = std::isnan(kya_shape) ? std::sin(p.PKY4 * std::atan(SafeDiv(c.Fz / Fz0p, kden, kTiny)))
                                      : kya_shape;
  o.Kya = p.PKY1 * Fz0p * (1 + p.PPY1 * c.dpi) * (1 - p.PKY3 * std::abs(gs)) * o.kya_shape * zeta3 * p.LKY;
  const Real SVyg = c.Fz * (p.PVY3 + p.PVY4 * c.dfz) * gs * p.LKYC * c.lmuy * o.zeta2;
  if (c.v52) {
    const Real Kya0 = p.PKY1 * Fz0p * std::sin(p.PKY4 * std::atan(SafeDiv(c.Fz, p.PKY2 * Fz0p, kTiny))) * p.LKYC;
    o.Kyg0 = (p.PHY3 * Kya0 + c.Fz * (p.PVY3 + p.PVY4 * c.dfz)) * p.LKYC;
  } else {
    o.Kyg0 = c.Fz * (p.PKY6 + p.PKY7 * c.dfz) * (1 + p.PPY5 * c.dpi) * p.LKYC;
  }
  Real zeta0 = 1, zeta4 = 1;
  if (turn) {
    const Real Kya0 = p.PKY1 * Fz0p * (1 + p.PPY1 * c.dpi) *
                      std::sin(p.PKY4 * std::atan(SafeDiv(c.Fz / Fz0p, p.PKY2 * (1 + p.PPY2 * c.dpi), kTiny))) *
                      zeta3 * p.LKY;
    const Real Kya_p = o.Kya + kEps * Sgn1(o.Kya);
    const Real Kya0_p = Kya0 + kEps * Sgn1(Kya0);
    const Real CHyp = p.PHYP1;
    const Real DHyp = (p.PHYP2 + p.PHYP3 * c.dfz) * Sgn0(c.vx);
    Real EHyp = p.PHYP4;
    if (c.limits && EHyp > 1) EHyp = 1;
    const Real KyRp0 = o.Kyg0 / (1 - c.eps_gamma);
    const Real den = CHyp * DHyp * Kya0_p;
    // rtire: SHyp = DHyp sin(...) is 0 when DHyp = 0 (MFeval: BHyp = x/0 and Inf*0 at Vx = 0).
    // B x is formed as (KyRp0 R0 phi)/den so that phi = 0 gives 0, never Inf*0.
    Real SHyp = 0;
    if (!IsZero(den)) {
      const Real bx = KyRp0 * p.UNLOADED_RADIUS * c.phi / den;
      SHyp = DHyp * std::sin(CHyp * std::atan(bx - EHyp * (bx - std::atan(bx)))) * Sgn0(c.vx);
    }
    zeta0 = 0;
    zeta4 = 1 + SHyp - SVyg / Kya_p;
  }
  if (c.v52) {
    o.SHy = (p.PHY1 + p.PHY2 * c.dfz) * p.LHY + p.PHY3 * gs * p.LKYC;
  } else {
    o.SHy = (p.PHY1 + p.PHY2 * c.dfz) * p.LHY +
            ((o.Kyg0 * gs - SVyg) / (o.Kya + kEps * Sgn1(o.Kya))) * zeta0 + zeta4 - 1;
  }
  o.SVy = c.Fz * (p.PVY1 + p.PVY2 * c.dfz) * p.LVY * c.lmuy * o.zeta2 + SVyg;
  if (c.low_speed) {
    o.SVy *= c.smooth;
    o.SHy *= c.smooth;
  }
  const Real alphay = c.alpha_s + o.SHy;
  o.Cy = p.PCY1 * p.LCY;
  o.muy = (p.PDY1 + p.PDY2 * c.dfz) * (1 + p.PPY3 * c.dpi + p.PPY4 * c.dpi * c.dpi) *
          (1 - p.PDY3 * gs * gs) * c.lmuy;
  const Real Dy = o.muy * c.Fz * o.zeta2;
  Real Ey = (p.PEY1 + p.PEY2 * c.dfz) * (1 + p.PEY5 * gs * gs - (p.PEY3 + p.PEY4 * gs) * Sgn1(alphay)) * p.LEY;
  if (c.limits && Ey > 1) Ey = 1;
  o.By = o.Kya / (o.Cy * Dy + kEps * Sgn1(Dy));
  o.Fy0 = Dy * SinShape(o.By, o.Cy, Ey, alphay) + o.SVy;
  if (c.star && c.vx < 0) o.Fy0 = -o.Fy0;
  if (!(c.Fz > 0)) o.muy = 0;
  return o;
}

// Combined-slip weighting of Fy (4.E59-4.E65).
Real LateralWeight(const Params& p, const Point& c, Real gs) noexcept {
  const Real SHyk = p.RHY1 + p.RHY2 * c.dfz;
  Real Eyk = p.REY1 + p.REY2 * c.dfz;
  if (c.limits && Eyk > 1) Eyk = 1;
  const Real Cyk = p.RCY1;
  const Real Byk = (p.RBY1 + p.RBY4 * gs * gs) * CosAtan(p.RBY2 * (c.alpha_s - p.RBY3)) * p.LYKA;
  const Real kappas = c.kappa + SHyk;
  const Real Gyk0 = CosShape(Byk, Cyk, Eyk, SHyk);
  return CosShape(Byk, Cyk, Eyk, kappas) / FloorMagnitude(Gyk0, kEpsWeight);
}

// kappa-induced ply-steer force SVyk (4.E66-4.E67), low-speed smoothed.
Real KappaInducedFy(const Params& p, const Point& c, Real gs, Real muy, Real zeta2) noexcept {
  const Real dv = p.RVY1 + p.RVY2 * c.dfz + p.RVY3 * gs;
  if (IsZero(dv)) return 0;  // no ply-steer force (saves the library calls)
  const Real DVyk = muy * c.Fz * dv * CosAtan(p.RVY4 * c.alpha_s) * zeta2;
  Real SVyk = DVyk * std::sin(p.RVY5 * std::atan(p.RVY6 * c.kappa)) * p.LVYKA;
  if (c.low_speed) SVyk *= c.smooth;
  return SVyk;
}

// MFeval's Re fixed point (or the given omega). Returns Re; sets R_omega and omega.
Real EffectiveRadius(const Params& p, Real uFz, Real ukappa, Real uvx, Real dpi, bool omega_given,
                     Real omega_in, Real& R_omega, Real& omega) noexcept {
  const Real R0 = p.UNLOADED_RADIUS, Fz0 = p.FNOMIN, V0 = p.LONGVL;
  const Real Cz = p.VERTICAL_STIFFNESS * (1 + p.PFZ1 * dpi);
  const Real load_term = (Fz0 / Cz) * (p.DREFF * std::atan(p.BREFF * (uFz / Fz0)) + p.FREFF * (uFz / Fz0));
  if (omega_given) {
    omega = omega_in + kDoubleEps;
    const Real s = omega * R0 / V0;
    R_omega = R0 * (p.Q_RE0 + p.Q_V1 * s * s);
    return R_omega - load_term;
  }
  Real Re = R0 * Real(0.965), Re_old = R0;
  omega = 0;
  R_omega = R0 * p.Q_RE0;
  // Bounded: MFeval iterates until |dRe| <= 1e-9 (a contraction with factor ~Q_V1); rtire stops
  // at the same point or after kReMaxIter steps.
  for (int i = 0; i < kReMaxIter && std::abs(Re_old - Re) > kReTol_m; ++i) {
    Re_old = Re;
    omega = (ukappa * uvx + uvx) / Re;
    const Real s = omega * R0 / V0;
    R_omega = R0 * (p.Q_RE0 + p.Q_V1 * s * s);
    Re = R_omega - load_term;
  }
  return Re;
}

struct Fz62Out {
  Real Fz = 0;      // N
  Real dFz_du = 0;  // dFz/dRl, N/m
  Real rho = 0;     // m
};

// MF 6.2 vertical force as a function of the loaded radius u (MF-Tyre 6.2 manual, as MFeval's
// calculateFz62), with its analytic derivative for the Newton solve.
Fz62Out Fz62(const Params& p, Real u, Real gamma, Real abs_tan_gamma, Real omega, Real dpi,
             Real R_omega, Real Fx, Real Fy) noexcept {
  Fz62Out o;
  const Real R0 = p.UNLOADED_RADIUS, Fz0 = p.FNOMIN;
  const Real r = u / R_omega;
  const Real Sfyg = (p.Q_FYS1 + p.Q_FYS2 * r + p.Q_FYS3 * r * r) * gamma;
  const Real dSfyg = (p.Q_FYS2 + 2 * p.Q_FYS3 * r) * gamma / R_omega;
  const bool free_defl = R_omega - u > 0;
  const Real rho_fr = free_defl ? R_omega - u : Real(0);
  const Real drho_fr = free_defl ? Real(-1) : Real(0);
  const Real rtw = (Real(1.075) - Real(0.5) * p.ASPECT_RATIO) * p.WIDTH;
  const Real G = p.Q_CAM1 * R_omega + p.Q_CAM2 * R_omega * R_omega;
  Real rho_zg = 0, drho_zg = 0;
  // MFeval: 0/0 (gamma = 0 or Q_CAM1 = Q_CAM2 = 0) is NaN, set to 0.
  if (!IsZero(G * gamma)) {
    const Real k = (rtw / 8) * abs_tan_gamma;
    const Real q = (p.Q_CAM1 * u + p.Q_CAM2 * u * u) / G;
    const Real dq = (p.Q_CAM1 + 2 * p.Q_CAM2 * u) / G;
    rho_zg = q * q * k - p.Q_CAM3 * rho_fr * std::abs(gamma);
    drho_zg = 2 * q * dq * k - p.Q_CAM3 * std::abs(gamma) * drho_fr;
  }
  const Real sum = rho_fr + rho_zg;
  o.rho = sum > 0 ? sum : Real(0);
  if (!(o.rho > 0)) return o;  // no deflection: no force (and no pow(0, Q_FCY2 < 0))
  const Real drho = drho_fr + drho_zg;
  const Real x = o.rho / R0;
  const Real pw = IsZero(p.Q_FCY2) ? Real(1) : PowPos(x, p.Q_FCY2);
  const Real hy = p.Q_FCY * (Fy - Sfyg) / Fz0;
  const Real w = pw * hy;
  const Real fx = p.Q_FCX * Fx / Fz0;
  const Real pe = 1 + p.PFZ1 * dpi;
  const Real fcorr = (1 + p.Q_V2 * (R0 / p.LONGVL) * std::abs(omega) - fx * fx - w * w) * pe;
  const Real poly = (p.Q_FZ1 * x + p.Q_FZ2 * x * x) * Fz0;
  o.Fz = fcorr * poly;
  const Real dpw = p.Q_FCY2 * pw / o.rho * drho;
  const Real dw = dpw * hy + pw * (-p.Q_FCY * dSfyg / Fz0);
  const Real dfcorr = -2 * w * dw * pe;
  const Real dpoly = (p.Q_FZ1 + 2 * p.Q_FZ2 * x) * Fz0 * drho / R0;
  o.dFz_du = dfcorr * poly + fcorr * dpoly;
  return o;
}

// Positive root x of Q_FZ2 x^2 + Q_FZ1 x - f = 0 (f >= 0), the MF 6.1 deflection / R0.
Real QuadraticDeflection(const Params& p, Real f) noexcept {
  const Real A = p.Q_FZ2, B = p.Q_FZ1, C = -f;
  if (!(A > 0)) return B > 0 ? f / B : Real(0);  // rtire: linear law (MFeval: 0/0 for Q_FZ2 = 0)
  const Real disc = B * B - 4 * A * C;
  return (-B + std::sqrt(disc > 0 ? disc : Real(0))) / (2 * A);
}

}  // namespace

Real LoadedRadius(const Params& p, Real Fz_N, Real Fx_N, Real Fy_N, Real gamma_rad, Real omega_radps,
                  Real dpi, Real R_omega_m, Real& rho_m) noexcept {
  const Real R0 = p.UNLOADED_RADIUS, Fz0 = p.FNOMIN;
  const Real fxe = p.Q_FCX * Fx_N / Fz0, fye = p.Q_FCY * Fy_N / Fz0;
  const Real ext = (1 + p.Q_V2 * (R0 / p.LONGVL) * std::abs(omega_radps) - fxe * fxe - fye * fye) *
                   (1 + p.PFZ1 * dpi) * Fz0;
  // rtire: the force factor is floored (MFeval: Fz/0 or a negative stiffness for |Fx|, |Fy| far
  // beyond the file's range).
  const Real x0 = QuadraticDeflection(p, Fz_N / std::max(ext, Real(1e-3) * Fz0));
  const Real rho61 = x0 * R0 > 0 ? x0 * R0 : Real(0);
  if (p.version == Version::kMf61) {
    rho_m = rho61;
    const Real Rl = R_omega_m - rho61;
    return Rl > 0 ? Rl : Real(0);
  }
  // MF 6.2 (and MF 5.2, as in MFeval): invert Fz62(Rl) = Fz by Newton from the 6.1 estimate,
  // a fixed number of steps (MFeval: fminsearch from Rl = 0.3 m, which can end on the zero-force
  // plateau; see docs/magic-formula.md).
  // The physical branch is Rl <= R_omega (free-rolling deflection >= 0), where Fz falls with Rl.
  // Beyond R_omega the camber term alone makes a second, spurious branch on which MFeval's
  // fminsearch sometimes ends; rtire never leaves the physical one. If even Rl = R_omega gives
  // more than Fz (light load, large camber), Rl = R_omega: the camber deflection alone.
  Real u = std::min(R_omega_m - rho61, R_omega_m);
  const Real abs_tan_gamma = std::abs(std::tan(gamma_rad));
  if (Fz_N > 0) {
    for (int i = 0; i < kRlNewtonSteps; ++i) {
      const Fz62Out f = Fz62(p, u, gamma_rad, abs_tan_gamma, omega_radps, dpi, R_omega_m, Fx_N, Fy_N);
      if (!(f.dFz_du < 0)) break;  // flat (rho = 0): no Newton step possible
      u = std::min(u - (f.Fz - Fz_N) / f.dFz_du, R_omega_m);
    }
  } else {
    u = R_omega_m;
  }
  rho_m = Fz62(p, u, gamma_rad, abs_tan_gamma, omega_radps, dpi, R_omega_m, Fx_N, Fy_N).rho;
  return u;
}

Real FreeRadius(const Params& p, Real omega_radps) noexcept {
  const Real s = omega_radps * p.UNLOADED_RADIUS / p.LONGVL;
  return p.UNLOADED_RADIUS * (p.Q_RE0 + p.Q_V1 * s * s);
}

Real LoadFromRadius(const Params& p, Real Rl_m, Real gamma_rad, Real omega_radps, Real dpi, Real Fx_N,
                    Real Fy_N) noexcept {
  const Real R_omega = FreeRadius(p, omega_radps);
  if (p.version == Version::kMf61) {
    const Real rho = std::max(R_omega - Rl_m, Real(0));
    const Real x = rho / p.UNLOADED_RADIUS;
    const Real fxe = p.Q_FCX * Fx_N / p.FNOMIN, fye = p.Q_FCY * Fy_N / p.FNOMIN;
    return (1 + p.Q_V2 * (p.UNLOADED_RADIUS / p.LONGVL) * std::abs(omega_radps) - fxe * fxe - fye * fye) *
           (1 + p.PFZ1 * dpi) * (p.Q_FZ1 * x + p.Q_FZ2 * x * x) * p.FNOMIN;
  }
  return Fz62(p, Rl_m, gamma_rad, std::abs(std::tan(gamma_rad)), omega_radps, dpi, R_omega, Fx_N, Fy_N).Fz;
}

ForceOutput Evaluate(const Params& p, const SlipInput& in) noexcept { return Evaluate(p, in, p.options); }

ForceOutput Evaluate(const Params& p, const SlipInput& raw, const Options& opt) noexcept {
  ForceOutput out;
  Health& health = out.health;
  const SlipInput in = SanitizeSlipInput(raw, InputLimits{}, health);
  const Real R0 = p.UNLOADED_RADIUS, Fz0 = p.FNOMIN;

  Point c;
  c.limits = opt.limits_and_low_speed;
  c.star = opt.alpha_star;
  c.v52 = p.version == Version::kMf52;
  c.turn = opt.turn_slip && !c.v52;
  const Real uFz = in.Fz_N;  // >= 0 after sanitising (MFeval: Fz < 0 -> 0)
  const Real ukappa = in.kappa_t;
  const Real vx = in.vx_mps;
  c.vx = vx;
  Real Fz = uFz, kappa = in.kappa_t, alpha = in.alpha_t_rad, gamma = in.gamma_rad;
  Real phit = in.phit_1pm;
  Real pres = in.p_pa > 0 ? in.p_pa : p.INFLPRES;
  Real Fz_low = Fz;
  Real tan_alpha = std::tan(alpha);
  bool alpha_changed = false;

  // ---- Limits and low-speed model (MFeval parseInputs, modes 1xx) ----
  if (c.limits) {
    if (c.turn) phit *= std::cos(alpha);  // MFeval: "empirically discovered" (phit unused otherwise)
    c.low_speed = opt.low_speed_model && std::abs(vx) <= p.VXLOW;
    Real lin = 1;
    if (c.low_speed) {
      c.smooth = 1 - Real(0.5) * (1 + std::cos(kPi * (vx / p.VXLOW)));
      lin = std::abs(vx / p.VXLOW);
      phit *= lin;
      health.Raise(Health::kLowSpeed);
    }
    const Real vsy = tan_alpha * vx;
    if (vx < 0) phit = -phit;
    const Real speed_sum = std::abs(vx) + std::abs(vsy);
    if (opt.low_speed_model && speed_sum < p.VXLOW) {
      alpha *= speed_sum / p.VXLOW;
      alpha_changed = true;
    }
    if (c.low_speed) kappa *= lin;
    bool clamped = false;
    auto clip = [&clamped](Real v, Real lo, Real hi) noexcept {
      if (v < lo) { clamped = true; return lo; }
      if (v > hi) { clamped = true; return hi; }
      return v;
    };
    if (alpha < p.ALPMIN || alpha > p.ALPMAX) alpha_changed = true;
    alpha = clip(alpha, p.ALPMIN, p.ALPMAX);
    gamma = clip(gamma, p.CAMMIN, p.CAMMAX);
    if (Fz > p.FZMAX) { Fz = p.FZMAX; clamped = true; }
    Fz_low = Fz < p.FZMIN ? p.FZMIN : Fz;
    if (Fz < p.FZMIN && Fz > 0) clamped = true;
    pres = clip(pres, p.PRESMIN, p.PRESMAX);
    kappa = clip(kappa, p.KPUMIN, p.KPUMAX);
    if (clamped) health.Raise(Health::kInputClamped);
  }
  if (alpha_changed) tan_alpha = std::tan(alpha);
  c.Fz = Fz;
  c.Fz_M = c.limits ? (Fz > 0 ? Fz_low : Real(0)) : Fz;
  c.kappa = kappa;
  c.alpha = alpha;
  c.gamma = gamma;
  c.dpi = (pres - p.NOMPRES) / p.NOMPRES;

  // ---- Spin and effective rolling radius (MFeval calculateRe, used for phi and the extras) ----
  const bool omega_given = in.omega_given && !IsZero(in.omega_radps);
  Real R_omega = 0, omega = 0;
  const Real Re = EffectiveRadius(p, uFz, ukappa, vx, c.dpi, omega_given, in.omega_radps, R_omega, omega);
  const Real omega_phi = omega_given ? in.omega_radps : omega;  // MFeval: no eps in phi

  const Real Fz0p = p.Fz0_prime_N;
  c.dfz = (Fz - Fz0p) / Fz0p;
  if (c.turn) {
    const Real vsy_t = -tan_alpha * std::abs(vx);
    const Real V = std::sqrt(vx * vx + vsy_t * vsy_t);
    c.eps_gamma = p.PECP1 * (1 + p.PECP2 * c.dfz);
    const Real vc = std::abs(vx) < p.VXLOW ? p.VXLOW * Sgn1(vx) : V;  // singularity protection
    const Real psi_dot = -phit * vc;
    c.phi = (1 / vc) * (psi_dot - (1 - c.eps_gamma) * omega_phi * std::sin(gamma));
  }
  c.phit = phit;

  // ---- Basic quantities (calculateBasic) ----
  const Real vsy = tan_alpha * std::abs(vx);
  const Real Vc = std::sqrt(vx * vx + vsy * vsy);
  const Real cos_alpha_p = vx / (Vc + kEps * Sgn1(Vc));  // cos(acos(Vcx/Vc')) (4.E6)
  c.alpha_s = c.star ? tan_alpha * Sgn0(vx) : alpha;
  c.tan_alpha = tan_alpha;
  c.gamma_s = c.star ? std::sin(gamma) : gamma;
  c.lmux = p.LMUX * in.mu_road;
  c.lmuy = p.LMUY * in.mu_road;
  const Real gs = c.gamma_s;

  // ---- Pure longitudinal (4.E9-4.E18) ----
  Real zeta1 = 1;
  if (c.turn) {
    const Real Bxp = p.PDXP1 * (1 + p.PDXP2 * c.dfz) * CosAtan(p.PDXP3 * kappa);
    zeta1 = CosAtan(Bxp * R0 * c.phi);
  }
  const Real Cx = p.PCX1 * p.LCX;
  Real mux = (p.PDX1 + p.PDX2 * c.dfz) * (1 + p.PPX3 * c.dpi + p.PPX4 * c.dpi * c.dpi) *
             (1 - p.PDX3 * gamma * gamma) * c.lmux;
  if (!(Fz > 0)) mux = 0;
  const Real Dx = mux * Fz * zeta1;
  const Real Kxk = Fz * (p.PKX1 + p.PKX2 * c.dfz) * (IsZero(p.PKX3) ? Real(1) : std::exp(p.PKX3 * c.dfz)) *
                   (1 + p.PPX1 * c.dpi + p.PPX2 * c.dpi * c.dpi) * p.LKX;
  const Real Bx = Kxk / (Cx * Dx + kEps * Sgn1(Dx));
  Real SHx = (p.PHX1 + p.PHX2 * c.dfz) * p.LHX;
  Real SVx = Fz * (p.PVX1 + p.PVX2 * c.dfz) * p.LVX * c.lmux * zeta1;
  if (c.low_speed) {
    SVx *= c.smooth;
    SHx *= c.smooth;
  }
  const Real kappax = kappa + SHx;
  Real Ex = (p.PEX1 + p.PEX2 * c.dfz + p.PEX3 * c.dfz * c.dfz) * (1 - p.PEX4 * Sgn0(kappax)) * p.LEX;
  if (c.limits && Ex > 1) Ex = 1;
  Real Fx0 = Dx * SinShape(Bx, Cx, Ex, kappax) + SVx;
  if (vx < 0) Fx0 = -Fx0;

  // ---- Pure lateral ----
  const Fy0Out fy = PureLateral(p, c, gs, c.turn, std::numeric_limits<Real>::quiet_NaN());

  // ---- Aligning-moment coefficients (calculateMz0) ----
  const Real Fz_M = c.Fz_M;
  const Real SHt = p.QHZ1 + p.QHZ2 * c.dfz + (p.QHZ3 + p.QHZ4 * c.dfz) * gs;
  const Real Kya_p = fy.Kya + kEps * Sgn1(fy.Kya);
  const Real alphar = c.alpha_s + fy.SHy + fy.SVy / Kya_p;
  const Real alphat = c.alpha_s + SHt;
  const Real zeta5 = c.turn ? CosAtan(p.QDTP1 * R0 * c.phi) : Real(1);
  const Real Dt = (p.QDZ1 + p.QDZ2 * c.dfz) * (1 - p.PPZ1 * c.dpi) *
                  (1 + p.QDZ3 * gamma + p.QDZ4 * gamma * gamma) * Fz_M * (R0 / Fz0p) * p.LTR * zeta5;
  const Real Bt = (p.QBZ1 + p.QBZ2 * c.dfz + p.QBZ3 * c.dfz * c.dfz) *
                  (1 + p.QBZ4 * gamma + p.QBZ5 * std::abs(gamma)) * p.LKY / FloorMagnitude(c.lmuy, kMuScaleFloor);
  const Real Ct = p.QCZ1;
  const Real et_asym = p.QEZ4 + p.QEZ5 * gs;
  Real Et = (p.QEZ1 + p.QEZ2 * c.dfz + p.QEZ3 * c.dfz * c.dfz) *
            (1 + (IsZero(et_asym) ? Real(0) : et_asym * (2 / kPi) * std::atan(Bt * Ct * alphat)));
  if (c.limits && Et > 1) Et = 1;

  // Combined weights (Gyk does not depend on gamma = 0 vs gamma: MFeval uses starVar in both).
  const Real Gyk = LateralWeight(p, c, gs);

  Real zeta0 = 1, zeta6 = 1, zeta7 = 1, zeta8 = 1, zeta2 = 1;
  if (c.turn) {
    zeta0 = 0;
    zeta2 = fy.zeta2;
    zeta6 = CosAtan(p.QBRP1 * R0 * c.phi);
    Real Mzp_inf = p.QCRP1 * std::abs(fy.muy) * R0 * Fz_M * std::sqrt(Fz_M / Fz0p) * p.LMP;
    if (Mzp_inf < 0) Mzp_inf = Real(1e-6);
    const Real CDrp = p.QDRP1;
    const Real DDrp = Mzp_inf / std::sin(Real(0.5) * kPi * CDrp);
    const Real Kzgr0 = Fz_M * R0 * (p.QDZ8 * p.QDZ9 * c.dfz + (p.QDZ10 + p.QDZ11 * c.dfz * std::abs(gamma))) * p.LKZC;
    const Real bden = CDrp * DDrp * (1 - c.eps_gamma);
    // rtire: Drp = DDrp sin(...) is 0 when DDrp = 0 (no lateral friction; MFeval: x/0, Inf*0).
    const Real Drp = IsZero(bden) ? Real(0) : DDrp * std::sin(CDrp * std::atan(Kzgr0 * R0 * phit / bden));
    const Real Mzp90 = Mzp_inf * (2 / kPi) * std::atan(p.QCRP2 * R0 * std::abs(phit)) * Gyk;
    // rtire: zeta7 = (2/pi) acos(Mzp90/|Drp|) with the ratio clamped to [-1, 1] (MATLAB's real
    // part of a complex acos) and, at phit -> 0 where MFeval gives 0/0, its limit
    // Mzp_inf (2/pi) QCRP2 Gyk |1 - eps_gamma| / |Kzgr0| (both sides are linear in phit).
    Real ratio = 0;
    if (R0 * std::abs(phit) < kEpsTurn) {
      const Real lim_den = std::abs(Kzgr0);
      ratio = lim_den > 0 ? Mzp_inf * (2 / kPi) * p.QCRP2 * Gyk * std::abs(1 - c.eps_gamma) / lim_den
                          : Real(1);
    } else {
      ratio = std::abs(Drp) > 0 ? Mzp90 / std::abs(Drp) : Real(1);
    }
    ratio = std::min(Real(1), std::max(Real(-1), ratio));
    zeta7 = (2 / kPi) * std::acos(ratio);
    zeta8 = 1 + Drp;
  }
  const Real Dr = Fz_M * R0 *
                      ((p.QDZ6 + p.QDZ7 * c.dfz) * p.LRES * zeta2 +
                       ((p.QDZ8 + p.QDZ9 * c.dfz) * (1 + p.PPZ2 * c.dpi) + (p.QDZ10 + p.QDZ11 * c.dfz) * std::abs(gs)) *
                           gs * p.LKZC * zeta0) *
                      c.lmuy * Sgn0(vx) * std::cos(c.alpha_s) +
                  zeta8 - 1;
  const Real Br = (p.QBZ9 * p.LKY / FloorMagnitude(c.lmuy, kMuScaleFloor) + p.QBZ10 * fy.By * fy.Cy) * zeta6;
  const Real Cr = zeta7;

  // ---- Combined longitudinal (4.E50-4.E57) ----
  const Real Cxa = p.RCX1;
  Real Exa = p.REX1 + p.REX2 * c.dfz;
  if (c.limits && Exa > 1) Exa = 1;
  const Real SHxa = p.RHX1;
  const Real Bxa = (p.RBX1 + p.RBX3 * gs * gs) * CosAtan(p.RBX2 * kappa) * p.LXAL;
  const Real alphas = c.alpha_s + SHxa;
  const Real Gxa0 = CosShape(Bxa, Cxa, Exa, SHxa);
  const Real Gxa = CosShape(Bxa, Cxa, Exa, alphas) / FloorMagnitude(Gxa0, kEpsWeight);
  const Real Fx = Gxa * Fx0;

  // ---- Combined lateral (4.E58) ----
  const Real SVyk = KappaInducedFy(p, c, gs, fy.muy, fy.zeta2);
  const Real Fy = Gyk * fy.Fy0 + SVyk;

  // ---- Overturning moment (Besselink draft eq. 49, MFeval's form) ----
  Real Fz_x = Fz;
  if (Fz < p.FZMIN) Fz_x = Fz * (Fz / p.FZMIN) * (Fz / p.FZMIN);  // MFeval's low-load taper
  // The QSX4 and QSX10 terms are skipped when their coefficient is 0 (exactly the same sum).
  const Real mx_mixed = IsZero(p.QSX4) ? Real(0)
                        : p.QSX4 * std::cos(p.QSX5 * std::atan((p.QSX6 * Fz_x / Fz0) * (p.QSX6 * Fz_x / Fz0))) *
                              std::sin(p.QSX7 * gamma + p.QSX8 * std::atan(p.QSX9 * Fy / Fz0));
  const Real mx_load = IsZero(p.QSX10) ? Real(0) : p.QSX10 * std::atan(p.QSX11 * Fz_x / Fz0) * gamma;
  const Real Mx = R0 * Fz_x * p.LMX *
                      (p.QSX1 * p.LVMX - p.QSX2 * gamma * (1 + p.PPMX1 * c.dpi) - p.QSX12 * gamma * std::abs(gamma) +
                       p.QSX3 * Fy / Fz0 + mx_mixed + mx_load) +
                  R0 * Fy * p.LMX * (p.QSX13 + p.QSX14 * std::abs(gamma));

  // ---- Rolling resistance (A48; MF 5.2 form) with MFeval's low-load and low-speed shaping ----
  Real Fz_y = uFz;
  if (uFz < p.FZMIN) Fz_y = uFz * (uFz / p.FZMIN);
  const Real v_ratio = vx / p.LONGVL;
  const Real v4 = v_ratio * v_ratio * v_ratio * v_ratio;
  Real My = 0;
  if (c.v52) {
    My = -R0 * Fz_y * p.LMY * (p.QSY1 + p.QSY2 * (Fx / Fz0) + p.QSY3 * std::abs(v_ratio) + p.QSY4 * v4);
  } else {
    My = -R0 * Fz0 * p.LMY *
         (p.QSY1 + p.QSY2 * (Fx / Fz0) + p.QSY3 * std::abs(v_ratio) + p.QSY4 * v4 +
          (p.QSY5 + p.QSY6 * (Fz_y / Fz0)) * gamma * gamma) *
         (PowPos(Fz_y / Fz0, p.QSY7) * (IsZero(c.dpi) ? Real(1) : PowPos(pres / p.NOMPRES, p.QSY8)));
  }
  if (vx < 0) My = -My;
  if (!IsZero(vx)) {
    const Real hi = p.VXLOW / std::abs(vx) - 1;
    const Real lo = -1 - p.VXLOW - hi;
    if (ukappa >= lo && ukappa <= hi) My *= std::sin((kPi / 2) * (ukappa + 1) / (hi + 1));
    if (ukappa < lo) My = -My;
  } else {
    My = 0;
  }

  // ---- Aligning moment (4.E71-4.E78 with A54-A56) ----
  const Real kr = (Kxk / Kya_p) * (Kxk / Kya_p) * kappa * kappa;
  const Real tr = std::tan(alphar), tt = std::tan(alphat);
  const Real alphar_eq = std::atan(std::sqrt(tr * tr + kr)) * Sgn0(alphar);
  const Real alphat_eq = std::atan(std::sqrt(tt * tt + kr)) * Sgn0(alphat);
  const Real s = R0 * (p.SSZ1 + p.SSZ2 * (Fy / Fz0) + (p.SSZ3 + p.SSZ4 * c.dfz) * gamma) * p.LS;
  // Cr = 1 without turn slip: cos(atan(x)) = 1/sqrt(1 + x^2).
  Real Mzr = Dr * (c.turn ? std::cos(Cr * std::atan(Br * alphar_eq)) : CosAtan(Br * alphar_eq));
  // Fy at zero camber (MFeval: gamma* = 0, turn slip as in the call, zeta2 = 1 for SVyk).
  const bool same = IsZero(gs);
  const Fy0Out fy0 = same ? fy
                          : PureLateral(p, c, Real(0), c.turn,
                                        IsZero(p.PKY5) ? fy.kya_shape : std::numeric_limits<Real>::quiet_NaN());
  Real t = Dt * CosShape(Bt, Ct, Et, alphat_eq) * cos_alpha_p * p.LFZO;
  if (c.low_speed) {
    t *= c.smooth;
    Mzr *= c.smooth;
  }
  Real Mz = 0;
  if (c.v52) {
    const Real SVyk0 = KappaInducedFy(p, c, gs, fy0.muy, Real(1));
    Mz = -t * (Fy - SVyk0) + Mzr + s * Fx;
  } else {
    Mz = -t * (Gyk * fy0.Fy0) + Mzr + s * Fx;
  }

  // ---- Extras (doExtras) ----
  ModelExtras& e = out.extras;
  e.Re_m = Re;
  Real rho = 0;
  const Real Fz_rl = p.version == Version::kMf61 ? (c.limits ? Fz_low : Fz) : Fz;
  e.Rl_m = LoadedRadius(p, Fz_rl, Fx, Fy, gamma, omega, c.dpi, R_omega, rho);
  if (!(Fz_rl > 0)) rho = kRhoAtZeroLoad_m;
  e.rho_m = rho;
  // Cz = Fz/rho (MFeval). rtire: when a load so small that rho rounds to 0 (MFeval: Fz/0 = Inf),
  // the initial slope Q_FZ1 Fz0/R0 (1 + PFZ1 dpi) of the load-deflection law.
  e.Cz_Npm = rho > 0 ? Fz_rl / rho : p.Q_FZ1 * Fz0 / R0 * (1 + p.PFZ1 * c.dpi);
  // Contact patch (MFeval's bottoming clamp of the load).
  const Real NCz = p.VERTICAL_STIFFNESS * (1 + p.PFZ1 * c.dpi);
  Real Fz_cp = uFz;
  if (R0 - Fz_cp / NCz - (p.RIM_RADIUS + p.BOTTOM_OFFST) < 0) Fz_cp = (R0 - p.RIM_RADIUS - p.BOTTOM_OFFST) * NCz;
  Fz_cp = std::max(Fz_cp, Real(0));
  if (c.v52) {
    e.contact_length_m = 2 * R0 * (p.Q_A2_eff * (Fz_cp / Fz0) + p.Q_A1_eff * std::sqrt(Fz_cp / Fz0));
    e.contact_width_m = p.WIDTH;
  } else {
    const Real z = Fz_cp / (NCz * R0);
    e.contact_length_m = 2 * R0 * (p.Q_RA2 * z + p.Q_RA1 * std::sqrt(z));
    e.contact_width_m = 2 * p.WIDTH * (p.Q_RB2 * z + p.Q_RB1 * std::cbrt(z));
  }
  e.trail_m = t;
  e.Mzr_Nm = Mzr;
  e.mu_x = mux;
  e.mu_y = c.limits ? std::abs(fy.muy) : fy.muy;
  e.Kxk_N = Kxk;
  e.Kya_Nprad = fy.Kya;
  e.Cx_Npm = p.LONGITUDINAL_STIFFNESS * (1 + p.PCFX1 * c.dfz + p.PCFX2 * c.dfz * c.dfz) * (1 + p.PCFX3 * c.dpi);
  e.Cy_Npm = p.LATERAL_STIFFNESS * (1 + p.PCFY1 * c.dfz + p.PCFY2 * c.dfz * c.dfz) * (1 + p.PCFY3 * c.dpi);
  if (c.v52) {
    e.sigma_x_m = (p.PTX1 + p.PTX2 * c.dfz) * std::exp(-p.PTX3 * c.dfz) * p.LSGKP * R0 * Fz / Fz0;
    e.sigma_y_m = p.PTY1 * std::sin(2 * std::atan(SafeDiv(Fz, p.PTY2 * Fz0p, kTiny))) *
                  (1 - p.PKY3 * std::abs(gamma)) * R0 * p.LFZO * p.LSGAL;
  } else {
    e.sigma_x_m = std::abs(SafeDiv(Kxk, e.Cx_Npm, kTiny));
    e.sigma_y_m = std::abs(SafeDiv(fy.Kya, e.Cy_Npm, kTiny));
  }
  e.kappa_sat = p.peak_x > 0 && std::abs(Bx) > 0 ? std::min(Real(1), p.peak_x / std::abs(Bx)) : Real(1);
  e.alpha_sat_rad = p.peak_y > 0 && std::abs(fy.By) > 0 ? std::min(Real(1.5), p.peak_y / std::abs(fy.By))
                                                       : Real(1.5);
  if (mux * Fz > 0 && std::abs(Fx) >= std::abs(mux * Fz)) health.Raise(Health::kSaturated);

  out.Fx_N = Fx;
  out.Fy_N = Fy;
  out.Fz_N = uFz;
  out.Mx_Nm = Mx;
  out.My_Nm = My;
  out.Mz_Nm = Mz;

  // Safety net (never reached on the tested domain): a non-finite result becomes 0 and is flagged.
  // One sum tells whether any value is non-finite (NaN and Inf propagate), so the common case
  // costs a few additions.
  Real* const all[] = {&out.Fx_N, &out.Fy_N, &out.Mx_Nm, &out.My_Nm, &out.Mz_Nm, &e.Re_m, &e.Rl_m,
                       &e.rho_m, &e.contact_length_m, &e.contact_width_m, &e.trail_m, &e.Mzr_Nm,
                       &e.mu_x, &e.mu_y, &e.Cx_Npm, &e.Cy_Npm, &e.Cz_Npm, &e.Kxk_N, &e.Kya_Nprad,
                       &e.sigma_x_m, &e.sigma_y_m, &e.kappa_sat, &e.alpha_sat_rad};
  Real sum = 0;
  for (const Real* v : all) sum += *v * 0;  // 0 for finite values, NaN for Inf or NaN
  if (!std::isfinite(sum)) {
    for (Real* v : all) {
      if (!std::isfinite(*v)) {
        *v = 0;
        health.Raise(Health::kUnstable);
      }
    }
  }
  return out;
}

// Evaluate's path at zero slip (kappa = alpha = phit = 0, omega given), stopped at the extras the
// runtime needs: the same expressions in the same order, so the values are bit-identical
// (tests/models/test_runtime_properties.cpp). Kept next to Evaluate: change both together.
RuntimeProperties ZeroSlipProperties(const Params& p, const ZeroSlipPoint& z, const Options& opt) noexcept {
  RuntimeProperties r;
  const Real R0 = p.UNLOADED_RADIUS, Fz0 = p.FNOMIN;
  Point c;
  c.limits = opt.limits_and_low_speed;
  c.star = opt.alpha_star;
  c.v52 = p.version == Version::kMf52;
  c.turn = opt.turn_slip && !c.v52;
  const Real uFz = z.Fz_N;
  const Real vx = z.vx_mps;
  c.vx = vx;
  Real Fz = uFz, kappa = 0, alpha = 0, gamma = z.gamma_rad;
  Real pres = z.p_pa > 0 ? z.p_pa : p.INFLPRES;
  if (c.limits) {
    c.low_speed = opt.low_speed_model && std::abs(vx) <= p.VXLOW;
    if (c.low_speed) c.smooth = 1 - Real(0.5) * (1 + std::cos(kPi * (vx / p.VXLOW)));
    alpha = std::clamp(alpha, p.ALPMIN, p.ALPMAX);
    gamma = std::clamp(gamma, p.CAMMIN, p.CAMMAX);
    if (Fz > p.FZMAX) Fz = p.FZMAX;
    pres = std::clamp(pres, p.PRESMIN, p.PRESMAX);
    kappa = std::clamp(kappa, p.KPUMIN, p.KPUMAX);
  }
  const Real tan_alpha = std::tan(alpha);
  c.Fz = Fz;
  c.kappa = kappa;
  c.alpha = alpha;
  c.gamma = gamma;
  c.dpi = (pres - p.NOMPRES) / p.NOMPRES;

  const bool omega_given = !IsZero(z.omega_radps);
  Real R_omega = 0, omega = 0;
  r.Re_m = EffectiveRadius(p, uFz, Real(0), vx, c.dpi, omega_given, z.omega_radps, R_omega, omega);
  const Real omega_phi = omega_given ? z.omega_radps : omega;

  const Real Fz0p = p.Fz0_prime_N;
  c.dfz = (Fz - Fz0p) / Fz0p;
  if (c.turn) {
    const Real vsy_t = -tan_alpha * std::abs(vx);
    const Real V = std::sqrt(vx * vx + vsy_t * vsy_t);
    c.eps_gamma = p.PECP1 * (1 + p.PECP2 * c.dfz);
    const Real vc = std::abs(vx) < p.VXLOW ? p.VXLOW * Sgn1(vx) : V;
    const Real phit = c.limits && vx < 0 ? -Real(0) : Real(0);  // Evaluate: phit = -phit for vx < 0
    const Real psi_dot = -phit * vc;
    c.phi = (1 / vc) * (psi_dot - (1 - c.eps_gamma) * omega_phi * std::sin(gamma));
  }
  c.alpha_s = c.star ? tan_alpha * Sgn0(vx) : alpha;
  c.tan_alpha = tan_alpha;
  c.gamma_s = c.star ? std::sin(gamma) : gamma;
  c.lmux = p.LMUX * z.mu_road;
  c.lmuy = p.LMUY * z.mu_road;
  const Real gs = c.gamma_s;

  Real zeta1 = 1;
  if (c.turn) {
    const Real Bxp = p.PDXP1 * (1 + p.PDXP2 * c.dfz) * CosAtan(p.PDXP3 * kappa);
    zeta1 = CosAtan(Bxp * R0 * c.phi);
  }
  const Real Cx = p.PCX1 * p.LCX;
  Real mux = (p.PDX1 + p.PDX2 * c.dfz) * (1 + p.PPX3 * c.dpi + p.PPX4 * c.dpi * c.dpi) *
             (1 - p.PDX3 * gamma * gamma) * c.lmux;
  if (!(Fz > 0)) mux = 0;
  const Real Dx = mux * Fz * zeta1;
  const Real Kxk = Fz * (p.PKX1 + p.PKX2 * c.dfz) * (IsZero(p.PKX3) ? Real(1) : std::exp(p.PKX3 * c.dfz)) *
                   (1 + p.PPX1 * c.dpi + p.PPX2 * c.dpi * c.dpi) * p.LKX;
  const Real Bx = Kxk / (Cx * Dx + kEps * Sgn1(Dx));
  const Fy0Out fy = PureLateral(p, c, gs, c.turn, std::numeric_limits<Real>::quiet_NaN());

  r.Kxk_N = Kxk;
  r.Kya_Nprad = fy.Kya;
  if (c.v52) {
    r.sigma_x_m = (p.PTX1 + p.PTX2 * c.dfz) * std::exp(-p.PTX3 * c.dfz) * p.LSGKP * R0 * Fz / Fz0;
    r.sigma_y_m = p.PTY1 * std::sin(2 * std::atan(SafeDiv(Fz, p.PTY2 * Fz0p, kTiny))) *
                  (1 - p.PKY3 * std::abs(gamma)) * R0 * p.LFZO * p.LSGAL;
  } else {
    const Real Cx_Npm = p.LONGITUDINAL_STIFFNESS * (1 + p.PCFX1 * c.dfz + p.PCFX2 * c.dfz * c.dfz) *
                        (1 + p.PCFX3 * c.dpi);
    const Real Cy_Npm = p.LATERAL_STIFFNESS * (1 + p.PCFY1 * c.dfz + p.PCFY2 * c.dfz * c.dfz) *
                        (1 + p.PCFY3 * c.dpi);
    r.sigma_x_m = std::abs(SafeDiv(Kxk, Cx_Npm, kTiny));
    r.sigma_y_m = std::abs(SafeDiv(fy.Kya, Cy_Npm, kTiny));
  }
  r.kappa_sat = p.peak_x > 0 && std::abs(Bx) > 0 ? std::min(Real(1), p.peak_x / std::abs(Bx)) : Real(1);
  r.alpha_sat_rad = p.peak_y > 0 && std::abs(fy.By) > 0 ? std::min(Real(1.5), p.peak_y / std::abs(fy.By))
                                                       : Real(1.5);
  // Evaluate's safety net: a non-finite extra becomes 0.
  Real* const all[] = {&r.Re_m, &r.sigma_x_m, &r.sigma_y_m, &r.Kxk_N, &r.Kya_Nprad, &r.kappa_sat,
                       &r.alpha_sat_rad};
  for (Real* v : all)
    if (!std::isfinite(*v)) *v = 0;
  return r;
}

Real VerticalForce(const Params& p, Real pen_m, Real pen_rate_mps, const SlipInput& in) noexcept {
  if (!(pen_m > 0) || !std::isfinite(pen_m)) return Real(0);
  const Real R0 = p.UNLOADED_RADIUS;
  const Real pres = in.p_pa > 0 && std::isfinite(in.p_pa) ? in.p_pa : p.INFLPRES;
  const Real dpi = (pres - p.NOMPRES) / p.NOMPRES;
  const Real omega = in.omega_given && std::isfinite(in.omega_radps) ? in.omega_radps : Real(0);
  const Real gamma = std::isfinite(in.gamma_rad) ? in.gamma_rad : Real(0);
  const Real s = omega * R0 / p.LONGVL;
  const Real R_omega = R0 * (p.Q_RE0 + p.Q_V1 * s * s);
  Real Fz = 0;
  if (p.version == Version::kMf61) {
    const Real x = pen_m / R0;
    Fz = (1 + p.Q_V2 * (R0 / p.LONGVL) * std::abs(omega)) * (1 + p.PFZ1 * dpi) *
         (p.Q_FZ1 * x + p.Q_FZ2 * x * x) * p.FNOMIN;
  } else {
    Fz = Fz62(p, R_omega - pen_m, gamma, std::abs(std::tan(gamma)), omega, dpi, R_omega, Real(0), Real(0)).Fz;
  }
  const Real rate = std::isfinite(pen_rate_mps) ? pen_rate_mps : Real(0);
  const Real load = Fz + p.VERTICAL_DAMPING * rate;
  return load > 0 && std::isfinite(load) ? load : Real(0);
}

}  // namespace rtire::mf
