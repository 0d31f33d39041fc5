#include "vehicle/drive.h"

#include <algorithm>
#include <cstdarg>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "rtire/port/clock.h"
#include "rtire/port/rt.h"
#include "rtire/rmath.h"
#include "vehicle/quarter_car.h"
#include "vehicle/single_track.h"
#include "vehicle/two_track.h"
#include "vehicle/tyre_step.h"

namespace rtire::vehicle {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.80665;

// printf into a string; the format attribute makes the compiler check every call's arguments.
__attribute__((format(printf, 1, 2))) std::string Fmt(const char* f, ...) {
  char b[320];
  va_list args;
  va_start(args, f);
  std::vsnprintf(b, sizeof b, f, args);
  va_end(args);
  return b;
}

template <typename S>
std::string Bytes(const S& s) {
  static_assert(std::is_trivially_copyable_v<S>, "state bytes of a trivially copyable value");
  std::string b(sizeof(S), '\0');
  std::memcpy(b.data(), &s, sizeof(S));
  return b;
}

/// The pose of a planar car's state (single track, two track: the same field names).
template <class State>
Pose PlanarPose(const State& s) noexcept {
  Pose p;
  p.x_m = s.x_m;
  p.y_m = s.y_m;
  p.yaw_rad = s.yaw_rad;
  p.vx_mps = s.vx_mps;
  p.vy_mps = s.vy_mps;
  p.yaw_rate_radps = s.yaw_rate_radps;
  return p;
}

class SingleTrackSim final : public Sim {
 public:
  Status Configure(const VehicleParams& p, const CornerTyres& t, const SingleTrackConfig& c, Dt dt) {
    return m_.Configure(p, t, c, dt);
  }
  const VehicleOutput& Step(const DriverInput& in) noexcept override {
    return m_.Step(SingleTrackInput{in.steer_rad, in.ax_mps2});
  }
  Pose pose() const noexcept override { return PlanarPose(m_.state()); }
  double time_s() const noexcept override { return m_.time_s(); }
  std::string StateBytes() const override { return Bytes(m_.state()); }

 private:
  SingleTrack m_;
};

class TwoTrackSim final : public Sim {
 public:
  Status Configure(const VehicleParams& p, const CornerTyres& t, const TwoTrackConfig& c, Dt dt) {
    return m_.Configure(p, t, c, dt);
  }
  const VehicleOutput& Step(const DriverInput& in) noexcept override {
    return m_.Step(TwoTrackInput{in.steer_rad, in.drive_torque_Nm, in.brake_front_Nm, in.brake_rear_Nm});
  }
  Pose pose() const noexcept override { return PlanarPose(m_.state()); }
  double time_s() const noexcept override { return m_.time_s(); }
  std::string StateBytes() const override { return Bytes(m_.state()); }
  const TwoTrack& model() const { return m_; }

 private:
  TwoTrack m_;
};

class QuarterCarSim final : public Sim {
 public:
  Status Configure(const VehicleParams& p, const Model& tyre, Dt dt, double speed_mps) {
    speed_mps_ = speed_mps;
    return m_.Configure(p, tyre, dt);
  }
  const VehicleOutput& Step(const DriverInput& in) noexcept override { return m_.Step(in.road_z_m, in.road_vz_mps); }
  Pose pose() const noexcept override {
    Pose p;
    p.x_m = speed_mps_ * m_.time_s();
    p.vx_mps = speed_mps_;
    p.z_m = m_.state().zs_m;
    p.z_upright_m = m_.state().zu_m;
    return p;
  }
  double time_s() const noexcept override { return m_.time_s(); }
  std::string StateBytes() const override { return Bytes(m_.state()); }
  const QuarterCar& model() const { return m_; }

