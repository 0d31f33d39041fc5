// Magic Formula: validation, the USE_MODE options, mounting on a side (TYRESIDE mirroring) and the
// derived values (Prepare). Reading a .tir file: core/io/src/load_mf.cpp. Evaluation: mf_eval.cpp.
// Coefficient check: mf_check.cpp.
#include <cmath>

#include "rtire/laws/mf.h"

#include "rmath_inline.h"

namespace rtire::mf {
namespace {

// Asymmetric coefficients: mirroring the tyre (y -> -y, so alpha, gamma, Fy, Mx, Mz change sign)
// flips every term that is even in (alpha, gamma) in an odd output, or odd in an even one.
Real Params::*const kMirrored[] = {
    &Params::PHY1, &Params::PHY2, &Params::PVY1, &Params::PVY2, &Params::PEY3, &Params::RBY3,
    &Params::RVY1, &Params::RVY2, &Params::RHX1, &Params::QSX1, &Params::QHZ1, &Params::QHZ2,
    &Params::QDZ3, &Params::QBZ4, &Params::QEZ4, &Params::QDZ6, &Params::QDZ7, &Params::SSZ1};

// Mirrors the tyre (y -> -y): flips the asymmetric coefficients and the `mirrored` flag.
void MirrorCoefficients(Params& p) noexcept {
  for (Real Params::*f : kMirrored) p.*f = -(p.*f);
  p.mirrored = !p.mirrored;
}

}  // namespace

bool OptionsFromUseMode(int use_mode, Options& out) noexcept {
  const int h = use_mode / 100, t = (use_mode / 10) % 10, u = use_mode % 10;
  if (use_mode < 111 || use_mode > 222 || (h != 1 && h != 2) || (t != 1 && t != 2) ||
      (u != 1 && u != 2))
    return false;
  out.limits_and_low_speed = (h == 1);
  out.alpha_star = (t == 2);
  out.turn_slip = (u == 2);
  return true;
}

int UseModeOf(const Options& o) noexcept {
  return (o.limits_and_low_speed ? 100 : 200) + (o.alpha_star ? 20 : 10) + (o.turn_slip ? 2 : 1);
}

bool Mount(Params& p, Side side) noexcept {
  if (p.file_side == Side::kAsFile) return false;  // no handedness: nothing to mirror
  const bool mirror = side != Side::kAsFile && side != p.file_side;
  if (mirror != p.mirrored) MirrorCoefficients(p);
  return true;
}

Side MountedSide(const Params& p) noexcept {
  if (p.file_side == Side::kAsFile || !p.mirrored) return p.file_side;
  return p.file_side == Side::kLeft ? Side::kRight : Side::kLeft;
}

// The values the law derives from p's parameters, written into p in place: no copy of the
// whole struct, so its padding stays as it was and mounting back gives the Model's bytes again.
void PrepareInPlace(Prepared& p) noexcept {
  const Real c = p.VERTICAL_STIFFNESS * p.UNLOADED_RADIUS / p.FNOMIN;
  const Real disc = c * c - Real(4) * p.Q_FZ2;
  p.Q_FZ1 = disc > 0 ? std::sqrt(disc) : Real(0);
  p.Fz0_prime_N = p.LFZO * p.FNOMIN;
  const Real kHalfPi = Real(1.5707963267948966);
  const Real Cx = p.PCX1 * p.LCX, Cy = p.PCY1 * p.LCY;
  p.peak_x = Cx > 1 ? rmath::inl::Tan(kHalfPi / Cx) : Real(0);
  p.peak_y = Cy > 1 ? rmath::inl::Tan(kHalfPi / Cy) : Real(0);
  p.pky4_is_two = !(p.PKY4 < 2) && !(p.PKY4 > 2);
  const Real R0 = p.UNLOADED_RADIUS, r_v = p.UNLOADED_RADIUS / p.LONGVL;
  p.re_a_m = R0 * p.Q_RE0;
  p.re_b_m = R0 * p.Q_V1 * r_v * r_v;
  p.Cx = Cx;
  p.Cy = Cy;
  p.Kx1 = p.PKX1 * p.LKX;
  p.Kx2 = p.PKX2 * p.LKX;
  p.SHx1 = p.PHX1 * p.LHX;
  p.SHx2 = p.PHX2 * p.LHX;
  p.SVx1 = p.PVX1 * p.LVX;
  p.SVx2 = p.PVX2 * p.LVX;
  p.Kya1_N = p.PKY1 * p.Fz0_prime_N * p.LKY;
  p.Dt_scale_mpN = (R0 / p.Fz0_prime_N) * p.LTR;
  p.Mx_scale_m = R0 * p.LMX;
  p.My_scale_Nm = -R0 * p.FNOMIN * p.LMY;
  p.s_scale_m = R0 * p.LS;
  p.Mx_offset = p.QSX1 * p.LVMX;
  p.Br_mu_scale = p.QBZ9 * p.LKY;
  p.Ex_kappa_pos = 1 - p.PEX4;
  p.Ex_kappa_neg = 1 + p.PEX4;
  p.Fz_speed_s = p.Q_V2 * (R0 / p.LONGVL);
  p.Rl_force_floor_N = Real(1e-3) * p.FNOMIN;
  p.Q_FZ1_sq = p.Q_FZ1 * p.Q_FZ1;
  p.Q_FZ2_x4 = 4 * p.Q_FZ2;
  p.Q_FZ2_x2 = 2 * p.Q_FZ2;
  p.rim_bottom_m = p.RIM_RADIUS + p.BOTTOM_OFFST;
  p.bottom_defl_m = R0 - p.RIM_RADIUS - p.BOTTOM_OFFST;
  const auto zero = [](Real v) { return !(v < 0) && !(v > 0); };
  p.no_PKX3 = zero(p.PKX3);
  p.no_PKY5 = zero(p.PKY5);
  p.no_SHyk = zero(p.RHY1) && zero(p.RHY2);
  p.no_SHxa = zero(p.RHX1);
  p.no_ply_steer = zero(p.RVY1) && zero(p.RVY2) && zero(p.RVY3);
  p.no_Mx_mixed = zero(p.QSX4);
  p.no_Mx_load = zero(p.QSX10);
  p.no_Q_FCY2 = zero(p.Q_FCY2);
  p.no_Q_FCX = zero(p.Q_FCX);
  p.no_Q_FCY = zero(p.Q_FCY);
  p.at_inflpres = PressureFactorsAt(p, p.INFLPRES);
  p.Q_A1_eff = p.Q_A1;
  p.Q_A2_eff = p.Q_A2;
  const Real ratio = p.UNLOADED_RADIUS * (p.VERTICAL_STIFFNESS / p.FNOMIN);
  if (!(std::abs(p.Q_A1) > 0) && !(std::abs(p.Q_A2) > 0) && ratio > 0) {
    // MFeval's empirical MF 5.2 default ("empirically discovered") for files without Q_A1/Q_A2.
    const Real y = rmath::inl::Log(ratio) / Real(2.302585092994046);  // log10
    p.Q_A1_eff = Real(-0.0388) * y * y * y + Real(0.2509) * y * y + Real(-0.6283) * y + Real(0.6279);
    p.Q_A2_eff = Real(1.693) * p.Q_A1_eff * p.Q_A1_eff;
  }
}

Prepared Prepare(const Params& params) noexcept {
  Prepared p;
  static_cast<Params&>(p) = params;
  PrepareInPlace(p);
  return p;
}

bool Mount(Prepared& p, Side side) noexcept {
  const bool mirrored = p.mirrored;
  if (!Mount(static_cast<Params&>(p), side)) return false;
  if (p.mirrored != mirrored) PrepareInPlace(p);
  return true;
}

Status Validate(const Params& p, LoadError& err) noexcept {
  err = LoadError{};
  struct Field {
    const char* key;
    Real Params::*field;
  };
  static constexpr Field kFields[] = {
#define RTIRE_MF_FIELD(name, dim, def) {#name, &Params::name},
      RTIRE_MF_PARAMS(RTIRE_MF_FIELD)
      RTIRE_MF_INERTIA_PARAMS(RTIRE_MF_FIELD)
#undef RTIRE_MF_FIELD
  };
  for (const Field& f : kFields) {
    if (!std::isfinite(p.*f.field)) {
      err = LoadError{Status::kInvalidParameter, 0, f.key, "non-finite value"};
      return err.status;
    }
  }
  struct Rule {
    bool ok;
    const char* key;
    const char* msg;
  };
  const Real c = p.VERTICAL_STIFFNESS * p.UNLOADED_RADIUS / p.FNOMIN;
  const Rule rules[] = {
      {p.UNLOADED_RADIUS > 0, "UNLOADED_RADIUS", "must be > 0"},
      {p.WIDTH >= 0, "WIDTH", "must be >= 0"},
      {p.FNOMIN > 0, "FNOMIN", "must be > 0 (every load is normalised by it)"},
      {p.LFZO > 0, "LFZO", "must be > 0 (Fz0' = LFZO FNOMIN divides dfz)"},
      {p.VERTICAL_STIFFNESS > 0, "VERTICAL_STIFFNESS", "must be > 0"},
      {p.NOMPRES > 0, "NOMPRES", "must be > 0 (dpi = (p - NOMPRES)/NOMPRES)"},
      {p.INFLPRES > 0, "INFLPRES", "must be > 0"},
      {p.LONGVL > 0, "LONGVL", "must be > 0 (speeds are normalised by it)"},
      {p.VXLOW > 0, "VXLOW", "must be > 0 (low-speed model divides by it)"},
      {p.VERTICAL_DAMPING >= 0, "VERTICAL_DAMPING", "must be >= 0"},
      {p.FZMIN >= 0 && p.FZMIN <= p.FZMAX, "FZMIN", "needs 0 <= FZMIN <= FZMAX"},
      {p.FZMAX > 0, "FZMAX", "must be > 0"},
      {p.KPUMIN <= p.KPUMAX, "KPUMIN", "needs KPUMIN <= KPUMAX"},
      {p.ALPMIN <= p.ALPMAX, "ALPMIN", "needs ALPMIN <= ALPMAX"},
      {p.CAMMIN <= p.CAMMAX, "CAMMIN", "needs CAMMIN <= CAMMAX"},
      {p.PRESMIN > 0 && p.PRESMIN <= p.PRESMAX, "PRESMIN", "needs 0 < PRESMIN <= PRESMAX"},
      {c * c - Real(4) * p.Q_FZ2 > 0, "Q_FZ2",
       "too large: Q_FZ1 = sqrt((Cz0 R0/Fz0)^2 - 4 Q_FZ2) would not be real"},
      {p.Q_FZ2 >= 0, "Q_FZ2", "must be >= 0 (load-deflection curve must rise)"},
      // The rigid ring's (docs/comfort.md): read for every file, so a bad value fails at load.
      {p.LONGITUDINAL_STIFFNESS > 0, "LONGITUDINAL_STIFFNESS", "must be > 0"},
      {p.LATERAL_STIFFNESS > 0, "LATERAL_STIFFNESS", "must be > 0"},
      {p.YAW_STIFFNESS > 0, "YAW_STIFFNESS", "must be > 0"},
      {p.FREQ_LONG > 0, "FREQ_LONG", "must be > 0"},
      {p.FREQ_LAT > 0, "FREQ_LAT", "must be > 0"},
      {p.FREQ_YAW > 0, "FREQ_YAW", "must be > 0"},
      {p.FREQ_WINDUP > 0, "FREQ_WINDUP", "must be > 0"},
      {p.DAMP_LONG >= 0 && p.DAMP_LONG <= 1, "DAMP_LONG", "must be in [0, 1]"},
      {p.DAMP_LAT >= 0 && p.DAMP_LAT <= 1, "DAMP_LAT", "must be in [0, 1]"},
      {p.DAMP_YAW >= 0 && p.DAMP_YAW <= 1, "DAMP_YAW", "must be in [0, 1]"},
      {p.DAMP_WINDUP >= 0 && p.DAMP_WINDUP <= 1, "DAMP_WINDUP", "must be in [0, 1]"},
      {p.DAMP_RESIDUAL >= 0, "DAMP_RESIDUAL", "must be >= 0"},
      {p.DAMP_VLOW >= 0, "DAMP_VLOW", "must be >= 0"},
      {p.MASS > 0, "MASS", "must be > 0"},
      {p.IXX > 0, "IXX", "must be > 0"},
      {p.IYY > 0, "IYY", "must be > 0"},
      {p.BELT_MASS > 0, "BELT_MASS", "must be > 0"},
      {p.BELT_IXX > 0, "BELT_IXX", "must be > 0"},
      {p.BELT_IYY > 0, "BELT_IYY", "must be > 0"},
  };
  for (const Rule& r : rules) {
    if (!r.ok) {
      err = LoadError{Status::kInvalidParameter, 0, r.key, r.msg};
      return err.status;
    }
  }
  return Status::kOk;
}


}  // namespace rtire::mf
