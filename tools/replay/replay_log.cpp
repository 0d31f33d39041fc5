// Recording and checking replay logs; the format and its reader are replay/log_format.h.
#include "replay/replay_log.h"

#include <cmath>
#include <cstdio>
#include <cstring>

#include <Eigen/Geometry>

#include "replay/log_format.h"
#include "rtire/corner.h"
#include "rtire/tyre_source.h"

namespace rtire::tools {
namespace {

constexpr double kPi = 3.141592653589793;

void AppendInputs(const WheelInput& in, std::vector<double>& v) {
  const CarrierMotion& c = in.carrier;
  for (int i = 0; i < 3; ++i) v.push_back(c.centre_pos_E_m[i]);
  for (int i = 0; i < 3; ++i) v.push_back(c.centre_vel_E_mps[i]);
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) v.push_back(c.R_EC(r, k));
  for (int i = 0; i < 3; ++i) v.push_back(c.carrier_angvel_E_radps[i]);
  v.push_back(in.omega_radps);
  v.push_back(in.p_pa);
  v.push_back(in.road_given ? 1.0 : 0.0);
  for (int i = 0; i < 3; ++i) v.push_back(in.road.point_E_m[i]);
  for (int i = 0; i < 3; ++i) v.push_back(in.road.normal_E[i]);
  for (int i = 0; i < 3; ++i) v.push_back(in.road.velocity_E_mps[i]);
  v.push_back(in.road.mu_scale);
}

// Output fields as text (health and integers in decimal, doubles in %a).
std::vector<std::string> OutputFields(const StepOutput& o, const StepDiagnostics& d, const TireState& s) {
  std::vector<std::string> f;
  f.push_back(std::to_string(o.health.bits));
  const ContactWrench& c = o.contact;
  for (const double v : {c.Fx_N, c.Fy_N, c.Fz_N, c.Mx_Nm, c.My_Nm, c.Mz_Nm}) f.push_back(HexDouble(v));
  for (int i = 0; i < 3; ++i) f.push_back(HexDouble(o.centre.F_E_N[i]));
  for (int i = 0; i < 3; ++i) f.push_back(HexDouble(o.centre.M_E_Nm[i]));
  for (int i = 0; i < 3; ++i) f.push_back(HexDouble(d.P_E_m[i]));
  for (const double v : {d.rho_m, d.rho_dot_mps, o.Rl_m, o.Re_m, d.gamma_rad, d.vx_mps, d.vy_mps,
                         d.vsx_mps, d.vsy_mps, d.kappa, d.alpha_rad, d.phit_1pm, d.kappa_t,
                         d.alpha_t_rad, d.low_speed_weight, d.k_low_Nspm, d.dFx_domega_Nsprad})
    f.push_back(HexDouble(v));
  f.push_back(std::to_string(s.tick));
  f.push_back(HexDouble(s.defl.u_m));
  f.push_back(HexDouble(s.defl.v_m));
  f.push_back(std::to_string(s.in_contact));
  return f;
}

std::string ConfigLine(const TireConfig& c) {
  std::string s = "config";
  auto add = [&s](const char* k, const std::string& v) { s += std::string(" ") + k + " " + v; };
  add("shape", std::to_string(static_cast<int>(c.shape)));
  add("crown_radius_m", HexDouble(c.crown_radius_m));
  add("transient", c.transient ? "1" : "0");
  add("continuous_touchdown", c.continuous_touchdown ? "1" : "0");
  add("v_low_mps", HexDouble(c.v_low_mps));
  add("lowspeed_zeta", HexDouble(c.lowspeed_zeta));
  add("lowspeed_damping_Nspm", HexDouble(c.lowspeed_damping_Nspm));
  add("v_eps_mps", HexDouble(c.v_eps_mps));
  add("gravity_mps2", HexDouble(c.gravity_mps2));
  add("road_height_m", HexDouble(c.road.height_m));
  add("road_grade_rad", HexDouble(c.road.grade_rad));
  add("road_heading_rad", HexDouble(c.road.heading_rad));
  add("road_mu", HexDouble(c.road.mu_scale));
  add("linearise_spin", (c.diagnostics & kDiagSpinLinearisation) != 0 ? "1" : "0");
  add("law_extras", (c.diagnostics & kDiagLawExtras) != 0 ? "1" : "0");
  return s;
}

bool MakeTire(const ReplayHeader& h, const Model& model, Tire& tire, std::string& error) {
  // The log records the contact and slip diagnostics (kOutputColumns), whatever the header asks.
  TireConfig cfg = h.config;
  cfg.diagnostics |= kDiagContact | kDiagSlips;
  const Status s = tire.Configure(model, cfg, h.dt);
  if (s != Status::kOk) {
    error = std::string("Tire::Configure failed: ") + ToString(s);
    return false;
  }
  return true;
}

// "line N: " and the reader's message (no line when the log ended early).
std::string LogErrorText(const replay::LogError& e) {
  std::string s = e.line > 0 ? "line " + std::to_string(e.line) + ": " : "";
  return s + e.text + std::string(e.subject) + e.suffix;
}

// The first output column whose bits differ, kOutputs if none.
std::size_t FirstDifference(const double (&want)[replay::kOutputs], const double (&got)[replay::kOutputs]) {
  for (std::size_t i = 0; i < replay::kOutputs; ++i)
    if (std::memcmp(&want[i], &got[i], sizeof(double)) != 0) return i;
  return replay::kOutputs;
}

// An output column's value as the log writes it.
std::string FieldText(std::size_t column, double v) {
  return replay::IsIntegerColumn(column) ? std::to_string(static_cast<std::uint64_t>(v)) : HexDouble(v);
}

// ---- scenarios -------------------------------------------------------------------------------

// Combined-slip sines at 20 m/s on 4 kN, with camber and carrier yaw, and two bad samples
// (a NaN spin, an absurd position) that the runtime must reject.
void Manoeuvre(const Model& m, Dt dt, std::vector<WheelInput>& out) {
  const ModelGeometry g = Geometry(m);
  const double dt_s = static_cast<double>(dt.ns) * 1e-9;
  const int n = static_cast<int>(std::llround(0.4 / dt_s));
  for (int i = 0; i < n; ++i) {
    const double t = i * dt_s;
    const double alpha = 0.1 * std::sin(2 * kPi * 2 * t);
    const double kappa = 0.15 * std::sin(2 * kPi * 1.5 * t + 0.5);
    const double gamma = 0.03 * std::sin(2 * kPi * t);
    const double Fz = 4000 + 1000 * std::sin(2 * kPi * 3 * t);
    const double rho = Fz / g.Kz_Npm;
    WheelInput w;
    w.carrier.R_EC = Eigen::AngleAxis<Real>(gamma, Vec3::UnitX()).toRotationMatrix();
    w.carrier.centre_pos_E_m = Vec3(20 * t, 0, (g.R0_m - rho) * std::cos(gamma));
    w.carrier.centre_vel_E_mps = Vec3(20 * std::cos(alpha), 20 * std::sin(alpha),
                                      -2 * kPi * 3 * 1000 * std::cos(2 * kPi * 3 * t) / g.Kz_Npm);
    w.carrier.carrier_angvel_E_radps = Vec3(0, 0, 0.2 * std::sin(2 * kPi * t));
    w.omega_radps = 20 * std::cos(alpha) * (1 + kappa) / (g.R0_m - rho);
    if (i == n / 2) w.omega_radps = std::nan("");
    if (i == n / 2 + 1) w.carrier.centre_pos_E_m.x() = 1e30;
    out.push_back(w);
  }
}

// A 400 kg corner with the vertical DOF dropped from 50 mm at 1.5 m/s, then braked to rest and
// held: flight, touchdown, low-speed blend, standstill hold. Records the tyre's inputs.
bool DropStop(const Model& m, const TireConfig& cfg, Dt dt, std::vector<WheelInput>& out,
              std::string& error) {
  Corner c;
  CornerParams p;
  p.vertical_dof = true;
  p.mass_kg = 400;
  p.spin_inertia_kgm2 = 1;
  if (c.Configure(m, cfg, p, dt) != Status::kOk) {
    error = "Corner::Configure failed";
    return false;
  }
  const ModelGeometry g = Geometry(m);
  const double dt_s = static_cast<double>(dt.ns) * 1e-9;
  c.Reset(1.5 / g.R0_m, g.R0_m + 0.05, 0);
  double x_m = 0, vx_mps = 1.5;
  const int n = static_cast<int>(std::llround(0.5 / dt_s));
  for (int i = 0; i < n; ++i) {
    CornerInput in;
    in.wheel.carrier.centre_pos_E_m = Vec3(x_m, 0, 0);
    in.wheel.carrier.centre_vel_E_mps = Vec3(vx_mps, 0.05, 0);
    in.brake_torque_Nm = i * dt_s > 0.15 ? 1500 : 0;
    if (c.Step(in) == StepStatus::kUnconfigured) {
      error = "Corner not configured";
      return false;
    }
    const CornerOutput& o = c.output();  // a rejected step is recorded as such (its health)
    out.push_back(o.tire_input);
    vx_mps += dt_s * o.tire.centre.F_E_N.x() / 400;
    x_m += dt_s * vx_mps;
  }
  return true;
}

}  // namespace