 private:
  QuarterCar m_;
  double speed_mps_ = 0;
};

// Speed holding for the two-track car in the steering manoeuvres: drive torque from a
// proportional speed controller (1/s gain) plus the drag and rolling-resistance feed-forward.
struct Cruise {
  bool on = false;
  double V = 0, m = 0, R = 0.3, ff_N = 0, q_per_v2 = 0;
  DriverInput operator()(DriverInput in, const Pose& pose) const {
    if (on) in.drive_torque_Nm = R * (m * 2.0 * (V - pose.vx_mps) + ff_N + q_per_v2 * pose.vx_mps * std::fabs(pose.vx_mps));
    return in;
  }
};

// ---- the loop --------------------------------------------------------------------------------

double Percentile(std::vector<std::int64_t> v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return static_cast<double>(v[k]);
}

// Runs `sim` for `duration_s`; `driver(t, pose, last_output)` gives each step's input.
template <typename Driver>
void Loop(Sim& sim, double duration_s, double dt_s, bool realtime, Driver&& driver, DriveResult& out) {
  const auto n = static_cast<std::size_t>(std::llround(duration_s / dt_s));
  out.rows.clear();
  out.rows.reserve(n + 1);
  std::vector<std::int64_t> compute_ns;
  compute_ns.reserve(n + 1);
  const auto dt_ns = static_cast<std::int64_t>(std::llround(dt_s * 1e9));
  std::int64_t deadline_ns = 0;
  if (realtime) {
    const port::RtResult lock = port::LockAllMemory();
    const port::RtResult fifo = port::SetThisThreadFifo(80);
    out.timing.rt_setup = std::string("mlockall ") + (lock.ok() ? "ok" : "refused (errno " + std::to_string(lock.error) + ")") +
                          ", SCHED_FIFO 80 " + (fifo.ok() ? "ok" : "refused (errno " + std::to_string(fifo.error) + ")");
    deadline_ns = port::MonotonicNs() + dt_ns;
  }
  VehicleOutput last{};
  for (std::size_t i = 0; i <= n; ++i) {
    Row row;
    row.t_s = sim.time_s();
    row.pose = sim.pose();
    row.in = driver(row.t_s, row.pose, last);
    const std::int64_t t0 = port::MonotonicNs();
    last = sim.Step(row.in);
    const std::int64_t t1 = port::MonotonicNs();
    compute_ns.push_back(t1 - t0);
    row.out = last;
    out.rows.push_back(row);
    if (out.record_states) out.states.push_back(sim.StateBytes());
    if (realtime) {
      if (t1 > deadline_ns) ++out.timing.overruns;
      port::SleepUntilNs(deadline_ns);
      deadline_ns += dt_ns;
    }
  }
  out.timing.p50_us = Percentile(compute_ns, 0.5) * 1e-3;
  out.timing.p999_us = Percentile(compute_ns, 0.999) * 1e-3;
  out.timing.max_us = Percentile(compute_ns, 1.0) * 1e-3;
}

// ---- shared checks ---------------------------------------------------------------------------

bool RowFinite(const Row& r) {
  const double* p = &r.pose.x_m;
  for (std::size_t k = 0; k < sizeof(Pose) / sizeof(double); ++k)
    if (!std::isfinite(p[k])) return false;
  if (!std::isfinite(r.out.ax_mps2) || !std::isfinite(r.out.ay_mps2)) return false;
  for (const WheelSample& w : r.out.wheel) {
    const double* q = &w.fz_N;
    for (std::size_t k = 0; k < sizeof(WheelSample) / sizeof(double); ++k)
      if (!std::isfinite(q[k])) return false;
  }
  return true;
}

void CommonChecks(DriveResult& res) {
  std::size_t bad = 0, rejected = 0;
  for (const Row& r : res.rows) {
    bad += RowFinite(r) ? 0u : 1u;
    rejected += r.out.health.Has(Health::kNonFiniteInput) || r.out.health.Has(Health::kUnstable) ? 1u : 0u;
  }
  res.checks.push_back({"finite", bad == 0, std::to_string(bad) + " of " + std::to_string(res.rows.size()) +
                                                " steps with a non-finite output (limit 0)"});
  res.checks.push_back({"no rejected tyre step", rejected == 0,
                        std::to_string(rejected) + " steps with kNonFiniteInput or kUnstable (limit 0)"});
}

const Row& RowAt(const DriveResult& res, double t_s) {
  for (const Row& r : res.rows)
    if (r.t_s >= t_s - 1e-9) return r;
  return res.rows.back();
}

// The linear single-track's understeer gradient K (s^2/m) from the tyres' cornering stiffness
// at the static load (two tyres per axle at half the axle load), and r/delta = V/(L + K V^2).
struct LinearRef {
  double Cf_Nprad, Cr_Nprad, K_s2pm;
  double gain(double V, double L) const { return V / (L + K_s2pm * V * V); }
};
LinearRef Linearise(const VehicleParams& p, const Model& front, const Model& rear, double V) {
  const double L = p.wheelbase_m, a = p.cg_to_front_m, b = p.cg_to_rear_m();
  const double Fzf = 0.5 * p.mass_kg * kG * b / L, Fzr = 0.5 * p.mass_kg * kG * a / L;
  const double Cf = 2 * std::fabs(ZeroSlipProperties(front, Fzf, 0, V, V / Geometry(front).R0_m, 0, 1).Kya_Nprad);
  const double Cr = 2 * std::fabs(ZeroSlipProperties(rear, Fzr, 0, V, V / Geometry(rear).R0_m, 0, 1).Kya_Nprad);
  return LinearRef{Cf, Cr, p.mass_kg / L * (b / Cf - a / Cr)};
}

// ---- manoeuvres ------------------------------------------------------------------------------

struct Defaults {
  double speed_mps, steer_rad, step_time_s, duration_s;
};
double Or(double v, double fallback) { return v < 0 ? fallback : v; }

void StepSteer(Sim& sim, const VehicleParams& p, const Model& f, const Model& r, const DriveOptions& o,
               const Defaults& d, DriveResult& res, const Cruise& cruise) {
  const double V = Or(o.speed_mps, d.speed_mps), delta = Or(o.steer_rad, d.steer_rad);
  const double t_step = Or(o.step_time_s, d.step_time_s), T = Or(o.duration_s, d.duration_s);
  res.title = Fmt("step steer: %.4g rad road-wheel steer at t = %.3g s", delta, t_step) + Fmt(", V = %.4g m/s", V);
  Loop(sim, T, o.dt_s, o.realtime,
       [&](double t, const Pose& pose, const VehicleOutput&) {
         DriverInput in;
         in.steer_rad = t >= t_step - 1e-9 ? delta : 0.0;
         return cruise(in, pose);
       },
       res);
  CommonChecks(res);
  const double r0 = RowAt(res, t_step).pose.yaw_rate_radps;
  const Row& end = res.rows.back();
  const double r_end = end.pose.yaw_rate_radps, dr = r_end - r0;
  const double r_1s = RowAt(res, end.t_s - 1.0).pose.yaw_rate_radps;
  double r_peak = r0, t90 = -1;
  for (const Row& row : res.rows) {
    if (row.t_s < t_step) continue;
    if (std::fabs(row.pose.yaw_rate_radps - r0) > std::fabs(r_peak - r0)) r_peak = row.pose.yaw_rate_radps;
    if (t90 < 0 && std::fabs(row.pose.yaw_rate_radps - r0) >= 0.9 * std::fabs(dr)) t90 = row.t_s - t_step;
  }
  const LinearRef lin = Linearise(p, f, r, V);
  const double gain = dr / delta, gain_lin = lin.gain(V, p.wheelbase_m);
  const double settle = std::fabs(r_end - r_1s) / std::fmax(std::fabs(dr), 1e-12);
  res.checks.push_back({"settled", settle < 0.005,
                        Fmt("|r(T) - r(T - 1 s)| = %.3g %% of the yaw-rate change (limit 0.5 %%)", 100 * settle)});
  res.checks.push_back({"yaw-rate sign", delta * dr > 0, Fmt("delta %.4g rad gives dr %.4g rad/s (same sign)", delta, dr)});
  // The two-track car adds lateral load transfer (load-sensitive tyres), Ackermann and aligning
  // moments to the linear single-track: a wider band.
  const double gain_err = gain / gain_lin - 1, gain_tol = cruise.on ? 0.10 : 0.03;
  res.checks.push_back(
      {"steady yaw-rate gain", std::fabs(gain_err) < gain_tol,
       Fmt("r/delta %.4f 1/s vs the linear single-track V/(L + K V^2) = %.4f 1/s with the tyres' cornering stiffness "
           "at the static load (K = %.4g s^2/m): ",
           gain, gain_lin, lin.K_s2pm) +
           Fmt("%+.2f %%", 100 * gain_err) + Fmt(" (limit %.0f %%)", 100 * gain_tol)});
  const double ay_err = std::fabs(end.out.ay_mps2 - end.pose.vx_mps * r_end) / std::fmax(std::fabs(end.out.ay_mps2), 1e-12);
  res.checks.push_back({"steady a_y = V r", ay_err < 0.005,
                        Fmt("a_y %.4f m/s^2 vs V r %.4f m/s^2 (limit 0.5 %%)", end.out.ay_mps2, end.pose.vx_mps * r_end)});
  res.notes.push_back(Fmt("yaw rate before the step %.3g rad/s, at the end %.5f rad/s, peak %.5f rad/s", r0, r_end, r_peak) +
                      Fmt(" (overshoot %.2f %%)", 100 * (std::fabs(r_peak - r0) / std::fabs(dr) - 1)));
  res.notes.push_back(Fmt("90 %% yaw-rate rise time %.3f s; steady a_y %.3f m/s^2", t90, end.out.ay_mps2));
  res.notes.push_back(Fmt("linear reference: C_f %.0f N/rad, C_r %.0f N/rad per axle", lin.Cf_Nprad, lin.Cr_Nprad));
}

void RampSteer(Sim& sim, const VehicleParams& p, const Model& f, const Model& r, const DriveOptions& o,
               const Defaults& d, DriveResult& res, const Cruise& cruise) {
  const double V = Or(o.speed_mps, d.speed_mps), delta_max = Or(o.steer_rad, d.steer_rad);
  const double t0 = Or(o.step_time_s, d.step_time_s), T = Or(o.duration_s, d.duration_s);
  const double rate = delta_max / (T - t0);
  res.title = Fmt("ramp steer at constant speed V = %.4g m/s: 0 to %.4g rad road-wheel steer", V, delta_max) +
              Fmt(" from t = %.3g s to %.3g s", t0, T);
  Loop(sim, T, o.dt_s, o.realtime,
       [&](double t, const Pose& pose, const VehicleOutput&) {
         DriverInput in;
         in.steer_rad = t > t0 ? rate * (t - t0) : 0.0;
         return cruise(in, pose);
       },
       res);
  CommonChecks(res);
  // Understeer gradient: slope of delta - L r / V against a_y (least squares) for a_y in [0.5, 2] m/s^2.
  const double L = p.wheelbase_m;
  const double r_ref = RowAt(res, t0).pose.yaw_rate_radps;
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0, ay_max = 0;
  for (const Row& row : res.rows) {
    const double ay = row.out.ay_mps2;
    ay_max = std::fmax(ay_max, std::fabs(ay));
    if (row.t_s <= t0 || std::fabs(ay) < 0.5 || std::fabs(ay) > 2.0) continue;
    const double y = row.in.steer_rad - L * (row.pose.yaw_rate_radps - r_ref) / row.pose.vx_mps;
    sx += ay, sy += y, sxx += ay * ay, sxy += ay * y, n += 1;
  }
  const double K_sim = n > 2 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) : std::nan("");
  const LinearRef lin = Linearise(p, f, r, V);
  const double err = K_sim / lin.K_s2pm - 1;
  const std::string figure = Fmt("K = %.4g s^2/m (%.3f deg/g) from a_y 0.5-2 m/s^2", K_sim, K_sim * kG * 180 / kPi) +
                             Fmt(" vs the linear single-track %.4g s^2/m: %+.1f %%", lin.K_s2pm, 100 * err);
  if (cruise.on) {
    // The two-track car adds the understeer of lateral load transfer on load-sensitive tyres and
    // of the aligning moments, which the linear single-track reference does not have.
    res.checks.push_back({"understeer gradient", std::isfinite(K_sim) && K_sim > 0 && (lin.K_s2pm <= 0 || K_sim >= 0.9 * lin.K_s2pm),
                          figure + " (two-track: finite, > 0 and at least 90 % of the linear value)"});
  } else {
    res.checks.push_back({"understeer gradient", std::isfinite(K_sim) && std::fabs(err) < 0.10, figure + " (limit 10 %)"});
  }
  res.notes.push_back(Fmt("largest |a_y| %.3f m/s^2 (%.3f g)", ay_max, ay_max / kG));
}

