// The rigid ring (ring.h, docs/comfort.md). One step: the residual vertical spring and the patch
// slips at the step's start -> the law once -> the ring's equations of motion advanced by the
// linearly implicit trapezoidal rule (one Newton step of the trapezoidal rule with the linear
// part's Jacobian): exact trapezoidal for the linear sidewall/residual system, so energy is
// kept and the frequency error is (2 pi f dt)^2 / 12 (2.1 % at 80 Hz and 1 ms, 0.5 % at 0.5 ms),
// unconditionally stable for every stiffness, speed and dt.
#include "rtire/ring.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include <Eigen/Geometry>  // cross products

#include "law_input_bounds.h"
#include "ring_step.h"
#include "rmath_inline.h"
#include "runtime_entries.h"
#include "transient_inline.h"  // LowSpeedDamping
#include "rtire/laws/mf.h"
#include "rtire/transient.h"

namespace rtire {
namespace {

constexpr Real kTwoPi = Real(6.283185307179586);
constexpr Real kMinSatSlip = Real(1e-3);       // as the relaxation step's wind-up floor
constexpr Real kMaxSatAngle_rad = Real(1.5);  // alpha_sat cap below pi/2

bool Positive(Real v) noexcept { return v > 0 && std::isfinite(v); }
bool Ratio(Real v) noexcept { return v >= 0 && v <= 1; }

// The residual spring in series: 1/c_r = 1/C_total - 1/c_b; false unless c_b > C_total > 0.
bool Residual(Real c_b, Real total, Real& c_r) noexcept {
  if (!Positive(total) || !(c_b > total)) return false;
  c_r = c_b * total / (c_b - total);
  return Positive(c_r);
}

// Solves A x = b in place (b becomes x) by Gaussian elimination with partial pivoting, a fixed
// loop order (the same bits on every platform). A is the trapezoidal matrix I - dt/2 J, never
// singular for a damped or conservative mechanical J. One instance per block size: unrolled, it
// is a third of the ring step's instructions fewer than a loop over a runtime size.
template <std::size_t N>
void Solve(Real (&A)[N][N], Real (&b)[N]) noexcept {
  for (std::size_t c = 0; c < N; ++c) {
    std::size_t piv = c;
    for (std::size_t r = c + 1; r < N; ++r)
      if (std::abs(A[r][c]) > std::abs(A[piv][c])) piv = r;
    if (piv != c) {
      for (std::size_t k = 0; k < N; ++k) std::swap(A[c][k], A[piv][k]);
      std::swap(b[c], b[piv]);
    }
    const Real inv = Real(1) / A[c][c];
    for (std::size_t r = c + 1; r < N; ++r) {
      const Real f = A[r][c] * inv;
      for (std::size_t k = c; k < N; ++k) A[r][k] -= f * A[c][k];
      b[r] -= f * b[c];
    }
  }
  for (std::size_t c = N; c-- > 0;) {
    Real s = b[c];
    for (std::size_t k = c + 1; k < N; ++k) s -= A[c][k] * b[k];
    b[c] = s / A[c][c];
  }
}

// x = solve(I - dt/2 J, b): b in, x out.
template <std::size_t N>
void TrapezoidSolve(const Real (&J)[N][N], Real dt_s, Real (&bx)[N]) noexcept {
  Real A[N][N];
  for (std::size_t r = 0; r < N; ++r) {
    for (std::size_t c = 0; c < N; ++c) A[r][c] = -Real(0.5) * dt_s * J[r][c];
    A[r][r] += Real(1);
  }
  Solve(A, bx);
}

// b = dt f, A = I - dt/2 J: then x+ = x + solve(A, b).
template <std::size_t N>
void TrapezoidStep(const Real (&J)[N][N], const Real (&f)[N], Real dt_s, Real (&dx)[N]) noexcept {
  for (std::size_t r = 0; r < N; ++r) dx[r] = dt_s * f[r];
  TrapezoidSolve(J, dt_s, dx);
}

// A single oscillator q = [x, v], J = [[0, 1], [-a, -b]] (a = c/m, b = k/m, either 0 allowed):
// the trapezoidal step (I - dt/2 J) dq = dt f in closed form (never singular for a, b >= 0).
void OscillatorStep(Real a, Real b, const Real (&f)[2], Real dt_s, Real (&dq)[2]) noexcept {
  const Real h = Real(0.5) * dt_s, r0 = dt_s * f[0], r1 = dt_s * f[1];
  const Real inv = Real(1) / (Real(1) + h * b + h * h * a);
  dq[0] = ((Real(1) + h * b) * r0 + h * r1) * inv;
  dq[1] = (r1 - h * a * r0) * inv;
}

Real Clamp(Real v, Real lim) noexcept { return std::clamp(v, -lim, lim); }

// The residual yaw spring's damper DAMP_RESIDUAL c_rpsi and the patch's low-speed yaw damping
// DAMP_VLOW c_rpsi, N m s/rad, from the prepared ratios k_rz / c_rz = DAMP_RESIDUAL and
// kv_low_x / c_rx = DAMP_VLOW (c_rz, c_rx > 0 once prepared): RingPrepared keeps its size (the C
// ABI's and the targets' memory figures).
Real ResidualYawDamper(const RingPrepared& p) noexcept { return p.c_rpsi * (p.k_rz_Nspm / p.c_rz); }
Real LowSpeedYawDamper(const RingPrepared& p) noexcept { return p.c_rpsi * (p.kv_low_x_Nspm / p.c_rx); }

// The residual spring that completes the law's total K/sigma at this load and pressure (MF 6.x:
// LONGITUDINAL_STIFFNESS (1 + PCFX1 dfz + PCFX2 dfz^2)(1 + PCFX3 dpi), laterally PCFY):
// 1/c_r = sigma/K - 1/c_side. The prepared one where the law has no lag or where the total
// would need a residual spring above 10 times the side's.
Real ResidualAt(Real K_N, Real sigma_m, Real inv_side, Real c_prepared) noexcept {
  const Real inv = K_N > 0 && sigma_m >= kNoLagSigma_m ? sigma_m / K_N - inv_side : Real(0);
  return inv > Real(0.1) * inv_side ? Real(1) / inv : c_prepared;
}

}  // namespace

Status PrepareRing(const RingStructure& s, Real Cz_Npm, Real Cx_Npm, Real Cy_Npm, Real lever_m, Real dt_s,
                   RingPrepared& out) noexcept {
  out = RingPrepared{};
  const bool ok = Positive(s.belt_mass_kg) && Positive(s.belt_Ixx_kgm2) && Positive(s.belt_Iyy_kgm2) &&
                  Positive(s.freq_long_Hz) && Positive(s.freq_lat_Hz) && Positive(s.freq_yaw_Hz) &&
                  Positive(s.freq_windup_Hz) && Ratio(s.damp_long) && Ratio(s.damp_lat) &&
                  Ratio(s.damp_yaw) && Ratio(s.damp_windup) && s.damp_residual_s >= 0 &&
                  std::isfinite(s.damp_residual_s) && s.damp_vlow_s >= 0 && std::isfinite(s.damp_vlow_s) &&
                  Positive(s.yaw_stiffness_Nmprad) && Positive(Cz_Npm) && Positive(dt_s);
  if (!ok) return Status::kInvalidParameter;
  const Real Cx = s.long_stiffness_Npm > 0 ? s.long_stiffness_Npm : Cx_Npm;
  const Real Cy = s.lat_stiffness_Npm > 0 ? s.lat_stiffness_Npm : Cy_Npm;
  RingPrepared p;
  p.m_kg = s.belt_mass_kg;
  p.Ixx_kgm2 = s.belt_Ixx_kgm2;
  p.Iyy_kgm2 = s.belt_Iyy_kgm2;
  const auto stiff = [](Real inertia, Real f_Hz) noexcept { return inertia * (kTwoPi * f_Hz) * (kTwoPi * f_Hz); };
  const auto damp = [](Real zeta, Real c, Real inertia) noexcept { return Real(2) * zeta * std::sqrt(c * inertia); };
  p.c_bx = p.c_bz = stiff(p.m_kg, s.freq_long_Hz);
  p.c_by = stiff(p.m_kg, s.freq_lat_Hz);
  p.c_btheta = stiff(p.Iyy_kgm2, s.freq_windup_Hz);
  p.c_bpsi = p.c_bphi = stiff(p.Ixx_kgm2, s.freq_yaw_Hz);
  p.k_bx = p.k_bz = damp(s.damp_long, p.c_bx, p.m_kg);
  p.k_by = damp(s.damp_lat, p.c_by, p.m_kg);
  p.k_btheta = damp(s.damp_windup, p.c_btheta, p.Iyy_kgm2);
  p.k_bpsi = p.k_bphi = damp(s.damp_yaw, p.c_bpsi, p.Ixx_kgm2);
  // Laterally the belt's camber rotation under F_y at the lever is in series too: the sidewall
  // side of the series is c_by and c_bphi / r^2, so that the contact point's lateral stiffness
  // is the total. Where the belt alone is softer than the total (MFeval's placeholder ring on a
  // stiff tyre), the spec's 1/c_ry = 1/C_y - 1/c_by (docs/comfort.md "Parameters").
  const Real c_lat_side = Real(1) / (Real(1) / p.c_by + lever_m * lever_m / p.c_bphi);
  p.lateral_total_met = Positive(lever_m) && Residual(c_lat_side, Cy, p.c_ry);
  if (!Positive(lever_m) || !Residual(p.c_bx, Cx, p.c_rx) || (!p.lateral_total_met && !Residual(p.c_by, Cy, p.c_ry)) || !Residual(p.c_bz, Cz_Npm, p.c_rz) ||
      !Residual(p.c_bpsi, s.yaw_stiffness_Nmprad, p.c_rpsi))
    return Status::kInvalidParameter;
  p.inv_side_x = Real(1) / p.c_bx;
  p.inv_side_y = p.lateral_total_met ? Real(1) / c_lat_side : Real(1) / p.c_by;
  p.k_rz_Nspm = s.damp_residual_s * p.c_rz;
  p.kv_low_x_Nspm = s.damp_vlow_s * p.c_rx;
  p.kv_low_y_Nspm = s.damp_vlow_s * p.c_ry;
  p.Cz_Npm = Cz_Npm;
  p.s_z = p.c_rz / Cz_Npm;
  // The stiffest mode (vertical, loaded: the sidewall and the residual spring in parallel) below
  // the Nyquist frequency of the step.
  const Real f_top_Hz = std::sqrt((p.c_bz + p.c_rz) / p.m_kg) / kTwoPi;
  const Real f_max_Hz = std::max({f_top_Hz, s.freq_long_Hz, s.freq_lat_Hz, s.freq_yaw_Hz, s.freq_windup_Hz});
  if (!(f_max_Hz < Real(0.5) / dt_s)) return Status::kInvalidArgument;
  p.active = true;
  out = p;
  return Status::kOk;
}

RingLoadedModes LoadedStandstillModes(const RingPrepared& p, Real r_m) noexcept {
  RingLoadedModes m;
  m.vertical_Hz = std::sqrt((p.c_bz + p.c_rz) / p.m_kg) / kTwoPi;
  // det(K - w^2 M) = 0 for K = [[a, b], [b, d]], M = diag(m, I).
  const Real a = p.c_bx + p.c_rx, b = p.c_rx * r_m, d = p.c_btheta + p.c_rx * r_m * r_m;
  const Real A = p.m_kg * p.Iyy_kgm2, B = -(a * p.Iyy_kgm2 + d * p.m_kg), C = a * d - b * b;
  const Real disc = std::sqrt(std::max(B * B - Real(4) * A * C, Real(0)));
  m.fore_aft_low_Hz = std::sqrt((-B - disc) / (Real(2) * A)) / kTwoPi;
  m.fore_aft_high_Hz = std::sqrt((-B + disc) / (Real(2) * A)) / kTwoPi;
  return m;
}

RingStructure RingStructureOf(const Model& m, const RingStructure& given) noexcept {
  const mf::Params* p = ParamsOf<mf::Params>(m);
  if (p == nullptr) return given;
  RingStructure s;
  s.belt_mass_kg = p->BELT_MASS;
  s.belt_Ixx_kgm2 = p->BELT_IXX;
  s.belt_Iyy_kgm2 = p->BELT_IYY;
  s.freq_long_Hz = p->FREQ_LONG;
  s.freq_lat_Hz = p->FREQ_LAT;
  s.freq_yaw_Hz = p->FREQ_YAW;
  s.freq_windup_Hz = p->FREQ_WINDUP;
  s.damp_long = p->DAMP_LONG;
  s.damp_lat = p->DAMP_LAT;
  s.damp_yaw = p->DAMP_YAW;
  s.damp_windup = p->DAMP_WINDUP;
  s.damp_residual_s = p->DAMP_RESIDUAL;
  s.damp_vlow_s = p->DAMP_VLOW;
  s.long_stiffness_Npm = p->LONGITUDINAL_STIFFNESS;
  s.lat_stiffness_Npm = p->LATERAL_STIFFNESS;
  s.yaw_stiffness_Nmprad = p->YAW_STIFFNESS;
  return s;
}

bool ModelCarriesRingStructure(const Model& m) noexcept { return ParamsOf<mf::Params>(m) != nullptr; }

bool ModelAsksForRing(const Model& m) noexcept {
  const mf::Params* p = ParamsOf<mf::Params>(m);
  return p != nullptr && mf::RigidRingSelected(*p);
}

namespace detail {

// Bounds the damper's force F_low so that |F_law + F_low| <= max(|F_law|, limit_N); true when it
// was bounded.
bool FrictionBounded(Real F_law_N, Real limit_N, Real& F_low_N) noexcept {
  const Real L = std::max(std::abs(F_law_N), limit_N);
  const Real sum = F_law_N + F_low_N;
  if (!(std::abs(sum) > L)) return false;
  F_low_N = std::clamp(sum, -L, L) - F_law_N;
  return true;
}

// The patch's coupling to the belt for the integration's Jacobian, at the step's start.
struct Coupling {
  Real r_m = 0, c_rx = 0, c_ry = 0, lam_x = 0, lam_y = 0, kd_x = 0, kd_y = 0, vsx_b = 0, vsy_b = 0, Fz_N = 0;
  Real kd_psi = 0;          // the patch's low-speed yaw damping w DAMP_VLOW c_rpsi, N m s/rad
  Real yaw_rate_radps = 0;  // the rim's yaw rate about z_W, rad/s
  Vec3 a_W = Vec3::Zero();
  Real Re_m = 0;  // the patch's effective rolling radius, m
};

// The ring's equations of motion over one step (linearly implicit trapezoidal) with the patch
// wrench of out.patch held: out.next from st. Out of line: its matrices are not on the stack
// while the law runs (RingStep calls the law first).
#if defined(__GNUC__)
__attribute__((noinline))
#endif
void Integrate(const RingPrepared& p, const RingState& st, const Coupling& k, Real dt, RingResult& out,
               bool spin, Real (&spin_dq)[5]) noexcept {
  const Real u_lim = out.next.u_m, v_lim = out.next.v_m;
  const Real r_m = k.r_m, c_rx = k.c_rx, c_ry = k.c_ry, lam_x = k.lam_x, lam_y = k.lam_y;
  const Real kd_x = k.kd_x, kd_y = k.kd_y, vsx_b = k.vsx_b, vsy_b = k.vsy_b, Fz_N = k.Fz_N;
  const Vec3& a_W = k.a_W;
  const ForceOutput& f = out.patch;
  // The patch wrench about the belt centre, W: a x F + M.
  const Vec3 F_W(f.Fx_N, f.Fy_N, Fz_N);
  const Vec3 M_W = a_W.cross(F_W) + Vec3(f.Mx_Nm, f.My_Nm, f.Mz_Nm);

  // In plane, q = [x, vx, theta, wtheta, u]: m x'' = -c x - k x' + F_x; I theta'' = -c theta -
  // k theta' + M_y; u' = -V_sx,b - lambda u. The linear part's Jacobian: F_x ~ c_rx u - kd V_sx,b,
  // M_y ~ -r F_x, V_sx,b = ... + vx - r wtheta.
  {
    const Real mi = Real(1) / p.m_kg, Ii = Real(1) / p.Iyy_kgm2;
    const Real fq[5] = {st.vx_mps, (-p.c_bx * st.x_m - p.k_bx * st.vx_mps + f.Fx_N) * mi, st.wtheta_radps,
                        (-p.c_btheta * st.theta_rad - p.k_btheta * st.wtheta_radps + M_W.y()) * Ii,
                        out.in_contact ? -vsx_b - lam_x * st.u_m : -st.u_m / dt};
    const Real J[5][5] = {
        {0, 1, 0, 0, 0},
        {-p.c_bx * mi, (-p.k_bx - kd_x) * mi, 0, kd_x * r_m * mi, c_rx * mi},
        {0, 0, 0, 1, 0},
        {0, r_m * kd_x * Ii, -p.c_btheta * Ii, (-p.k_btheta - kd_x * r_m * r_m) * Ii, -r_m * c_rx * Ii},
        {0, out.in_contact ? Real(-1) : Real(0), 0, out.in_contact ? r_m : Real(0),
         out.in_contact ? -lam_x : Real(0)}};
    Real dq[5];
    TrapezoidStep(J, fq, dt, dq);
    out.next.x_m = st.x_m + dq[0];
    out.next.vx_mps = st.vx_mps + dq[1];
    out.next.theta_rad = st.theta_rad + dq[2];
    out.next.wtheta_radps = st.wtheta_radps + dq[3];
    out.next.u_m = out.in_contact ? Clamp(st.u_m + dq[4], u_lim) : Real(0);
    out.limited = out.in_contact && std::abs(st.u_m + dq[4]) > u_lim;
    if (spin) {
      // d(next)/d(omega): omega enters at the step's start as -1 on wtheta (the belt keeps its
      // absolute spin) and through V_sx,b = ... - R_e omega (g, the patch's rows), so
      // d(next)/d(omega) = (I - dt/2 J)^-1 (-(I + dt/2 J) e_wtheta + dt g).
      const Real Re = k.Re_m, on = out.in_contact ? Real(1) : Real(0);
      const Real g[5] = {0, on * kd_x * Re * mi, 0, -on * r_m * kd_x * Re * Ii, on * Re};
      for (std::size_t i = 0; i < 5; ++i) spin_dq[i] = -Real(0.5) * dt * J[i][3] + dt * g[i];
      spin_dq[3] -= Real(1);
      TrapezoidSolve(J, dt, spin_dq);
    }
  }
  // Vertical, q = [z, vz]: m z'' = -c z - k z' + F_z, dF_z/dz = -c_rz, dF_z/dz' = -k_rz.
  {
    const Real mi = Real(1) / p.m_kg;
    const Real crz = out.in_contact ? p.c_rz : Real(0), krz = out.in_contact ? p.k_rz_Nspm : Real(0);
    const Real fq[2] = {st.vz_mps, (-p.c_bz * st.z_m - p.k_bz * st.vz_mps + Fz_N) * mi};
    Real dq[2];
    OscillatorStep((p.c_bz + crz) * mi, (p.k_bz + krz) * mi, fq, dt, dq);
    out.next.z_m = st.z_m + dq[0];
    out.next.vz_mps = st.vz_mps + dq[1];
  }
  // Out of plane, q = [y, vy, phi, wphi, v]: F_y ~ -c_ry v - kd V_sy,b, M_x ~ r F_y;
  // v' = V_sy,b - lambda v with V_sy,b = ... + vy + r wphi.
  {
    const Real mi = Real(1) / p.m_kg, Ii = Real(1) / p.Ixx_kgm2;
    const Real fq[5] = {st.vy_mps, (-p.c_by * st.y_m - p.k_by * st.vy_mps + f.Fy_N) * mi, st.wphi_radps,
                        (-p.c_bphi * st.phi_rad - p.k_bphi * st.wphi_radps + M_W.x()) * Ii,
                        out.in_contact ? vsy_b - lam_y * st.v_m : -st.v_m / dt};
    const Real on = out.in_contact ? Real(1) : Real(0);
    const Real J[5][5] = {
        {0, 1, 0, 0, 0},
        {-p.c_by * mi, (-p.k_by - kd_y) * mi, 0, -kd_y * r_m * mi, -c_ry * mi},
        {0, 0, 0, 1, 0},
        {0, -r_m * kd_y * Ii, -p.c_bphi * Ii, (-p.k_bphi - kd_y * r_m * r_m) * Ii, -r_m * c_ry * Ii},
        {0, on, 0, on * r_m, -on * lam_y}};
    Real dq[5];
    TrapezoidStep(J, fq, dt, dq);
    out.next.y_m = st.y_m + dq[0];
    out.next.vy_mps = st.vy_mps + dq[1];
    out.next.phi_rad = st.phi_rad + dq[2];
    out.next.wphi_radps = st.wphi_radps + dq[3];
    out.next.v_m = out.in_contact ? Clamp(st.v_m + dq[4], v_lim) : Real(0);
    out.limited = out.limited || (out.in_contact && std::abs(st.v_m + dq[4]) > v_lim);
  }
  // Yaw, q = [psi, wpsi]: driven by the patch's yaw moment M_p = M_z - kd_psi (r + wpsi) (the
  // law's, explicit; the low-speed damping on the belt's yaw rate over the road, implicit) and the
  // lever's moment of the patch force. The patch is massless: its residual yaw spring and damper
  // pass M_p to the belt whole, c_rpsi beta + k_rpsi beta' = M_p, so that beta is the residual
  // deflection (c_rpsi beta = M_z at rest: the series yaw stiffness is YAW_STIFFNESS). beta by
  // implicit Euler with M_p held: L-stable, beta = M_p / c_rpsi for k_rpsi = 0. Neither angle turns
  // the patch's slip (the law's fit holds the carcass' yaw compliance already: M_z counted once).
  {
    const Real Ii = Real(1) / p.Ixx_kgm2;
    const Real Mp0 = f.Mz_Nm - k.kd_psi * (k.yaw_rate_radps + st.wpsi_radps);
    const Real fq[2] = {st.wpsi_radps, (-p.c_bpsi * st.psi_rad - p.k_bpsi * st.wpsi_radps + M_W.z() -
                                        k.kd_psi * (k.yaw_rate_radps + st.wpsi_radps)) * Ii};
    Real dq[2];
    OscillatorStep(p.c_bpsi * Ii, (p.k_bpsi + k.kd_psi) * Ii, fq, dt, dq);
    out.next.psi_rad = st.psi_rad + dq[0];
    out.next.wpsi_radps = st.wpsi_radps + dq[1];
    if (out.in_contact) {
      const Real k_rpsi = ResidualYawDamper(p);
      out.next.beta_rad = (k_rpsi * st.beta_rad + dt * Mp0) / (k_rpsi + dt * p.c_rpsi);
    }
  }
  if (!out.in_contact) out.next.u_m = out.next.v_m = out.next.beta_rad = 0;

}

void RingStep(const RingPrepared& p, const Model& m, const RingSettings& s, const RingRim& rim,
              const RingState& st_rim, Outputs outputs, RingResult& out) noexcept {
  out = RingResult{};
  // The belt's absolute velocity is kept across the rim's velocity change since the last step:
  // its rates relative to the rim at this step's rim velocity (docs/comfort.md "The rim's motion").
  RingState st = st_rim;
  st.vx_mps -= rim.dv_W_mps.x();
  st.vy_mps -= rim.dv_W_mps.y();
  st.vz_mps -= rim.dv_W_mps.z();
  st.wtheta_radps -= rim.domega_radps;
  // The belt's offset from the rim centre and the lever from the belt centre to the contact
  // point P (on the road, the same point for rim and belt).
  const Vec3 d_W(st.x_m, st.y_m, st.z_m);
  const Vec3 a_W = rim.lever_W_m - d_W;
  const Real r_m = -a_W.z();  // the belt's loaded radius, m (> 0)

  // The residual vertical spring: the law's at s_z times the belt's penetration (tangent c_rz at
  // the rated load), plus DAMP_RESIDUAL c_rz times its rate.
  const Real rho_b_m = rim.rho_m - st.z_m;
  const Real rho_b_dot_mps = rim.rho_dot_mps - st.vz_mps;
  Real Fz_N = 0;
  if (rho_b_m > 0) {
    static constexpr SlipInput none{};
    const Real spring_N = VerticalForce(m, p.s_z * rho_b_m, Real(0), none);
    Real damp_N = p.k_rz_Nspm * rho_b_dot_mps;
    if (s.continuous_touchdown) damp_N = Clamp(damp_N, spring_N);
    Fz_N = std::max(spring_N + damp_N, Real(0));
    if (Fz_N > s.Fz_max_N) {
      Fz_N = s.Fz_max_N;
      out.clamped = true;
    }
  }
  out.in_contact = Fz_N > 0;

  // The patch: slip velocities of the belt's contact point (the ring's rates move it), the
  // patch's first-order states u, v, the law on their slips.
  Real c_rx = 0, c_ry = 0, lam_x = 0, lam_y = 0, kd_x = 0, kd_y = 0;
  Real vsx_b = 0, vsy_b = 0, k_psi = 0;
  Vec3 F_low_W_N = Vec3::Zero();  // the rim's low-speed damper, rim to road at P, N
  Real kr_x = 0;                  // its fore-aft coefficient, N s/m
  const Real w = out.in_contact ? LowSpeedWeight(rim.vx_mps, s.v_low_mps) : Real(0);
  out.low_speed_weight = w;
  if (out.in_contact) {
    const RuntimeProperties x = ZeroSlipPropertiesInRuntime(
        m, ZeroSlipPoint{Fz_N, rim.gamma_rad, rim.vx_mps, rim.omega_radps, rim.p_pa, rim.mu_road});
    out.Re_m = x.Re_m > 0 ? x.Re_m : r_m;
    const Real Kx_N = std::abs(x.Kxk_N), Ky_N = std::abs(x.Kya_Nprad);
    const Real sx_m = std::max(Kx_N / ResidualAt(Kx_N, x.sigma_x_m, p.inv_side_x, p.c_rx), kNoLagSigma_m);
    const Real sy_m = std::max(Ky_N / ResidualAt(Ky_N, x.sigma_y_m, p.inv_side_y, p.c_ry), kNoLagSigma_m);
    const Real abs_vx = std::abs(rim.vx_mps);
    vsx_b = rim.vx_mps - out.Re_m * rim.omega_radps + st.vx_mps - r_m * st.wtheta_radps;
    vsy_b = rim.vy_mps + st.vy_mps + r_m * st.wphi_radps;
    lam_x = abs_vx / sx_m;
    lam_y = abs_vx / sy_m;
    c_rx = Kx_N / sx_m;
    c_ry = Ky_N / sy_m;
    kd_x = w * p.kv_low_x_Nspm;
    kd_y = w * p.kv_low_y_Nspm;
    k_psi = w * LowSpeedYawDamper(p);
    const Real den = std::max(abs_vx, s.v_eps_mps);
    const Real kappa_kin = -vsx_b / den;
    const Real tan_alpha_kin = vsy_b / den;
    // The low-speed damping force -w k V_s through the slips with the zero-slip stiffnesses (as
    // the relaxation step does; Kya < 0 for a normal tyre).
    const Real dkappa = Kx_N > 0 ? -kd_x * vsx_b / Kx_N : Real(0);
    const Real dalpha = Ky_N > 0 ? kd_y * vsy_b / Ky_N : Real(0);
    // The relaxation runtime's low-speed damper (tire.cpp), in parallel with the whole tyre from
    // the rim to the road, on the rim's slip velocity: the carried mass F_z/g rides on the tyre's
    // total stiffness K/sigma (docs/comfort.md "Low speed"). On the rim directly, not through the
    // belt: fed back through the belt's inertia it would excite the wind-up mode. Only below
    // V_low (w > 0): the rolling step pays nothing for it.
    if (w > 0 && s.gravity_mps2 > 0) {
      const Real mass_kg = Fz_N / s.gravity_mps2;
      kr_x = w * LowSpeedDamping(s.lowspeed_damping_Nspm, s.lowspeed_zeta, mass_kg, Kx_N,
                                 std::max(x.sigma_x_m, kNoLagSigma_m));
      const Real kr_y = w * LowSpeedDamping(s.lowspeed_damping_Nspm, s.lowspeed_zeta, mass_kg, Ky_N,
                                            std::max(x.sigma_y_m, kNoLagSigma_m));
      F_low_W_N = Vec3(-kr_x * (rim.vx_mps - out.Re_m * rim.omega_radps), -kr_y * rim.vy_mps, 0);
    }
    const Real kappa_t = st.u_m / sx_m + dkappa;
    const Real tan_alpha_t = st.v_m / sy_m + dalpha;  // the patch's slip angle as its tangent
    // The law's input (law.h), formed and checked as the relaxation step's. The patch's yaw rate
    // over the road turns it: the rim's and the belt's relative to the rim (zero at steady state,
    // so the steady state is the law's at the rim's slips). beta's own rate is left out: it
    // follows the law's M_z, which this input gives (no algebraic loop).
    LawPoint at{Fz_N, rim.gamma_rad, 0, 1, rim.vx_mps, rim.omega_radps, rim.p_pa, rim.mu_road, rho_b_dot_mps};
    rmath::inl::SinCos(rim.gamma_rad, at.sin_gamma, at.cos_gamma);
    LawInput in = FormLawInput(at, w, kappa_kin, tan_alpha_kin, -(rim.yaw_rate_radps + st.wpsi_radps) / den,
                               kappa_t, tan_alpha_t);
    if (!FormedInputWithin(in)) {
      Health h;
      ClampFormedInput(in, h);
      out.clamped = out.clamped || h.Has(Health::kInputClamped) || h.Has(Health::kNonFiniteInput);
    }
    out.slips = in;
    out.patch = EvaluateInRuntime(m, in, outputs);
    out.patch.Fz_N = Fz_N;
    // The road's friction bounds it: with the law's force the sum stays within mu_road F_z (or
    // the law's own force, where that is larger), as the relaxation's damping saturates through
    // the law's slip. Where the bound holds it, the force no longer follows omega.
    if (w > 0) {
      if (FrictionBounded(out.patch.Fx_N, rim.mu_road * Fz_N, F_low_W_N.x())) kr_x = 0;
      FrictionBounded(out.patch.Fy_N, rim.mu_road * Fz_N, F_low_W_N.y());
    }

    // The wind-up limits of the relaxation step on the patch deflections (after the step).
    out.next = st;
    const Real kappa_sat = std::max(x.kappa_sat, kMinSatSlip);
    const Real tan_sat = rmath::inl::Tan(std::clamp(x.alpha_sat_rad, kMinSatSlip, kMaxSatAngle_rad));
    // Stored for after the solve: the limits use this step's slip velocities.
    out.next.u_m = DeflectionLimit(sx_m, kappa_sat, vsx_b, rim.vx_mps, s.v_low_mps);
    out.next.v_m = DeflectionLimit(sy_m, tan_sat, vsy_b, rim.vx_mps, s.v_low_mps);
  }
  Coupling k;
  k.r_m = r_m;
  k.c_rx = c_rx;
  k.c_ry = c_ry;
  k.lam_x = lam_x;
  k.lam_y = lam_y;
  k.kd_x = kd_x;
  k.kd_y = kd_y;
  k.vsx_b = vsx_b;
  k.vsy_b = vsy_b;
  k.Fz_N = Fz_N;
  k.a_W = a_W;
  k.kd_psi = k_psi;
  k.yaw_rate_radps = rim.yaw_rate_radps;
  k.Re_m = out.Re_m;
  Real spin_dq[5] = {0, 0, 0, 0, 0};
  Integrate(p, st, k, s.dt_s, out, s.spin_linearisation, spin_dq);
  // The sidewalls' wrench on the rim at the step's end: the springs and dampers pull the rim
  // towards the belt; the belt's translational force acts at the belt centre, d from the rim's.
  const RingState& n = out.next;
  const Vec3 F_side(p.c_bx * n.x_m + p.k_bx * n.vx_mps, p.c_by * n.y_m + p.k_by * n.vy_mps,
                    p.c_bz * n.z_m + p.k_bz * n.vz_mps);
  const Vec3 M_side(p.c_bphi * n.phi_rad + p.k_bphi * n.wphi_radps,
                    p.c_btheta * n.theta_rad + p.k_btheta * n.wtheta_radps,
                    p.c_bpsi * n.psi_rad + p.k_bpsi * n.wpsi_radps);
  const Vec3 d_next(n.x_m, n.y_m, n.z_m);
  // The low-speed damper's force acts at P, rim.lever_W_m from the rim centre; the road feels it
  // too (the contact wrench's).
  out.F_rim_W_N = F_side;
  out.M_rim_W_Nm = M_side + d_next.cross(F_side);
  if (w > 0) {  // only below V_low: rolling, the step pays nothing for it
    out.F_rim_W_N += F_low_W_N;
    out.M_rim_W_Nm += rim.lever_W_m.cross(F_low_W_N);
    out.patch.Fx_N += F_low_W_N.x();
    out.patch.Fy_N += F_low_W_N.y();
  }
  if (s.spin_linearisation) {
    // Only the in-plane states move with omega: x (the offset's lever and the fore-aft force) and
    // theta (the wind-up sidewall).
    const Vec3 dd(spin_dq[0], 0, 0), dF(p.c_bx * spin_dq[0] + p.k_bx * spin_dq[1], 0, 0);
    out.dM_rim_domega_W = Vec3(0, p.c_btheta * spin_dq[2] + p.k_btheta * spin_dq[3], 0) + dd.cross(F_side) +
                          d_next.cross(dF);
    if (kr_x > 0) out.dM_rim_domega_W += rim.lever_W_m.cross(Vec3(kr_x * out.Re_m, 0, 0));
  }
}

}  // namespace detail
}  // namespace rtire
