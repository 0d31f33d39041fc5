#include "rig/ring_rig.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <utility>

#include "rtire/laws/mf.h"
#include "rtire/tire.h"

namespace rtire::rig {
namespace {

constexpr double kTwoPi = 6.283185307179586;

Tire Configured(const Model& m, RingMode mode, double dt_s, bool& ok) {
  Tire t;
  TireConfig cfg;
  cfg.ring = mode;
  ok = t.Configure(m, cfg, Dt{static_cast<std::int64_t>(std::llround(dt_s * 1e9))}) == Status::kOk && ok;
  return t;
}

WheelInput RimAt(double x_m, double h_m, double speed_mps, double omega_radps) {
  WheelInput in;
  in.carrier.centre_pos_E_m = Vec3(static_cast<Real>(x_m), 0, static_cast<Real>(h_m));
  in.carrier.centre_vel_E_mps = Vec3(static_cast<Real>(speed_mps), 0, 0);
  in.omega_radps = static_cast<Real>(omega_radps);
  return in;
}

AxleSample Sample(double t_s, double x_m, const StepOutput& o) {
  AxleSample s;
  s.t_s = t_s;
  s.x_m = x_m;
  s.fx_N = static_cast<double>(o.centre.F_E_N.x());
  s.fy_N = static_cast<double>(o.centre.F_E_N.y());
  s.fz_N = static_cast<double>(o.centre.F_E_N.z());
  s.mx_Nm = static_cast<double>(o.centre.M_E_Nm.x());
  s.my_Nm = static_cast<double>(o.centre.M_E_Nm.y());
  s.mz_Nm = static_cast<double>(o.centre.M_E_Nm.z());
  return s;
}

bool Finite(const AxleSample& s) {
  return std::isfinite(s.fx_N + s.fy_N + s.fz_N + s.mx_Nm + s.my_Nm + s.mz_Nm);
}

// The law's penetration for F_z at rest (bisection in (0, R0/2)); false when it never carries it.
bool LawPenetration(const Model& m, double Fz_N, double& rho_m) {
  double lo = 0, hi = 0.5 * static_cast<double>(Geometry(m).R0_m);
  const auto F = [&](double r) { return static_cast<double>(VerticalForce(m, static_cast<Real>(r), 0, SlipInput{})); };
  if (!(F(hi) >= Fz_N)) return false;
  for (int k = 0; k < 80; ++k) {
    const double mid = 0.5 * (lo + hi);
    (F(mid) < Fz_N ? lo : hi) = mid;
  }
  rho_m = 0.5 * (lo + hi);
  return true;
}

}  // namespace

bool LoadedHeight(const Model& m, const RingPrepared& ring, double Fz_N, double& h_m) {
  double rho_law = 0;
  if (!LawPenetration(m, Fz_N, rho_law)) return false;
  const double r0 = static_cast<double>(Geometry(m).R0_m);
  h_m = ring.active ? r0 - rho_law / static_cast<double>(ring.s_z) - Fz_N / static_cast<double>(ring.c_bz)
                    : r0 - rho_law;
  return true;
}

RingState ModesKick(const RingPrepared& p, double r_m) {
  const RingLoadedModes cf = LoadedStandstillModes(p, static_cast<Real>(r_m));
  RingState k;
  k.z_m = Real(1e-4);
  for (const auto& [f_Hz, x_m] : {std::pair{static_cast<double>(cf.fore_aft_low_Hz), 1e-4},
                                   std::pair{static_cast<double>(cf.fore_aft_high_Hz), 3e-4}}) {
    // (K - w^2 M) e = 0, first row, with K_12 = -c_rx r (theta > 0 forward rolling)
    const double w2 = (kTwoPi * f_Hz) * (kTwoPi * f_Hz);
    const double a = static_cast<double>(p.c_bx + p.c_rx) - w2 * static_cast<double>(p.m_kg);
    const double theta = a * x_m / (static_cast<double>(p.c_rx) * r_m);
    k.x_m += static_cast<Real>(x_m);
    k.theta_rad += static_cast<Real>(theta);
    k.u_m += static_cast<Real>(-(x_m - r_m * theta));
  }
  k.y_m = Real(1e-4);
  k.psi_rad = Real(3e-4);
  k.phi_rad = Real(3e-4);
  return k;
}

std::vector<AxleSample> RingModesRun(const Model& m, double h_m, double speed_mps, double dt_s, double settle_s,
                                     double record_s, const RingState& kick, bool& ok) {
  ok = true;
  Tire t = Configured(m, RingMode::kOn, dt_s, ok);
  std::vector<AxleSample> out;
  if (!ok) return out;
  double re_m = h_m;
  StepOutput o;
  const long settle = std::lround(settle_s / dt_s), record = std::lround(record_s / dt_s);
  for (long k = 0; k < settle; ++k) {
    ok = t.Step(RimAt(0, h_m, speed_mps, speed_mps / re_m), o) == StepStatus::kAccepted && ok;
    if (o.Re_m > 0) re_m = static_cast<double>(o.Re_m);
  }
  TireState s = t.state();
  s.ring.x_m += kick.x_m;
  s.ring.z_m += kick.z_m;
  s.ring.theta_rad += kick.theta_rad;
  s.ring.u_m += speed_mps > 0 ? Real(0) : kick.u_m;  // rolling: the patch slips, no sticking point
  s.ring.y_m += kick.y_m;
  s.ring.psi_rad += kick.psi_rad;
  s.ring.phi_rad += kick.phi_rad;
  t.Restore(s);
  out.reserve(static_cast<std::size_t>(record));
  const double omega = speed_mps / re_m;  // held through the record: the belt's response alone
  for (long k = 0; k < record; ++k) {
    ok = t.Step(RimAt(0, h_m, speed_mps, omega), o) == StepStatus::kAccepted && ok;
    out.push_back(Sample(dt_s * static_cast<double>(k), 0, o));
    ok = ok && Finite(out.back());
  }
  return out;
}

std::vector<double> Spectrum(const std::vector<double>& x, double dt_s, const std::vector<double>& f_Hz) {
  double mean = 0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(std::max<std::size_t>(x.size(), 1));
  const std::size_t n = x.size();
  std::vector<double> a;
  a.reserve(f_Hz.size());
  for (double f : f_Hz) {
    double c = 0, s = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double w = 0.5 - 0.5 * std::cos(kTwoPi * static_cast<double>(k) / static_cast<double>(n));
      const double ph = kTwoPi * f * dt_s * static_cast<double>(k);
      c += w * (x[k] - mean) * std::cos(ph);
      s += w * (x[k] - mean) * std::sin(ph);
    }
    a.push_back(4 * std::hypot(c, s) / static_cast<double>(std::max<std::size_t>(n, 1)));
  }
  return a;
}