void SineDwell(Sim& sim, const DriveOptions& o, const Defaults& d, DriveResult& res, const Cruise& cruise) {
  const double V = Or(o.speed_mps, d.speed_mps), A = Or(o.steer_rad, d.steer_rad);
  const double t0 = Or(o.step_time_s, d.step_time_s), T = Or(o.duration_s, d.duration_s);
  const double f_Hz = 0.7, period = 1 / f_Hz, dwell = 0.5;
  const double t_complete = t0 + period + dwell;
  res.title = Fmt("sine with dwell (FMVSS 126): 0.7 Hz, amplitude %.4g rad road-wheel steer, 0.5 s dwell, V = %.4g m/s", A, V);
  Loop(sim, T, o.dt_s, o.realtime,
       [&](double t, const Pose& pose, const VehicleOutput&) {
         DriverInput in;
         const double tau = t - t0;
         if (tau <= 0 || t >= t_complete) {
           in.steer_rad = 0;
         } else if (tau < 0.75 * period) {
           in.steer_rad = A * rmath::Sin(2 * kPi * f_Hz * tau);
         } else if (tau < 0.75 * period + dwell) {
           in.steer_rad = -A;
         } else {
           in.steer_rad = A * rmath::Sin(2 * kPi * f_Hz * (tau - dwell));
         }
         return cruise(in, pose);
       },
       res);
  CommonChecks(res);
  double r_peak = 0;  // the yaw-rate peak of the steer reversal (sign opposite to A)
  for (const Row& row : res.rows)
    if (row.t_s > t0 && row.pose.yaw_rate_radps * A < 0 && std::fabs(row.pose.yaw_rate_radps) > std::fabs(r_peak))
      r_peak = row.pose.yaw_rate_radps;
  const double r1 = RowAt(res, t_complete + 1.0).pose.yaw_rate_radps;
  const double r175 = RowAt(res, t_complete + 1.75).pose.yaw_rate_radps;
  const double y107 = RowAt(res, t0 + 1.07).pose.y_m - RowAt(res, t0).pose.y_m;
  res.checks.push_back({"yaw rate 1.0 s after the steer", std::fabs(r1) <= 0.35 * std::fabs(r_peak),
                        Fmt("%.4f rad/s = %.1f %% of the peak %.4f rad/s (limit 35 %%)", r1, 100 * std::fabs(r1 / r_peak), r_peak)});
  res.checks.push_back({"yaw rate 1.75 s after the steer", std::fabs(r175) <= 0.20 * std::fabs(r_peak),
                        Fmt("%.4f rad/s = %.1f %% of the peak (limit 20 %%)", r175, 100 * std::fabs(r175 / r_peak))});
  res.checks.push_back({"lateral displacement at 1.07 s", std::fabs(y107) >= 1.83,
                        Fmt("%.3f m (FMVSS 126 responsiveness: >= 1.83 m)", std::fabs(y107))});
}

