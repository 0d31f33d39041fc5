// Magic Formula: reading a .tir file into mf::Params (per-key dimensions, FITTYP / PROPERTY_FILE_FORMAT
// detection, USE_MODE check, TYRESIDE mirroring), validation and the derived values.
// Evaluation: mf_eval.cpp. Coefficient check: mf_check.cpp.
#include <cmath>

#include "rtire/models/mf.h"

#include "../rmath_inline.h"
#include "rtire/param_reader.h"
#include "rtire/tir.h"

namespace rtire::mf {
namespace {

// Dimensions used by the parameter list (the list names them without a namespace).
namespace d {
inline constexpr tir::Dim kNone = tir::dim::kNone;
inline constexpr tir::Dim kLength = tir::dim::kLength;
inline constexpr tir::Dim kForce = tir::dim::kForce;
inline constexpr tir::Dim kAngle = tir::dim::kAngle;
inline constexpr tir::Dim kPressure = tir::dim::kPressure;
inline constexpr tir::Dim kSpeed = tir::dim::kSpeed;
inline constexpr tir::Dim kForcePerLength = tir::dim::kForcePerLength;
inline constexpr tir::Dim kForceTimePerLength = tir::dim::kForceTimePerLength;
inline constexpr tir::Dim kInvLength{-1, 0, 0, 0, 0, 0};
inline constexpr tir::Dim kInvLength2{-2, 0, 0, 0, 0, 0};
}  // namespace d

struct Reading {
  const char* key;
  tir::Dim dim;
  double fallback;
  Real Params::*field;
};

constexpr Reading kReadings[] = {
#define RTIRE_MF_READING(name, dim, def) {#name, d::dim, def, &Params::name},
    RTIRE_MF_PARAMS(RTIRE_MF_READING)
#undef RTIRE_MF_READING
};

// Keys that identify or describe the file but do not enter the equations (read so that they are
// not reported as unknown). MFeval 4.0 reads most of them and ignores them too.
constexpr const char* kInformativeKeys[] = {
    "PROPERTY_FILE_FORMAT", "FUNCTION_NAME", "USER_SUB_ID", "N_TIRE_STATES", "HMAX_LOCAL",
    "TIME_SWITCH_INTEG", "ROAD_INCREMENT", "ROAD_DIRECTION", "SWITCH_INTEG", "Q_CAM", "MC_CONTOUR_A",
    "MC_CONTOUR_B", "YAW_STIFFNESS", "FREQ_LONG", "FREQ_LAT", "FREQ_YAW", "FREQ_WINDUP", "DAMP_LONG",
    "DAMP_LAT", "DAMP_YAW", "DAMP_WINDUP", "DAMP_RESIDUAL", "DAMP_VLOW", "Q_BVX", "Q_BVT", "PCMZ1",
    "ELLIPS_SHIFT", "ELLIPS_LENGTH", "ELLIPS_HEIGHT", "ELLIPS_ORDER", "ELLIPS_MAX_STEP",
    "ELLIPS_NWIDTH", "ELLIPS_NLENGTH", "ENV_C1", "ENV_C2", "LGYR", "MBELT", "QTZ1", "LCZ", "LGAX",
    "LGAY", "LGAZ", "LIP", "LMUV", "QPZ1", "FILE_VERSION", "VERTICAL_DEFLECTION_MAX"};

// Force/moment coefficients whose absence changes the curves (warned once, naming the first).
constexpr const char* kCoreCoefficients[] = {"PCX1", "PDX1", "PKX1", "PCY1", "PDY1", "PKY1", "PKY2",
                                             "QBZ1", "QCZ1", "QDZ1"};

// Asymmetric coefficients: mirroring the tyre (y -> -y, so alpha, gamma, Fy, Mx, Mz change sign)
// flips every term that is even in (alpha, gamma) in an odd output, or odd in an even one.
Real Params::*const kMirrored[] = {
    &Params::PHY1, &Params::PHY2, &Params::PVY1, &Params::PVY2, &Params::PEY3, &Params::RBY3,
    &Params::RVY1, &Params::RVY2, &Params::RHX1, &Params::QSX1, &Params::QHZ1, &Params::QHZ2,
    &Params::QDZ3, &Params::QBZ4, &Params::QEZ4, &Params::QDZ6, &Params::QDZ7, &Params::SSZ1};

// Mirrors the tyre (y -> -y): flips the asymmetric coefficients and the `mirrored` flag. The
// derived fields are stale afterwards: Finalize.
void MirrorCoefficients(Params& p) noexcept {
  for (Real Params::*f : kMirrored) p.*f = -(p.*f);
  p.mirrored = !p.mirrored;
}

bool Fail(LoadError& err, Status s, const tir::Entry* e, const char* key, const char* msg) noexcept {
  err.status = s;
  err.line = e != nullptr ? e->line : 0;
  err.key = e != nullptr ? e->key : std::string_view(key);
  err.message = msg;
  return false;
}

Side SideFromText(std::string_view t) noexcept {
  if (tir::NameEquals(t, "LEFT") || tir::NameEquals(t, "L")) return Side::kLeft;
  if (tir::NameEquals(t, "RIGHT") || tir::NameEquals(t, "R")) return Side::kRight;
  return Side::kAsFile;  // 'UNKNOWN', 'SYMMETRIC', blank: no side
}

bool IsInteger(double v) noexcept {
  return std::isfinite(v) && !(std::abs(std::nearbyint(v) - v) > 0.0);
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

bool DetectVersion(const tir::Document& doc, Version& v, std::int32_t& fittyp, const char*& why,
                   const char*& key) noexcept {
  const tir::Entry* f = doc.Find("", "FITTYP");
  if (f != nullptr) {
    key = "FITTYP";
    if (f->kind != tir::ValueKind::kNumber || !IsInteger(f->number)) {
      why = "FITTYP must be an integer (6/52: MF 5.2, 61: MF 6.1, 62: MF 6.2)";
      return false;
    }
    const long n = std::lround(f->number);
    switch (n) {
      case 5: case 6: case 21: case 52: v = Version::kMf52; fittyp = 6; return true;
      case 61: v = Version::kMf61; fittyp = 61; return true;
      case 62: v = Version::kMf62; fittyp = 62; return true;
      default: break;
    }
    why = "unsupported FITTYP: rtire evaluates MF 5.2 (FITTYP 5, 6, 21, 52), 6.1 (61) and 6.2 (62)";
    return false;
  }
  key = "PROPERTY_FILE_FORMAT";
  const tir::Entry* e = doc.Find("", "PROPERTY_FILE_FORMAT");
  if (e != nullptr && e->kind == tir::ValueKind::kString) {
    const std::string_view t = e->text;
    if (tir::NameEquals(t, "PAC2002") || tir::NameEquals(t, "MF_05") || tir::NameEquals(t, "MF_52") ||
        tir::NameEquals(t, "MF52")) {
      v = Version::kMf52;
      fittyp = 6;
      return true;
    }
    if (tir::NameEquals(t, "MF_61") || tir::NameEquals(t, "MF61")) {
      v = Version::kMf61;
      fittyp = 61;
      return true;
    }
    if (tir::NameEquals(t, "MF_62") || tir::NameEquals(t, "MF62")) {
      v = Version::kMf62;
      fittyp = 62;
      return true;
    }
  }
  why = "no FITTYP and no MF PROPERTY_FILE_FORMAT ('PAC2002', 'MF_05'): not a Magic Formula file";
  return false;
}

bool Mount(Params& p, Side side) noexcept {
  if (p.file_side == Side::kAsFile) return false;  // no handedness: nothing to mirror
  const bool mirror = side != Side::kAsFile && side != p.file_side;
  if (mirror != p.mirrored) {
    MirrorCoefficients(p);
    Finalize(p);
  }
  return true;
}

Side MountedSide(const Params& p) noexcept {
  if (p.file_side == Side::kAsFile || !p.mirrored) return p.file_side;
  return p.file_side == Side::kLeft ? Side::kRight : Side::kLeft;
}

void Finalize(Params& p) noexcept {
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

Status Validate(const Params& p, LoadError& err) noexcept {
  err = LoadError{};
  for (const Reading& rd : kReadings) {
    if (!std::isfinite(p.*rd.field)) {
      err = LoadError{Status::kInvalidParameter, 0, rd.key, "non-finite value"};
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
  };
  for (const Rule& r : rules) {
    if (!r.ok) {
      err = LoadError{Status::kInvalidParameter, 0, r.key, r.msg};
      return err.status;
    }
  }
  return Status::kOk;
}

Status Load(tir::Document& doc, Params& out, LoadError& err, LoadOptions opt) noexcept {
  err = LoadError{};
  Params p;
  const char* why = "";
  const char* vkey = "";
  if (!DetectVersion(doc, p.version, p.fittyp, why, vkey)) {
    (void)Fail(err, Status::kUnsupported, doc.Find("", vkey), vkey, why);
    return err.status;
  }
  ParamReader r(doc);
  (void)r.Lookup("", "FITTYP");
  for (const char* k : {"UNLOADED_RADIUS", "WIDTH", "FNOMIN", "VERTICAL_STIFFNESS"}) {
    double v = 0.0;
    if (!r.Required("", k, tir::dim::kNone, v)) break;
  }
  const char* first_absent = nullptr;
  for (const char* k : kCoreCoefficients)
    if (first_absent == nullptr && doc.Find("", k) == nullptr) first_absent = k;
  for (const Reading& rd : kReadings) {
    if (!r.ok()) break;
    double v = 0.0;
    if (r.Optional("", rd.key, rd.dim, v, rd.fallback)) p.*rd.field = static_cast<Real>(v);
  }
  // USE_MODE (ADAMS/TNO): the units digit selects the forces. rtire evaluates combined slip.
  double use_mode = 4.0;
  if (r.ok()) (void)r.Optional("", "USE_MODE", tir::dim::kNone, use_mode, 4.0);
  p.options = opt.options;
  if (r.ok()) {
    const tir::Entry* e = doc.Find("", "USE_MODE");
    if (!IsInteger(use_mode) || use_mode < 0.0) {
      (void)Fail(err, Status::kUnsupported, e, "USE_MODE", "USE_MODE must be a non-negative integer");
      return err.status;
    }
    p.use_mode_file = static_cast<std::int32_t>(std::lround(use_mode));
    switch (p.use_mode_file % 10) {
      case 4: break;
      case 5: p.options.turn_slip = true; break;
      case 0:
        (void)Fail(err, Status::kUnsupported, e, "USE_MODE",
                   "USE_MODE units digit 0 (vertical force only) is not supported: rtire evaluates "
                   "combined slip (units digit 4)");
        return err.status;
      case 1:
        (void)Fail(err, Status::kUnsupported, e, "USE_MODE",
                   "USE_MODE units digit 1 (Fx only) is not supported: rtire evaluates combined "
                   "slip (units digit 4); it never silently zeroes Fy, Mx, Mz");
        return err.status;
      case 2:
        (void)Fail(err, Status::kUnsupported, e, "USE_MODE",
                   "USE_MODE units digit 2 (Fy, Mx, Mz only) is not supported: rtire evaluates "
                   "combined slip (units digit 4); it never silently zeroes Fx");
        return err.status;
      case 3: p.options.combined_slip = false; break;  // uncombined forces and moments
      default:
        (void)Fail(err, Status::kUnsupported, e, "USE_MODE",
                   "USE_MODE units digit must be 3 (uncombined), 4 (combined) or 5 (combined + "
                   "turn slip)");
        return err.status;
    }
  }
  std::string_view side_text;
  if (r.ok()) (void)r.String("", "TYRESIDE", side_text, "LEFT");
  if (!r.ok()) {
    err = r.error();
    return err.status;
  }
  p.file_side = SideFromText(side_text);
  if (opt.mount_side != Side::kAsFile && p.file_side != Side::kAsFile &&
      opt.mount_side != p.file_side) {
    MirrorCoefficients(p);
  } else if (opt.mount_side != Side::kAsFile && p.file_side == Side::kAsFile) {
    r.Warn("", "TYRESIDE", "mount side given but the file's TYRESIDE is not LEFT/RIGHT: not mirrored");
  }
  if (p.version == Version::kMf52 && p.options.turn_slip)
    r.Warn("", "USE_MODE", "turn slip requested for an MF 5.2 file: MF 5.2 has no turn slip, ignored");
  for (const char* k : kInformativeKeys) (void)r.Lookup("", k);
  for (const char* k : {"LGAX", "LGAY", "LGAZ", "LCZ"}) {
    const tir::Entry* e = doc.Find("", k);
    if (e != nullptr && e->kind == tir::ValueKind::kNumber && std::abs(e->number - 1.0) > 0.0)
      r.Warn("", k, "MF 5.2 camber/vertical scaling factor is ignored (as in MFeval 4.0): taken as 1");
  }
  if (first_absent != nullptr)
    r.Warn("", first_absent,
           "force/moment coefficient absent: MFeval 4.0 readTIR default used (as for every "
           "absent key; see docs/magic-formula.md)");
  if (!(p.WIDTH > 0)) r.Warn("", "WIDTH", "WIDTH = 0: contact width 2b is 0");
  r.MarkBlockUsed("MDI_HEADER");
  r.MarkBlockUsed("UNITS");
  r.MarkBlockUsed("SHAPE");
  r.MarkBlockUsed("INERTIA");
  r.ReportUnused();
  Finalize(p);
  if (opt.validate && Validate(p, err) != Status::kOk) {
    const tir::Entry* e = doc.Find("", err.key);
    if (e != nullptr) {
      err.line = e->line;
      err.key = e->key;
    }
    return err.status;
  }
  out = p;
  err = LoadError{};
  return Status::kOk;
}

}  // namespace rtire::mf