double PeakIn(const std::vector<double>& spectrum, const std::vector<double>& f_Hz, double lo_Hz, double hi_Hz) {
  double best = -1, at = 0;
  for (std::size_t k = 1; k + 1 < f_Hz.size(); ++k) {
    if (f_Hz[k] < lo_Hz || f_Hz[k] > hi_Hz) continue;
    // a local maximum, so that a flank of a neighbouring mode is not taken for a peak
    if (spectrum[k] >= spectrum[k - 1] && spectrum[k] >= spectrum[k + 1] && spectrum[k] > best) {
      best = spectrum[k];
      at = f_Hz[k];
    }
  }
  return at;
}

std::vector<AxleSample> CleatDrumRun(const Model& m, RingMode mode, const roads::ContactSetup& contact,
                                     const roads::Road& road, double h_m, double x_from_m, double x_to_m,
                                     double speed_mps, double dt_s, bool& ok) {
  ok = true;
  Tire t = Configured(m, mode, dt_s, ok);
  std::vector<AxleSample> out;
  if (!ok) return out;
  RoadContact rc{&road, &contact, {}};
  double re_m = h_m;
  StepOutput o;
  // settled on the flat before the cleat for 0.5 s (the ring's static deflection), then along x
  for (int k = 0; k < static_cast<int>(0.5 / dt_s); ++k) {
    ok = t.Step(RimAt(x_from_m, h_m, speed_mps, speed_mps / re_m), rc, o) == StepStatus::kAccepted && ok;
    if (o.Re_m > 0) re_m = static_cast<double>(o.Re_m);
  }
  const long n = static_cast<long>(std::floor((x_to_m - x_from_m) / (speed_mps * dt_s)));
  out.reserve(static_cast<std::size_t>(n + 1));
  for (long k = 0; k <= n; ++k) {
    const double time = dt_s * static_cast<double>(k), x = x_from_m + speed_mps * time;
    ok = t.Step(RimAt(x, h_m, speed_mps, speed_mps / re_m), rc, o) == StepStatus::kAccepted && ok;
    if (o.Re_m > 0) re_m = static_cast<double>(o.Re_m);
    out.push_back(Sample(time, x, o));
    ok = ok && Finite(out.back());
  }
  return out;
}