// Stepped sines 0.5-25 Hz over the quarter car: at each frequency the response settles, then the
// body and upright displacements are correlated with the road over whole periods.
void Ride(const VehicleParams& p, const Model& tyre, const DriveOptions& o, const Defaults& d, DriveResult& res,
          std::string& error) {
  const double amplitude_m = 0.005;
  const double T_settle = Or(o.duration_s, d.duration_s);
  res.title = Fmt("ride: quarter car, %.3g mm road sine stepped 0.5-25 Hz", 1e3 * amplitude_m);
  const Dt dt{static_cast<std::int64_t>(std::llround(o.dt_s * 1e9))};
  QuarterCar qc;
  if (qc.Configure(p, tyre, dt) != Status::kOk) {
    error = "quarter-car: the vehicle needs a [SUSPENSION] block and a tyre that carries the static load";
    return;
  }
  const int n_freq = 19;
  std::size_t non_finite = 0;
  double gain_err = 0, phase_err = 0;
  for (int i = 0; i < n_freq; ++i) {
    const double f_Hz = 0.5 * std::pow(50.0, static_cast<double>(i) / (n_freq - 1));
    const double w = 2 * kPi * f_Hz;
    qc.Reset();
    const double periods = std::ceil(2.0 * f_Hz);
    const auto n_settle = static_cast<std::int64_t>(std::llround(std::ceil(T_settle * f_Hz) / f_Hz / o.dt_s));
    const auto n_meas = static_cast<std::int64_t>(std::llround(periods / f_Hz / o.dt_s));
    std::complex<double> zr_acc = 0, zs_acc = 0, zu_acc = 0;
    for (std::int64_t k = 0; k < n_settle + n_meas; ++k) {
      const double t = static_cast<double>(k) * o.dt_s;
      double sn, cs;
      rmath::SinCos(w * t, sn, cs);
      if (k >= n_settle) {
        const std::complex<double> e(cs, -sn);
        zr_acc += amplitude_m * sn * e;
        zs_acc += qc.state().zs_m * e;
        zu_acc += qc.state().zu_m * e;
      }
      const VehicleOutput& out = qc.Step(amplitude_m * sn, amplitude_m * w * cs);
      non_finite += std::isfinite(out.wheel[kFL].fz_N) && std::isfinite(qc.state().zs_m) ? 0u : 1u;
    }
    const std::complex<double> hs = zs_acc / zr_acc, hu = zu_acc / zr_acc;
    const QuarterCarResponse ref = QuarterCarTransfer(p.sprung_mass_kg, p.unsprung_mass_kg, p.spring_Npm, p.damper_Nspm,
                                                      qc.tyre_stiffness_Npm(), qc.tyre_damping_Nspm(), w);
    const double deg = 180 / kPi;
    DriveResult::Bode b{f_Hz, std::abs(hs), std::abs(ref.body), std::arg(hs) * deg, std::arg(ref.body) * deg,
                        std::abs(hu), std::abs(ref.upright), std::arg(hu) * deg, std::arg(ref.upright) * deg};
    res.bode.push_back(b);
    auto wrap = [](double x) { return std::remainder(x, 360.0); };
    gain_err = std::fmax(gain_err, std::fmax(std::fabs(b.body_gain / b.body_gain_ref - 1),
                                             std::fabs(b.upright_gain / b.upright_gain_ref - 1)));
    phase_err = std::fmax(phase_err, std::fmax(std::fabs(wrap(b.body_phase_deg - b.body_phase_ref_deg)),
                                               std::fabs(wrap(b.upright_phase_deg - b.upright_phase_ref_deg))));
  }
  // Phases unwrapped along the frequency axis (continuous lag), for the plot and the CSV.
  for (std::size_t i = 1; i < res.bode.size(); ++i) {
    DriveResult::Bode& b = res.bode[i];
    const DriveResult::Bode& prev = res.bode[i - 1];
    for (double DriveResult::Bode::*f : {&DriveResult::Bode::body_phase_deg, &DriveResult::Bode::body_phase_ref_deg,
                                         &DriveResult::Bode::upright_phase_deg, &DriveResult::Bode::upright_phase_ref_deg})
      b.*f = prev.*f + std::remainder(b.*f - prev.*f, 360.0);
  }
  res.checks.push_back({"finite", non_finite == 0, std::to_string(non_finite) + " steps with a non-finite output (limit 0)"});
  res.checks.push_back({"gain vs the analytic 2-DoF", gain_err < 0.01,
                        Fmt("largest |H_sim/H - 1| of body and upright %.3f %% over 0.5-25 Hz (limit 1 %%)", 100 * gain_err)});
  res.checks.push_back({"phase vs the analytic 2-DoF", phase_err < 2,
                        Fmt("largest phase difference %.3f deg over 0.5-25 Hz (limit 2 deg)", phase_err)});
  res.notes.push_back(Fmt("tyre at the static load %.0f N: vertical stiffness %.0f N/m, damping %.0f N s/m",
                          qc.static_load_N(), qc.tyre_stiffness_Npm(), qc.tyre_damping_Nspm()));
}

// ---- two-track manoeuvres ----------------------------------------------------------------------

bool IsDriven(const VehicleParams& p, int wheel) {
  return wheel < 2 ? p.driven != Driven::kRear : p.driven != Driven::kFront;
}

double FirstTime(const DriveResult& res, double after_s, bool (*pred)(const Row&)) {
  for (const Row& r : res.rows)
    if (r.t_s >= after_s && pred(r)) return r.t_s;
  return -1;
}

// Full throttle from rest: the drive torque is min(MAX_WHEEL_TORQUE, MAX_POWER / omega) times a
// traction control that holds the driven wheels at the tyre's peak slip.
void Accelerate(TwoTrackSim& sim, const VehicleParams& p, const Model& front, const Model& rear,
                const DriveOptions& o, DriveResult& res) {
  const double V_target = 100 / 3.6, T = o.duration_s;
  // Traction control at the driven tyre's peak slip (at its static load).
  const Model& driven_tyre = p.driven == Driven::kFront ? front : rear;
  const double L = p.wheelbase_m;
  const double Fz_driven = 0.5 * p.mass_kg * kG * (p.driven == Driven::kFront ? p.cg_to_rear_m() / L : p.cg_to_front_m / L);
  double kappa_target, mu_peak;
  PeakSlip(driven_tyre, Fz_driven, kappa_target, mu_peak);
  res.title = std::string("accelerate 0-100 km/h: full throttle from rest, ") + DrivenName(p.driven) +
              Fmt("-wheel drive, traction control at the tyre's peak slip kappa %.3g", kappa_target);
  std::size_t grip_steps = 0, power_steps = 0, torque_steps = 0;
  const double Re = sim.model().rolling_radius_m(p.driven == Driven::kRear ? kRL : kFL);
  double w_err_int = 0;  // the speed loop's integral (it carries the rolling-resistance moment)
  Loop(sim, T, o.dt_s, o.realtime,
       [&](double, const Pose& pose, const VehicleOutput& last) {
         double w_sum = 0, Fx_sum = 0;
         int n = 0;
         for (int i = 0; i < kWheels; ++i) {
           if (!IsDriven(p, i)) continue;
           w_sum += last.wheel[i].omega_radps;
           Fx_sum += last.wheel[i].fx_N;
           ++n;
         }
         const double w = w_sum / n;
         const double T_power = p.max_power_W / std::fmax(w, 1e-3);
         const double T_avail = std::fmin(p.max_wheel_torque_Nm, T_power);
         // Traction control: the driven wheels' speed held at the peak slip, (1 + kappa) V / R_e
         // (V at least 0.5 m/s), by the last tyre force's torque plus a PI speed loop.
         const double w_target = (1 + kappa_target) * std::fmax(pose.vx_mps, 0.5) / Re;
         const double err = w_target - w;
         w_err_int += o.dt_s * err;
         const double T_tc = Fx_sum * Re + n * p.wheel_inertia_kgm2 * (50 * err + 500 * w_err_int);
         DriverInput in;
         in.drive_torque_Nm = pose.vx_mps < V_target + 2 ? std::fmax(0.0, std::fmin(T_avail, T_tc)) : 0.0;
         if (pose.vx_mps < V_target) {
           if (T_tc < T_avail) ++grip_steps;
           else if (T_power < p.max_wheel_torque_Nm) ++power_steps;
           else ++torque_steps;
         }
         return in;
       },
       res);
  CommonChecks(res);
  const double t100 = FirstTime(res, 0, [](const Row& r) { return r.pose.vx_mps >= 100 / 3.6; });
  res.checks.push_back({"reaches 100 km/h", t100 > 0,
                        t100 > 0 ? Fmt("0-100 km/h in %.3f s", t100) : Fmt("not within %.3g s", T)});
  const double n = static_cast<double>(grip_steps + power_steps + torque_steps);
  res.notes.push_back(Fmt("below 100 km/h: grip-limited (traction control acting) %.1f %% of the time, power-limited %.1f %%",
                          100 * static_cast<double>(grip_steps) / n, 100 * static_cast<double>(power_steps) / n) +
                      Fmt(", torque-limited %.1f %%", 100 * static_cast<double>(torque_steps) / n));
  // Seed 004 §2 hand calculation with the tyre's peak friction and rolling resistance (M_y / R).
  double f_rr = 0;
  {
    const Model& other = p.driven == Driven::kFront ? rear : front;
    Tire t;
    TireConfig cfg;
    cfg.transient = false;
    if (t.Configure(other, cfg, Dt{}) == Status::kOk) {
      SlipLevelInput in;
      in.Fz_N = 3000;
      in.vx_mps = 20;
      in.omega_radps = 20 / Geometry(other).R0_m;
      const StepOutput& so = StepTyreSlip(t, in);
      f_rr = std::fabs(so.contact.My_Nm) / (in.Fz_N * static_cast<double>(Geometry(other).R0_m));
    }
  }
  // From 20 km/h: the hand calculation knows nothing of the launch below the tyres' V_low.
  const double R0 = static_cast<double>(Geometry(driven_tyre).R0_m), V20 = 20 / 3.6;
  const MuTable mu_f = MuTable::Of(front, 500, 2.5 * Fz_driven), mu_r = MuTable::Of(rear, 500, 2.5 * Fz_driven);
  const double t_hand0 = HandCalcAccelerate(p, mu_f, mu_r, f_rr, R0, 0, V_target);
  const double t_hand = HandCalcAccelerate(p, mu_f, mu_r, f_rr, R0, V20, V_target);
  const double t20 = FirstTime(res, 0, [](const Row& r) { return r.pose.vx_mps >= 20 / 3.6; });
  const double t_sim = t100 - t20;
  const bool grip_limited = static_cast<double>(grip_steps) >= 0.99 * n;
  const std::string hand = Fmt("seed 004 §2 hand calculation (peak mu(F_z) of the tyre, %.4f at the static load; f_rr %.4f)", mu_peak, f_rr) +
                           Fmt(": 20-100 km/h in %.3f s", t_hand) +
                           Fmt(", simulated %.3f s (%+.2f %%)", t_sim, 100 * (t_sim / t_hand - 1)) +
                           Fmt("; 0-100 km/h hand %.3f s, simulated %.3f s", t_hand0, t100);
  if (grip_limited && t100 > 0)
    res.checks.push_back({"hand calculation (grip-limited)", std::fabs(t_sim / t_hand - 1) < 0.02, hand + " (limit 2 %)"});
  else
    res.notes.push_back(hand + " (the run is not grip-limited throughout: the check applies to a grip-limited setting)");
  double x_left = std::fabs(res.rows.back().pose.y_m);
  res.checks.push_back({"straight", x_left < 0.01, Fmt("lateral drift %.3g m (limit 0.01 m)", x_left)});
}