std::string HexDouble(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%a", v);
  return buf;
}

std::vector<std::string> ReplayScenarioNames() { return {"manoeuvre", "drop_stop"}; }

bool RecordScenario(const std::string& name, const std::string& tyre_spec, Dt dt,
                    ReplayRecording& out, std::string& error) {
  LoadedTyre tyre;
  if (!LoadTyre(tyre_spec, ModelKind::kNone, tyre, error)) return false;
  out = ReplayRecording{};
  out.header.tyre = tyre_spec;
  out.header.scenario = name;
  out.header.dt = dt;
  if (name == "manoeuvre") {
    Manoeuvre(tyre.model, dt, out.inputs);
    return true;
  }
  if (name == "drop_stop") {
    // The Corner's tyre computes dF_x/domega; the log's re-run does the same.
    out.header.config.diagnostics |= kDiagSpinLinearisation;
    return DropStop(tyre.model, out.header.config, dt, out.inputs, error);
  }
  error = "unknown scenario '" + name + "'";
  return false;
}

bool FormatLog(const ReplayRecording& rec, std::string& text, std::string& error) {
  LoadedTyre tyre;
  Tire tire;
  if (!LoadTyre(rec.header.tyre, ModelKind::kNone, tyre, error) ||
      !MakeTire(rec.header, tyre.model, tire, error))
    return false;
  std::string s;
  s += "# rtire replay log (docs/runtime.md, \"Replay log\"); doubles are C99 hex floats (%a)\n";
  s += "rtire-replay " + std::to_string(kReplayFormatVersion) + "\n";
  s += "tyre " + rec.header.tyre + "\n";
  s += "scenario " + rec.header.scenario + "\n";
  s += "dt_ns " + std::to_string(rec.header.dt.ns) + "\n";
  s += ConfigLine(rec.header.config) + "\n";
  s += "columns";
  for (const char* c : replay::kInputColumns) s += std::string(" ") + c;
  for (const char* c : replay::kOutputColumns) s += std::string(" ") + c;
  s += "\n";
  std::vector<double> v;
  StepOutput o;
  for (const WheelInput& in : rec.inputs) {
    v.clear();
    AppendInputs(in, v);
    (void)tire.Step(in, o);  // configured above; the health column records a rejection
    s += "r";
    for (const double x : v) s += " " + HexDouble(x);
    for (const std::string& f : OutputFields(o, tire.diagnostics(), tire.state())) s += " " + f;
    s += "\n";
  }
  s += "end " + std::to_string(rec.inputs.size()) + "\n";
  text = std::move(s);
  return true;
}