double RimSpinInertia(const Model& m, const RingPrepared& ring) {
  const mf::Params* p = ParamsOf<mf::Params>(m);
  const double wheel = p != nullptr ? static_cast<double>(p->IYY) : 1.0;
  return ring.active ? wheel - static_cast<double>(ring.Iyy_kgm2) : wheel;
}

JudderModel JudderModelOf(const Model& m, const RingPrepared& p, double Fz_N, double h_m, double speed_mps,
                          double I_rim_kgm2) {
  JudderModel j;
  j.m_kg = static_cast<double>(p.m_kg);
  j.Ib_kgm2 = static_cast<double>(p.Iyy_kgm2);
  j.Ir_kgm2 = I_rim_kgm2;
  j.cbx_Npm = static_cast<double>(p.c_bx);
  j.kbx_Nspm = static_cast<double>(p.k_bx);
  j.cth_Nmprad = static_cast<double>(p.c_btheta);
  j.kth_Nmsprad = static_cast<double>(p.k_btheta);
  j.crx_Npm = static_cast<double>(p.c_rx);
  j.Fz_N = Fz_N;
  j.z0_m = Fz_N / j.cbx_Npm;  // c_bz = c_bx
  j.r_m = h_m + j.z0_m;
  const RuntimeProperties x = ZeroSlipProperties(m, static_cast<Real>(Fz_N), 0, static_cast<Real>(speed_mps),
                                                 static_cast<Real>(speed_mps / j.r_m), 0, 1);
  j.Re_m = static_cast<double>(x.Re_m);
  j.lambda_1ps = std::abs(speed_mps) * j.crx_Npm / std::abs(static_cast<double>(x.Kxk_N));  // |V| / sigma_rx
  return j;
}