// Brakes on at the step time: a slip controller (per axle, integral control of the axle's smaller slip to -0.12,
// full torque below 2 m/s to stop and hold) against a run with locked wheels (full torque).
void Brake(TwoTrackSim& sim, const VehicleParams& p, const CornerTyres& tyres, const DriveOptions& o,
           DriveResult& res) {
  const double t_on = o.step_time_s, T = o.duration_s, kappa_target = -0.12;
  res.title = Fmt("brake 100-0 km/h from t = %.3g s: slip controller at kappa %.2g", t_on, kappa_target) +
              " (plotted) and locked wheels";
  auto run = [&](Sim& s, bool controlled, DriveResult& r) {
    double bc[2] = {1, 1};  // per axle
    Loop(s, T, o.dt_s, o.realtime,
         [&](double t, const Pose& pose, const VehicleOutput& last) {
           DriverInput in;
           if (t < t_on) return in;
           for (int k = 0; k < 2; ++k) {
             const double k_min = std::fmin(last.wheel[2 * k].kappa, last.wheel[2 * k + 1].kappa);
             if (controlled && pose.vx_mps > 2)
               bc[k] = std::fmin(1.0, std::fmax(0.0, bc[k] + o.dt_s * 20 * (k_min - kappa_target)));
             else
               bc[k] = 1;
           }
           in.brake_front_Nm = p.brake_front_Nm * bc[0];
           in.brake_rear_Nm = p.brake_rear_Nm * bc[1];
           return in;
         },
         r);
  };
  run(sim, true, res);
  CommonChecks(res);
  std::string err;
  std::unique_ptr<Sim> locked_sim = MakeSim(ModelType::kTwoTrack, p, tyres, o, err);
  DriveResult locked;
  run(*locked_sim, false, locked);
  auto stop = [&](const DriveResult& r, double& t_stop, double& dist) {
    t_stop = FirstTime(r, t_on, [](const Row& x) { return x.pose.vx_mps <= 0.01; });
    dist = (t_stop > 0 ? RowAt(r, t_stop).pose.x_m : r.rows.back().pose.x_m) - RowAt(r, t_on).pose.x_m;
  };
  double ts_c, d_c, ts_l, d_l;
  stop(res, ts_c, d_c);
  stop(locked, ts_l, d_l);
  res.checks.push_back({"stops (slip controller)", ts_c > 0, Fmt("in %.3f s over %.3f m", ts_c - t_on, d_c)});
  res.checks.push_back({"stops (locked wheels)", ts_l > 0, Fmt("in %.3f s over %.3f m", ts_l - t_on, d_l)});
  res.checks.push_back({"slip control shortens the stop", d_c < d_l,
                        Fmt("%.3f m vs %.3f m locked (the tyre's peak friction exceeds its sliding friction)", d_c, d_l)});
  const double v_end = res.rows.back().pose.vx_mps;
  res.checks.push_back({"held at rest", std::fabs(v_end) < 1e-3, Fmt("|v_x| at the end %.3g m/s (limit 1e-3)", std::fabs(v_end))});
  std::size_t bad = 0;
  for (const Row& r : locked.rows) bad += RowFinite(r) ? 0u : 1u;
  res.checks.push_back({"finite (locked wheels)", bad == 0, std::to_string(bad) + " non-finite steps (limit 0)"});
  res.notes.push_back(Fmt("mean deceleration: slip controller %.3f m/s^2, locked %.3f m/s^2", (100 / 3.6) / (ts_c - t_on),
                          (100 / 3.6) / (ts_l - t_on)));
}

// At rest on a 20 % slope (rising ahead), all four brakes at their full torque.
void SlopeHold(TwoTrackSim& sim, const VehicleParams& p, const DriveOptions& o, DriveResult& res) {
  const double T = o.duration_s, t_settle = 1;
  res.title = Fmt("slope hold: at rest on a 20 %% slope, brakes held (%.0f N m front, %.0f N m rear per wheel)",
                  p.brake_front_Nm, p.brake_rear_Nm) + Fmt(" for %.3g s", T);
  Loop(sim, T, o.dt_s, o.realtime,
       [&](double, const Pose&, const VehicleOutput&) {
         DriverInput in;
         in.brake_front_Nm = p.brake_front_Nm;
         in.brake_rear_Nm = p.brake_rear_Nm;
         return in;
       },
       res);
  CommonChecks(res);
  const double x0 = res.rows.front().pose.x_m, x1 = RowAt(res, t_settle).pose.x_m, xe = res.rows.back().pose.x_m;
  const double creep = std::fabs(xe - x1);
  res.checks.push_back({"creep", creep < 1e-3,
                        Fmt("|x(%.3g s) - x(1 s)| = %.3g mm (limit 1 mm)", res.rows.back().t_s, 1e3 * creep)});
  res.notes.push_back(Fmt("settling in the first second (the tyres' deflection taking the slope force): %.3f mm", 1e3 * (x1 - x0)));
  double held = 0;
  for (const WheelSample& w : res.rows.back().out.wheel) held = std::fmax(held, std::fabs(w.omega_radps));
  res.checks.push_back({"wheels held", held == 0, Fmt("largest |omega| at the end %.3g rad/s (limit 0)", held)});
}

