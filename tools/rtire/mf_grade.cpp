#include "rtire/mf_grade.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rtire::tools {
namespace {

// The edges of a declared range: the outer half of each side, from half-way between the
// reference point and an end to that end. The core is the rest.
constexpr double kEdge = 0.5;
// A curvature bound (E <= 1) is clipped by the evaluation; its region is sought out to here.
constexpr double kFarthest = 0.99;

// The ranges a check samples, each with the reference point its ends are cut back towards.
enum Axis : int { kLoad = 0, kPressure, kCamber, kAlpha, kKappa, kAxes };
constexpr int kEnds = 2 * kAxes;  // end 2 a: the range's low end, 2 a + 1: its high end

struct AxisInfo {
  Real mf::Params::*lo;
  Real mf::Params::*hi;
  const char* lo_key;
  const char* hi_key;
  const char* symbol;
  const char* unit;
  double scale;  // SI value times scale = the printed value
};

const AxisInfo kAxisInfo[kAxes] = {
    {&mf::Params::FZMIN, &mf::Params::FZMAX, "FZMIN", "FZMAX", "F_z", "kN", 1e-3},
    {&mf::Params::PRESMIN, &mf::Params::PRESMAX, "PRESMIN", "PRESMAX", "p", "kPa", 1e-3},
    {&mf::Params::CAMMIN, &mf::Params::CAMMAX, "CAMMIN", "CAMMAX", "gamma", "deg", 57.29577951308232},
    {&mf::Params::ALPMIN, &mf::Params::ALPMAX, "ALPMIN", "ALPMAX", "alpha", "deg", 57.29577951308232},
    {&mf::Params::KPUMIN, &mf::Params::KPUMAX, "KPUMIN", "KPUMAX", "kappa", "", 1.0},
};

// The axes each check samples (mf_check.cpp: CheckDomain). Ex's kappa and Ey's alpha are only
// their signs, not ranges.
unsigned AxesOf(mf::Check c, bool mf52) {
  constexpr unsigned L = 1u << kLoad, P = 1u << kPressure, G = 1u << kCamber, A = 1u << kAlpha, K = 1u << kKappa;
  unsigned m = 0;
  switch (c) {
    case mf::Check::kCxPositive:
    case mf::Check::kCyPositive:
    case mf::Check::kCtPositive: m = 0; break;
    case mf::Check::kExAtMostOne:
    case mf::Check::kExaAtMostOne:
    case mf::Check::kEykAtMostOne: m = L; break;
    case mf::Check::kKxkPositive: m = L | P; break;
    case mf::Check::kDxPositive:
    case mf::Check::kDyPositive:
    case mf::Check::kKyaNegative:
    case mf::Check::kBtPositive:
    case mf::Check::kEyAtMostOne: m = L | P | G; break;
    case mf::Check::kEtAtMostOne: m = L | P | G | A; break;
    case mf::Check::kGxaPositive:
    case mf::Check::kGykPositive: m = L | P | G | A | K; break;
    case mf::Check::kCount: break;
  }
  return mf52 ? m & ~P : m;  // MF 5.2 has no pressure terms: the check runs at NOMPRES alone
}

const char* UnitOf(mf::Check c) {
  switch (c) {
    case mf::Check::kDxPositive:
    case mf::Check::kDyPositive:
    case mf::Check::kKxkPositive: return " N";
    case mf::Check::kKyaNegative: return " N/rad";
    default: return "";
  }
}

// "Ex<=1" -> "Ex <= 1".
std::string Spaced(const char* name) {
  std::string s;
  for (const char* c = name; *c != '\0'; ++c) {
    const bool op = *c == '<' || *c == '>' || *c == '=';
    const bool prev_op = c != name && (c[-1] == '<' || c[-1] == '>' || c[-1] == '=');
    if (op && !prev_op) s += ' ';
    s += *c;
    if (op && c[1] != '=' ) s += ' ';
  }
  return s;
}

std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

// The grid's ends as mf::CheckCoefficients uses them (its lowest load is at least 1 % of FNOMIN).
Real LowEnd(const mf::Params& p, int axis) {
  const Real lo = p.*kAxisInfo[axis].lo;
  return axis == kLoad ? std::max(lo, Real(0.01) * p.FNOMIN) : lo;
}

Real Reference(const mf::Params& p, int axis) {
  const Real ref = axis == kLoad ? p.FNOMIN : axis == kPressure ? p.NOMPRES : Real(0);
  return std::clamp(ref, LowEnd(p, axis), std::max(p.*kAxisInfo[axis].hi, LowEnd(p, axis)));
}

// p with each end e moved the fraction cut[e] of the way towards its axis' reference point.
mf::Params Cut(const mf::Params& p, const double (&cut)[kEnds]) {
  mf::Params q = p;
  for (int a = 0; a < kAxes; ++a) {
    const Real ref = Reference(p, a), lo = LowEnd(p, a), hi = p.*kAxisInfo[a].hi;
    q.*kAxisInfo[a].lo = lo + Real(cut[2 * a]) * (ref - lo);
    q.*kAxisInfo[a].hi = hi + Real(cut[2 * a + 1]) * (ref - hi);
  }
  return q;
}

bool Holds(const mf::Params& q, mf::Check c, mf::Finding* worst = nullptr) {
  static mf::CheckReport r;  // ~1 KB, reused (tool-side, single-threaded)
  const bool ok = mf::CheckCoefficients(q, r, mf::CheckBit(c)) == Status::kOk;
  if (!ok && worst != nullptr && r.count > 0) *worst = r.findings[0];
  return ok;
}

// The curvature factors the evaluation clips at 1 when it applies the file's limits (use mode
// 1xx, the default and the runtime's: mf_eval.cpp).
bool ClippedAtOne(mf::Check c) {
  return c == mf::Check::kExAtMostOne || c == mf::Check::kEyAtMostOne || c == mf::Check::kEtAtMostOne ||
         c == mf::Check::kExaAtMostOne || c == mf::Check::kEykAtMostOne;
}

// The smallest fraction f in (0, max_cut] of the ends in `ends` (a mask) cut back by f for which c
// holds, by bisection; < 0 if it does not hold at max_cut.
double LeastCut(const mf::Params& p, mf::Check c, unsigned ends, double max_cut) {
  auto holds_at = [&](double f) {
    double cut[kEnds] = {};
    for (int e = 0; e < kEnds; ++e)
      if ((ends >> e) & 1u) cut[e] = f;
    return Holds(Cut(p, cut), c);
  };
  if (!holds_at(max_cut)) return -1;
  double lo = 0, hi = max_cut;  // fails at lo, holds at hi
  for (int i = 0; i < 14; ++i) {
    const double mid = 0.5 * (lo + hi);
    (holds_at(mid) ? hi : lo) = mid;
  }
  return hi;
}

// "F_z 78.75 kN, gamma 15 deg, kappa < 0": a finding's place on the axes the check samples.
std::string Where(const mf::Finding& f, unsigned axes) {
  const double at[kAxes] = {f.Fz_N, f.p_pa, f.gamma_rad, f.alpha_rad, f.kappa};
  std::string s;
  for (int a = 0; a < kAxes; ++a) {
    if (((axes >> a) & 1u) == 0) continue;
    const AxisInfo& x = kAxisInfo[a];
    s += (s.empty() ? "" : ", ") + std::string(x.symbol) + " " + Num(at[a] * x.scale) + (*x.unit ? " " : "") + x.unit;
  }
  if (f.check == mf::Check::kExAtMostOne) s += std::string(s.empty() ? "" : ", ") + (f.kappa < 0 ? "kappa < 0" : "kappa > 0");
  if (f.check == mf::Check::kEyAtMostOne) s += std::string(s.empty() ? "" : ", ") + (f.alpha_rad < 0 ? "alpha < 0" : "alpha > 0");
  return s;
}

std::string WorstText(const mf::Finding& f, unsigned axes) {
  std::string s = "worst " + Num(f.worst) + UnitOf(f.check);
  const std::string w = Where(f, axes);
  if (!w.empty()) s += " at " + w;
  return s + "; " + std::to_string(f.failures) + " of " + std::to_string(f.checked) + " samples";
}

std::string Value(int axis, Real v) {
  const AxisInfo& x = kAxisInfo[axis];
  return Num(v * x.scale) + (*x.unit ? " " : "") + x.unit;
}

// True when the cut `ends` (a mask) by `f` removes the worst sample w on each of those ends: a cut
// that holds only because the shifted grid steps over w (w inside the cut range) says nothing.
bool RemovesWorst(const mf::Params& p, const mf::Finding& w, unsigned ends, double f) {
  const double at[kAxes] = {w.Fz_N, w.p_pa, w.gamma_rad, w.alpha_rad, w.kappa};
  for (int a = 0; a < kAxes; ++a) {
    const Real ref = Reference(p, a), lo = LowEnd(p, a), hi = p.*kAxisInfo[a].hi;
    if (((ends >> (2 * a)) & 1u) && !(at[a] < lo + Real(f) * (ref - lo))) return false;
    if (((ends >> (2 * a)) & 2u) && !(at[a] > hi + Real(f) * (ref - hi))) return false;
  }
  return true;
}

// The region where the finding's check holds: the ends (one end, or both of one axis, each cut
// removing the worst sample; else every end) cut back least far, out to max_cut. "" when it does
// not hold even there.
std::string HoldingRegion(const mf::Params& p, const mf::Finding& w, unsigned axes, double max_cut) {
  const mf::Check c = w.check;
  unsigned all_ends = 0;
  for (int a = 0; a < kAxes; ++a)
    if ((axes >> a) & 1u) all_ends |= 3u << (2 * a);
  unsigned best_ends = 0;
  double best = 2;
  for (int a = 0; a < kAxes; ++a) {
    if (((axes >> a) & 1u) == 0) continue;
    for (const unsigned ends : {1u << (2 * a), 2u << (2 * a), 3u << (2 * a)}) {
      const double f = LeastCut(p, c, ends, max_cut);
      if (f >= 0 && f < best && RemovesWorst(p, w, ends, f)) {
        best = f;
        best_ends = ends;
      }
    }
  }
  const bool every_end = best_ends == 0;
  if (every_end) {
    best = LeastCut(p, c, all_ends, max_cut);
    if (best < 0) return "";
    best_ends = all_ends;
  }
  double cut[kEnds] = {};
  for (int e = 0; e < kEnds; ++e)
    if ((best_ends >> e) & 1u) cut[e] = best;
  const mf::Params q = Cut(p, cut);
  std::string region, beyond;
  for (int a = 0; a < kAxes; ++a) {
    const unsigned ends = (best_ends >> (2 * a)) & 3u;
    if (ends == 0) continue;
    const AxisInfo& x = kAxisInfo[a];
    const std::string lo = Value(a, LowEnd(q, a)), hi = Value(a, q.*x.hi);
    const std::string part = ends == 1u ? std::string(x.symbol) + " >= " + lo
                             : ends == 2u ? std::string(x.symbol) + " <= " + hi
                                          : std::string(x.symbol) + " in [" + lo + ", " + hi + "]";
    region += (region.empty() ? "" : ", ") + part;
    if (ends & 1u) beyond += (beyond.empty() ? "" : ", ") + std::string("down to ") + x.lo_key + " = " + Value(a, LowEnd(p, a));
    if (ends & 2u) beyond += (beyond.empty() ? "" : ", ") + std::string("up to ") + x.hi_key + " = " + Value(a, p.*x.hi);
  }
  if (every_end) return "holds for " + region + "; violated outside it, at the edges of the declared ranges";
  return "holds for " + region + "; violated beyond, " + beyond;
}

GradedCheck Grade1(const mf::Params& p, const mf::Finding& f) {
  GradedCheck g;
  g.check = f.check;
  g.finding = f;
  const std::string name = Spaced(mf::CheckName(f.check));
  const unsigned axes = AxesOf(f.check, p.version == mf::Version::kMf52);
  if (axes == 0) {
    g.grade = Grade::kError;
    g.text = name + " violated: " + name.substr(0, 2) + " = " + Num(f.worst) +
             ", a constant of the file, wrong at every operating point";
    return g;
  }
  if (ClippedAtOne(f.check)) {  // never an error: the evaluation uses E = 1 where the file's E > 1
    g.grade = Grade::kWarning;
    const std::string region = HoldingRegion(p, f, axes, kFarthest);
    g.text = name + " " + (region.empty() ? std::string("violated throughout the declared ranges") : region) + " (" +
             WorstText(f, axes) + "); the evaluation clips " + name.substr(0, name.find(' ')) +
             " to 1 there (the file's limits, use mode 1xx)";
    return g;
  }
  double core_cut[kEnds] = {};
  for (int a = 0; a < kAxes; ++a)
    if ((axes >> a) & 1u) core_cut[2 * a] = core_cut[2 * a + 1] = kEdge;
  mf::Finding inner{};
  if (!Holds(Cut(p, core_cut), f.check, &inner)) {
    g.grade = Grade::kError;
    g.text = name + " violated inside the core of the declared ranges, not only at their edges (" + WorstText(inner, axes) +
             " in the core; over the whole ranges " + WorstText(f, axes) + ")";
    return g;
  }
  g.grade = Grade::kWarning;
  g.text = name + " " + HoldingRegion(p, f, axes, kEdge) + " (" + WorstText(f, axes) + ")";
  return g;
}

}  // namespace

std::size_t CoefficientGrades::count(Grade g) const noexcept {
  return static_cast<std::size_t>(std::count_if(checks.begin(), checks.end(), [g](const GradedCheck& c) { return c.grade == g; }));
}

const char* GradeWord(Grade g, bool strict) noexcept {
  return g == Grade::kError || strict ? "error" : "warning";
}

CoefficientGrades GradeCoefficients(const mf::Params& p) {
  static mf::CheckReport report;  // fixed capacity, no heap
  CoefficientGrades out;
  (void)mf::CheckCoefficients(p, report);
  out.points = report.points;
  for (std::size_t i = 0; i < report.count; ++i) out.checks.push_back(Grade1(p, report.findings[i]));
  return out;
}

}  // namespace rtire::tools