double JudderGain(const JudderModel& j, double f_Hz) {
  using C = std::complex<double>;
  const C s(0, kTwoPi * f_Hz);
  const C side_x = j.cbx_Npm + j.kbx_Nspm * s, side_th = j.cth_Nmprad + j.kth_Nmsprad * s;
  // Unknowns X (belt fore-aft), Phi (wind-up), Theta (rim spin angle), U (patch deflection); a
  // unit brake torque on the rim.
  C A[4][5] = {
      {j.m_kg * s * s + side_x, 0, 0, -j.crx_Npm, 0},  // m x'' = -side_x x + c_rx u
      {-j.Fz_N, j.Ib_kgm2 * s * s + side_th, j.Ib_kgm2 * s * s, j.r_m * j.crx_Npm, 0},  // I_b (theta + phi)''
      {j.Fz_N - j.z0_m * side_x, -side_th, j.Ir_kgm2 * s * s, 0, -1},  // I_r theta'' = side - T
      {s, -j.r_m * s, -j.Re_m * s, s + j.lambda_1ps, 0}};  // u' = -V_sx,b - lambda u
  for (int c = 0; c < 4; ++c) {
    int piv = c;
    for (int r = c + 1; r < 4; ++r)
      if (std::abs(A[r][c]) > std::abs(A[piv][c])) piv = r;
    for (int k = 0; k < 5; ++k) std::swap(A[c][k], A[piv][k]);
    for (int r = c + 1; r < 4; ++r) {
      const C f = A[r][c] / A[c][c];
      for (int k = c; k < 5; ++k) A[r][k] -= f * A[c][k];
    }
  }
  C x[4];
  for (int c = 3; c >= 0; --c) {
    C v = A[c][4];
    for (int k = c + 1; k < 4; ++k) v -= A[c][k] * x[k];
    x[c] = v / A[c][c];
  }
  return std::abs(side_x * x[0]);
}

double JudderPeak(const JudderModel& j, double lo_Hz, double hi_Hz) {
  double best = -1, at = lo_Hz;
  for (double f = lo_Hz; f <= hi_Hz + 1e-9; f += 0.01) {
    const double g = JudderGain(j, f);
    if (g > best) {
      best = g;
      at = f;
    }
  }
  return at;
}

double InterpolatedPeak(const std::vector<double>& f_Hz, const std::vector<double>& y) {
  if (y.empty() || f_Hz.size() < y.size()) return 0;
  const std::size_t k = static_cast<std::size_t>(std::max_element(y.begin(), y.end()) - y.begin());
  if (k == 0 || k + 1 >= y.size()) return f_Hz[k];
  const double a = y[k - 1], b = y[k], c = y[k + 1], den = a - 2 * b + c;
  return den < 0 ? f_Hz[k] + 0.5 * (a - c) / den * (f_Hz[k + 1] - f_Hz[k]) : f_Hz[k];
}

std::vector<double> BrakeJudderTransfer(const Model& m, RingMode mode, double h_m, double speed_mps, double I_rim_kgm2,
                                        double T0_Nm, double T1_Nm, const std::vector<double>& f_Hz, double dt_s,
                                        bool& ok) {
  ok = true;
  std::vector<double> gain;
  for (double f : f_Hz) {
    Tire t = Configured(m, mode, dt_s, ok);
    if (!ok) return gain;
    double omega = speed_mps / h_m;
    StepOutput o;
    const double settle_s = 1.0, record_s = std::max(0.5, 20.0 / f);
    const long n = std::lround((settle_s + record_s) / dt_s), n0 = std::lround(settle_s / dt_s);
    double c = 0, s = 0;
    long used = 0;
    for (long k = 0; k < n; ++k) {
      const double time = dt_s * static_cast<double>(k);
      const double T = T0_Nm + (k >= n0 / 2 ? T1_Nm * std::sin(kTwoPi * f * time) : 0.0);
      ok = t.Step(RimAt(0, h_m, speed_mps, omega), o) == StepStatus::kAccepted && ok;
      // The rim's spin: I omega' = M_y (the tyre's moment on the rim about +y) - T sgn(omega);
      // semi-implicit in nothing but the brake, explicit in the tyre's moment (dt << the modes).
      omega += dt_s * (static_cast<double>(o.centre.M_E_Nm.y()) - T) / I_rim_kgm2;
      if (k >= n0) {
        const double ph = kTwoPi * f * time;
        c += static_cast<double>(o.centre.F_E_N.x()) * std::cos(ph);
        s += static_cast<double>(o.centre.F_E_N.x()) * std::sin(ph);
        ++used;
      }
      ok = ok && std::isfinite(omega);
    }
    gain.push_back(2 * std::hypot(c, s) / static_cast<double>(std::max(used, 1L)) / T1_Nm);
  }
  return gain;
}

}  // namespace rtire::rig