// Reversing at 1 m/s (speed controller), a steer step at the step time: the low-speed yaw rate
// is the kinematic V tan(delta) / L.
void Reverse(TwoTrackSim& sim, const VehicleParams& p, const DriveOptions& o, DriveResult& res) {
  const double V = -o.speed_mps, delta = o.steer_rad, t_step = o.step_time_s, T = o.duration_s;
  res.title = Fmt("reverse at %.3g m/s, %.3g rad steer", V, delta) + Fmt(" from t = %.3g s", t_step);
  Loop(sim, T, o.dt_s, o.realtime,
       [&](double t, const Pose& pose, const VehicleOutput&) {
         DriverInput in;
         in.steer_rad = t >= t_step ? delta : 0.0;
         in.drive_torque_Nm = 0.3 * (p.mass_kg * 2.0 * (V - pose.vx_mps) - 0.01 * p.mass_kg * kG);
         return in;
       },
       res);
  CommonChecks(res);
  const Row& end = res.rows.back();
  const double r_kin = end.pose.vx_mps * std::tan(delta) / p.wheelbase_m;
  const double err = end.pose.yaw_rate_radps / r_kin - 1;
  res.checks.push_back({"yaw rate = V tan(delta)/L", std::fabs(err) < 0.05,
                        Fmt("r %.5f rad/s vs kinematic %.5f rad/s: %+.2f %% (limit 5 %%)", end.pose.yaw_rate_radps, r_kin, 100 * err)});
  res.checks.push_back({"reversing speed", std::fabs(end.pose.vx_mps - V) < 0.05,
                        Fmt("v_x %.4f m/s vs %.3g m/s (limit 0.05 m/s)", end.pose.vx_mps, V)});
}

// The quarter car over a 10 mm road step with a 10 ms half-cosine rise.
void RideStep(QuarterCarSim& sim, const DriveOptions& o, DriveResult& res) {
  const double h_m = 0.01, t0 = o.step_time_s, rise = 0.01, T = o.duration_s;
  res.title = Fmt("ride step: quarter car over a %.3g mm road step", 1e3 * h_m) + Fmt(" at %.3g s (10 ms rise)", t0);
  Loop(sim, T, o.dt_s, o.realtime,
       [&](double t, const Pose&, const VehicleOutput&) {
         DriverInput in;
         if (t >= t0 + rise) {
           in.road_z_m = h_m;
         } else if (t > t0) {
           double sn, cs;
           rmath::SinCos(kPi * (t - t0) / rise, sn, cs);
           in.road_z_m = 0.5 * h_m * (1 - cs);
           in.road_vz_mps = 0.5 * h_m * kPi / rise * sn;
         }
         return in;
       },
       res);
  CommonChecks(res);
  const Row& end = res.rows.back();
  double zs_max = 0, fz_min = 1e300, fz_max = 0;
  for (const Row& r : res.rows) {
    zs_max = std::fmax(zs_max, r.pose.z_m);
    fz_min = std::fmin(fz_min, r.out.wheel[kFL].fz_N);
    fz_max = std::fmax(fz_max, r.out.wheel[kFL].fz_N);
  }
  const double err = std::fmax(std::fabs(end.pose.z_m - h_m), std::fabs(end.pose.z_upright_m - h_m)) / h_m;
  res.checks.push_back({"settles on the new level", err < 0.01,
                        Fmt("body %.4f mm, upright %.4f mm after the step", 1e3 * end.pose.z_m, 1e3 * end.pose.z_upright_m) +
                            Fmt(" vs %.3g mm (limit 1 %%)", 1e3 * h_m)});
  res.checks.push_back({"tyre stays in contact", fz_min > 0, Fmt("smallest F_z %.0f N (limit > 0)", fz_min)});
  res.notes.push_back(Fmt("body overshoot %.1f %%; tyre load %.0f-%.0f N", 100 * (zs_max / h_m - 1), fz_min, fz_max) +
                      Fmt(" (static %.0f N)", sim.model().static_load_N()));
}

// A random road of ISO 8608 class B (G_d(n0) = 64e-6 m^3, n0 = 0.1 cycle/m, waviness 2) at the
// speed: 200 sines from 0.011 to 2.83 cycles/m with phases from a fixed generator, so the road is
// the same on every run and platform.
void RideRandom(QuarterCarSim& sim, const DriveOptions& o, DriveResult& res) {
  const double V = o.speed_mps, T = o.duration_s;
  constexpr int kSines = 200;
  double n_cpm[kSines], amp_m[kSines], phase[kSines];
  const double n_lo = 0.011, n_hi = 2.83, Gd0 = 64e-6, n0 = 0.1;
  std::uint64_t lcg = 0x9e3779b97f4a7c15ull;
  for (int i = 0; i < kSines; ++i) {
    const double f0 = n_lo * std::pow(n_hi / n_lo, static_cast<double>(i) / kSines);
    const double f1 = n_lo * std::pow(n_hi / n_lo, static_cast<double>(i + 1) / kSines);
    n_cpm[i] = 0.5 * (f0 + f1);
    amp_m[i] = std::sqrt(2 * Gd0 * (n0 / n_cpm[i]) * (n0 / n_cpm[i]) * (f1 - f0));
    lcg = lcg * 6364136223846793005ull + 1442695040888963407ull;
    phase[i] = 2 * kPi * static_cast<double>(lcg >> 11) / 9007199254740992.0;
  }
  res.title = Fmt("ride random: quarter car over an ISO 8608 class B road at %.3g m/s", V);
  Loop(sim, T, o.dt_s, o.realtime,
       [&](double t, const Pose&, const VehicleOutput&) {
         DriverInput in;
         for (int i = 0; i < kSines; ++i) {
           const double w = 2 * kPi * n_cpm[i] * V;
           double sn, cs;
           rmath::SinCos(w * t + phase[i], sn, cs);
           in.road_z_m += amp_m[i] * sn;
           in.road_vz_mps += amp_m[i] * w * cs;
         }
         return in;
       },
       res);
  CommonChecks(res);
  double fz_min = 1e300, zr2 = 0, fz2 = 0, acc2 = 0;
  const double Fs = sim.model().static_load_N();
  for (std::size_t i = 0; i < res.rows.size(); ++i) {
    const Row& r = res.rows[i];
    fz_min = std::fmin(fz_min, r.out.wheel[kFL].fz_N);
    zr2 += r.in.road_z_m * r.in.road_z_m;
    fz2 += (r.out.wheel[kFL].fz_N - Fs) * (r.out.wheel[kFL].fz_N - Fs);
    if (i > 0 && i + 1 < res.rows.size()) {
      const double a = (res.rows[i + 1].pose.z_m - 2 * r.pose.z_m + res.rows[i - 1].pose.z_m) / (o.dt_s * o.dt_s);
      acc2 += a * a;
    }
  }
  const double n = static_cast<double>(res.rows.size());
  res.checks.push_back({"tyre stays in contact", fz_min > 0, Fmt("smallest F_z %.0f N (limit > 0)", fz_min)});
  res.notes.push_back(Fmt("road rms %.2f mm; body acceleration rms %.3f m/s^2; tyre load variation rms %.0f N",
                          1e3 * std::sqrt(zr2 / n), std::sqrt(acc2 / n), std::sqrt(fz2 / n)) +
                      Fmt(" (%.1f %% of static)", 100 * std::sqrt(fz2 / n) / Fs));
}

}  // namespace