bool CheckLog(const std::string& text, ReplayCheck& result, std::string& error) {
  LoadedTyre tyre;
  const TyreResolver load = [&tyre](const std::string& spec, std::string& why) -> const Model* {
    return LoadTyre(spec, ModelKind::kNone, tyre, why) ? &tyre.model : nullptr;
  };
  return CheckLog(text, load, result, error);
}

bool CheckLog(const std::string& text, const TyreResolver& resolve, ReplayCheck& result,
              std::string& error) {
  result = ReplayCheck{};
  replay::Lines lines(text);
  replay::Header h;
  replay::LogError e;
  if (!replay::ReadHeader(lines, h, e)) {
    error = LogErrorText(e);
    return false;
  }
  const std::string where = "line " + std::to_string(lines.number()) + ": ";
  ReplayHeader header;
  header.dt = h.dt;
  header.config = h.config;
  const Model* model = resolve(std::string(h.tyre), error);
  Tire tire;
  if (model == nullptr || !MakeTire(header, *model, tire, error)) {
    error = where + error;
    return false;
  }
  StepOutput o;
  double got[replay::kOutputs], want[replay::kOutputs];
  const auto check_row = [&](const WheelInput& in, std::string_view, replay::Words& words) {
    if (!replay::ParseOutputs(words, want, e)) return false;
    (void)tire.Step(in, o);  // configured above; the health is compared as a column
    replay::OutputValues(o, tire.diagnostics(), tire.state(), got);
    ++result.rows;
    const std::size_t differs = FirstDifference(want, got);
    if (differs == replay::kOutputs) return true;
    if (result.mismatches++ == 0)
      result.first = "row " + std::to_string(result.rows) + " (line " + std::to_string(lines.number()) + ") column " +
                     replay::kOutputColumns[differs] + ": log " + FieldText(differs, want[differs]) + ", run " +
                     FieldText(differs, got[differs]);
    return true;
  };
  std::uint32_t rows = 0;
  if (!replay::ReadRows(lines, check_row, rows, e)) {
    error = LogErrorText(e);
    return false;
  }
  return true;
}

}  // namespace rtire::tools