void PeakSlip(const Model& tyre, double Fz_N, double& kappa_peak, double& mu_peak) {
  Tire t;
  TireConfig tc;
  tc.transient = false;
  kappa_peak = 0;
  mu_peak = 0;
  if (t.Configure(tyre, tc, Dt{}) != Status::kOk) return;
  double best = -1;
  for (int i = 5; i <= 600; ++i) {
    SlipLevelInput in;
    in.Fz_N = Fz_N;
    in.kappa = 0.001 * i;
    in.vx_mps = 20;
    in.omega_radps = 20 * (1 + in.kappa) / Geometry(tyre).R0_m;
    const double Fx = StepTyreSlip(t, in).contact.Fx_N;
    if (Fx > best) {
      best = Fx;
      kappa_peak = in.kappa;
    }
  }
  mu_peak = best / Fz_N;
}

double MuTable::At(double Fz_N) const {
  if (Fz_N <= Fz_N_[0]) return mu_[0];
  for (int i = 1; i < kPoints; ++i)
    if (Fz_N <= Fz_N_[i]) {
      const double w = (Fz_N - Fz_N_[i - 1]) / (Fz_N_[i] - Fz_N_[i - 1]);
      return mu_[i - 1] + w * (mu_[i] - mu_[i - 1]);
    }
  return mu_[kPoints - 1];
}

MuTable MuTable::Of(const Model& tyre, double Fz_lo_N, double Fz_hi_N) {
  MuTable t;
  for (int i = 0; i < kPoints; ++i) {
    t.Fz_N_[i] = Fz_lo_N + (Fz_hi_N - Fz_lo_N) * i / (kPoints - 1);
    double kappa;
    PeakSlip(tyre, t.Fz_N_[i], kappa, t.mu_[i]);
  }
  return t;
}

double HandCalcAccelerate(const VehicleParams& p, const MuTable& mu_front, const MuTable& mu_rear, double f_rr,
                          double R_m, double V_from_mps, double V_target_mps) {
  const double m = p.mass_kg, W = m * kG, L = p.wheelbase_m, h = p.cg_height_m;
  const double Wf = W * p.cg_to_rear_m() / L, Wr = W * p.cg_to_front_m / L;
  const bool front = p.driven != Driven::kRear, rear = p.driven != Driven::kFront;
  auto accel = [&](double V) {
    const double q = 0.5 * p.air_density_kgpm3 * p.aero_area_m2 * V * V;
    // Grip limit: each driven wheel at its peak friction mu(F_z) F_z, the axle loads with the
    // weight transfer W_t = h F / L of the tractive force F itself (a fixed point).
    double grip = 0, Ff = 0, Fr = 0;
    for (int it = 0; it < 60; ++it) {
      Ff = Wf + q * p.cl_front - h * grip / L;
      Fr = Wr + q * p.cl_rear + h * grip / L;
      grip = (front ? Ff * mu_front.At(0.5 * Ff) : 0.0) + (rear ? Fr * mu_rear.At(0.5 * Fr) : 0.0);
    }
    double F = std::fmin(grip, p.max_wheel_torque_Nm / R_m);
    if (V > 0) F = std::fmin(F, p.max_power_W / V);
    const double non_driven = (front ? 0.0 : Ff) + (rear ? 0.0 : Fr);
    // The non-driven wheels' spin inertia as an equivalent mass (the driven wheels' is carried
    // by the drive torque; their tyre force is the grip limit either way).
    const double m_eff = m + (front ? 0 : 2) * p.wheel_inertia_kgm2 / (R_m * R_m) +
                         (rear ? 0 : 2) * p.wheel_inertia_kgm2 / (R_m * R_m);
    return (F - q * p.cd - f_rr * non_driven) / m_eff;
  };
  // t = integral of dV / a(V), Simpson's rule over 2000 intervals.
  const int n = 2000;
  const double dV = (V_target_mps - V_from_mps) / n;
  double sum = 0;
  for (int i = 0; i <= n; ++i) {
    const double a = accel(V_from_mps + i * dV);
    if (!(a > 0)) return -1;
    sum += (i == 0 || i == n ? 1.0 : i % 2 == 1 ? 4.0 : 2.0) / a;
  }
  return sum * dV / 3;
}

const char* ModelTypeName(ModelType m) noexcept {
  switch (m) {
    case ModelType::kSingleTrack: return "single-track";
    case ModelType::kTwoTrack: return "two-track";
    case ModelType::kQuarterCar: return "quarter-car";
  }
  return "?";
}

bool DriveResult::all_pass() const {
  for (const Check& c : checks)
    if (!c.pass) return false;
  return !checks.empty();
}

std::vector<std::string> ManoeuvreNames() {
  return {"step-steer", "ramp-steer", "sine-dwell", "accelerate", "brake", "slope-hold", "reverse",
          "ride",       "ride-step",  "ride-random"};
}

bool DefaultModel(const std::string& manoeuvre, ModelType& out) {
  if (manoeuvre == "step-steer" || manoeuvre == "ramp-steer" || manoeuvre == "sine-dwell") {
    out = ModelType::kSingleTrack;
    return true;
  }
  if (manoeuvre == "ride" || manoeuvre == "ride-step" || manoeuvre == "ride-random") {
    out = ModelType::kQuarterCar;
    return true;
  }
  if (manoeuvre == "accelerate" || manoeuvre == "brake" || manoeuvre == "slope-hold" || manoeuvre == "reverse") {
    out = ModelType::kTwoTrack;
    return true;
  }
  return false;
}

std::unique_ptr<Sim> MakeSim(ModelType type, const VehicleParams& p, const CornerTyres& tyres, const DriveOptions& o,
                             std::string& error) {
  const Dt dt{static_cast<std::int64_t>(std::llround(o.dt_s * 1e9))};
  if (type == ModelType::kSingleTrack) {
    auto s = std::make_unique<SingleTrackSim>();
    SingleTrackConfig c;
    c.linear_slip = o.linear_slip;
    c.speed_mps = o.speed_mps;
    if (const Status st = s->Configure(p, tyres, c, dt); st != Status::kOk) {
      error = std::string("single-track: configure failed: ") + ToString(st);
      return nullptr;
    }
    return s;
  }
  if (type == ModelType::kTwoTrack) {
    auto s = std::make_unique<TwoTrackSim>();
    TwoTrackConfig c;
    c.speed_mps = o.manoeuvre == "reverse" ? -o.speed_mps : o.manoeuvre == "slope-hold" || o.manoeuvre == "accelerate" ? 0.0 : o.speed_mps;
    c.grade_rad = o.manoeuvre == "slope-hold" ? std::atan(0.2) : 0.0;
    c.ackermann = !o.parallel_steer;
    if (const Status st = s->Configure(p, tyres, c, dt); st != Status::kOk) {
      error = std::string("two-track: configure failed: ") + ToString(st);
      return nullptr;
    }
    return s;
  }
  if (type == ModelType::kQuarterCar) {
    auto s = std::make_unique<QuarterCarSim>();
    if (s->Configure(p, tyres.front(), dt, o.speed_mps) != Status::kOk) {
      error = "quarter-car: the vehicle needs a [SUSPENSION] block and a tyre that carries the static load";
      return nullptr;
    }
    return s;
  }
  error = std::string(ModelTypeName(type)) + ": not available";
  return nullptr;
}

namespace {
struct ManoeuvreEntry {
  const char* name;
  Defaults d;
};
const ManoeuvreEntry kManoeuvres[] = {
    {"step-steer", {25, 0.01, 2, 10}},   // seed 004 §4: 10 s, the step at 2 s
    {"ramp-steer", {25, 0.06, 1, 31}},
    {"sine-dwell", {22.2, 0.07, 1, 6}},  // 80 km/h; 4 x delta at 0.3 g of the small car
    {"ride", {20, 0, 0, 3}},
    {"accelerate", {27.7777777777777778, 0, 0, 25}},  // 0-100 km/h
    {"brake", {27.7777777777777778, 0, 0.5, 8}},      // 100-0 km/h, brakes on at 0.5 s
    {"slope-hold", {0, 0, 0, 61}},                    // 20 %: 1 s to settle, then 60 s
    {"reverse", {1, 0.3, 1, 8}},                      // 1 m/s backwards, steer at 1 s
    {"ride-step", {20, 0, 0.5, 3}},                   // 10 mm road step at 0.5 s
    {"ride-random", {20, 0, 0, 10}},                  // ISO 8608 class B at 20 m/s             // duration: the settling time at each frequency
};
const ManoeuvreEntry* FindManoeuvre(const std::string& name) {
  for (const ManoeuvreEntry& x : kManoeuvres)
    if (name == x.name) return &x;
  return nullptr;
}
}  // namespace

bool ResolveDefaults(DriveOptions& o, std::string& error) {
  const ManoeuvreEntry* e = FindManoeuvre(o.manoeuvre);
  if (e == nullptr) {
    error = "unknown manoeuvre '" + o.manoeuvre + "'";
    return false;
  }
  o.speed_mps = Or(o.speed_mps, e->d.speed_mps);
  o.steer_rad = Or(o.steer_rad, e->d.steer_rad);
  o.step_time_s = Or(o.step_time_s, e->d.step_time_s);
  o.duration_s = Or(o.duration_s, e->d.duration_s);
  o.dt_s = Or(o.dt_s, o.manoeuvre.rfind("ride", 0) == 0 ? 1e-4 : 1e-3);
  return true;
}

namespace {

std::string MountingNote(const CornerTyres& tyres, ModelType model) {
  if (model == ModelType::kQuarterCar) {
    const Model& m = tyres.front();
    return std::string("tyre mounting: the quarter car mounts its tyre as the front-left corner's (") +
           (MountedSide(m) == mf::Side::kAsFile ? std::string("the law has no side: as the file")
                                                 : std::string("left") + (m.kind == KindOf<mf::Params>() && m.mf.mirrored
                                                                              ? ", mirrored from the file's TYRESIDE"
                                                                              : ", the file's TYRESIDE")) +
           "); its vertical law has no side";
  }
  std::string s = "tyre mounting (each corner on its own side, docs/vehicle.md):";
  for (int w = 0; w < kWheels; ++w) {
    const Model& m = tyres.wheel[w];
    const mf::Side side = MountedSide(m);
    s += std::string(w == 0 ? " " : ", ") + kWheelNames[w] + " ";
    if (side == mf::Side::kAsFile) s += "as the file (the law has no side)";
    else s += std::string(SideName(side)) + (m.kind == KindOf<mf::Params>() && m.mf.mirrored ? " (mirrored from the file's TYRESIDE)" : "");
  }
  return s;
}

bool RunManoeuvreOn(const VehicleParams& p, const CornerTyres& tyres, const DriveOptions& given,
                    DriveResult& out, std::string& error) {
  // every manoeuvre on the vehicle's tyres, each corner's mounted on its side
  const Model& front = tyres.front();
  const Model& rear = tyres.rear();
  DriveOptions o = given;
  if (!ResolveDefaults(o, error)) return false;
  const ManoeuvreEntry* e = FindManoeuvre(o.manoeuvre);
  if (o.manoeuvre == "ride") {
    if (o.model != ModelType::kQuarterCar) {
      error = "manoeuvre ride runs on the quarter-car model";
      return false;
    }
    out = DriveResult{};
    Ride(p, front, o, e->d, out, error);  // the quarter car mounts it as the front-left's
    return error.empty();
  }
  if (o.manoeuvre == "ride-step" || o.manoeuvre == "ride-random") {
    if (o.model != ModelType::kQuarterCar) {
      error = std::string("manoeuvre ") + e->name + " runs on the quarter-car model";
      return false;
    }
    std::unique_ptr<Sim> qsim = MakeSim(o.model, p, tyres, o, error);
    if (!qsim) return false;
    const bool record = out.record_states;
    out = DriveResult{};
    out.record_states = record;
    auto& q = static_cast<QuarterCarSim&>(*qsim);
    if (o.manoeuvre == "ride-step") RideStep(q, o, out);
    if (o.manoeuvre == "ride-random") RideRandom(q, o, out);
    return true;
  }
  const bool steering = o.manoeuvre == "step-steer" || o.manoeuvre == "ramp-steer" || o.manoeuvre == "sine-dwell";
  if (o.model == ModelType::kQuarterCar || (!steering && o.model != ModelType::kTwoTrack)) {
    error = std::string("manoeuvre ") + e->name + (steering ? " runs on the single-track or two-track model" : " runs on the two-track model");
    return false;
  }
  std::unique_ptr<Sim> sim = MakeSim(o.model, p, tyres, o, error);
  if (!sim) return false;
  const bool record = out.record_states;
  out = DriveResult{};
  out.record_states = record;
  Cruise cruise;
  if (o.model == ModelType::kTwoTrack) {
    cruise.on = true;
    cruise.V = o.speed_mps;
    cruise.m = p.mass_kg;
    cruise.R = Geometry(front).R0_m;
    cruise.ff_N = 0.01 * p.mass_kg * kG;
    cruise.q_per_v2 = 0.5 * p.air_density_kgpm3 * p.aero_area_m2 * p.cd;
  }
  if (o.manoeuvre == "step-steer") StepSteer(*sim, p, front, rear, o, e->d, out, cruise);
  if (o.manoeuvre == "ramp-steer") RampSteer(*sim, p, front, rear, o, e->d, out, cruise);
  if (o.manoeuvre == "sine-dwell") SineDwell(*sim, o, e->d, out, cruise);
  if (!steering) {
    auto& tt = static_cast<TwoTrackSim&>(*sim);
    if (o.manoeuvre == "accelerate") Accelerate(tt, p, front, rear, o, out);
    if (o.manoeuvre == "brake") Brake(tt, p, tyres, o, out);
    if (o.manoeuvre == "slope-hold") SlopeHold(tt, p, o, out);
    if (o.manoeuvre == "reverse") Reverse(tt, p, o, out);
  }
  return true;
}

}  // namespace

bool RunManoeuvre(const VehicleParams& p, const CornerTyres& tyres, const DriveOptions& given, DriveResult& out,
                  std::string& error) {
  const bool ok = RunManoeuvreOn(p, tyres, given, out, error);
  if (ok) out.notes.push_back(MountingNote(tyres, given.model));
  return ok;
}

}  // namespace rtire::vehicle
