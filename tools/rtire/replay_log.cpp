// Replay log format v1 (docs/runtime.md). Line-oriented text:
//   rtire-replay 1
//   tyre <spec>            path or builtin:NAME
//   scenario <name>
//   dt_ns <integer>
//   config <key> <value> ...   every TireConfig field the runtime reads (hex floats)
//   columns <name> ...     names of the row fields after the leading "r"
//   r <field> ...          one per step: inputs | outputs | state, space separated
//   end <rows>
// Lines starting with '#' are comments.
#include "rtire/replay_log.h"

#include <charconv>
#include <system_error>
#include <cmath>

#include <Eigen/Geometry>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include "rtire/corner.h"
#include "rtire/tyre_source.h"

namespace rtire::tools {
namespace {

constexpr double kPi = 3.141592653589793;

const char* const kInputColumns[] = {
    "in.px_m", "in.py_m", "in.pz_m", "in.vx_mps", "in.vy_mps", "in.vz_mps",
    "in.R00", "in.R01", "in.R02", "in.R10", "in.R11", "in.R12", "in.R20", "in.R21", "in.R22",
    "in.wx_radps", "in.wy_radps", "in.wz_radps", "in.omega_radps", "in.p_pa", "in.road_given",
    "in.road_px_m", "in.road_py_m", "in.road_pz_m", "in.road_nx", "in.road_ny", "in.road_nz",
    "in.road_vx_mps", "in.road_vy_mps", "in.road_vz_mps", "in.road_mu"};
constexpr std::size_t kNumInputs = sizeof(kInputColumns) / sizeof(kInputColumns[0]);

const char* const kOutputColumns[] = {
    "out.health", "out.Fx_N", "out.Fy_N", "out.Fz_N", "out.Mx_Nm", "out.My_Nm", "out.Mz_Nm",
    "out.Fcx_N", "out.Fcy_N", "out.Fcz_N", "out.Mcx_Nm", "out.Mcy_Nm", "out.Mcz_Nm",
    "out.Px_m", "out.Py_m", "out.Pz_m", "out.rho_m", "out.rho_dot_mps", "out.Rl_m", "out.Re_m",
    "out.gamma_rad", "out.vx_mps", "out.vy_mps", "out.vsx_mps", "out.vsy_mps", "out.kappa",
    "out.alpha_rad", "out.phit_1pm", "out.kappa_t", "out.alpha_t_rad", "out.w_low",
    "out.k_low_Nspm", "out.dFx_domega_Nsprad",
    "state.tick", "state.u_m", "state.v_m", "state.in_contact"};
constexpr std::size_t kNumOutputs = sizeof(kOutputColumns) / sizeof(kOutputColumns[0]);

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

WheelInput InputsFrom(const std::vector<double>& v) {
  WheelInput in;
  std::size_t k = 0;
  CarrierMotion& c = in.carrier;
  for (int i = 0; i < 3; ++i) c.centre_pos_E_m[i] = v[k++];
  for (int i = 0; i < 3; ++i) c.centre_vel_E_mps[i] = v[k++];
  for (int r = 0; r < 3; ++r)
    for (int j = 0; j < 3; ++j) c.R_EC(r, j) = v[k++];
  for (int i = 0; i < 3; ++i) c.carrier_angvel_E_radps[i] = v[k++];
  in.omega_radps = v[k++];
  in.p_pa = v[k++];
  in.road_given = v[k++] > 0.5;
  for (int i = 0; i < 3; ++i) in.road.point_E_m[i] = v[k++];
  for (int i = 0; i < 3; ++i) in.road.normal_E[i] = v[k++];
  for (int i = 0; i < 3; ++i) in.road.velocity_E_mps[i] = v[k++];
  in.road.mu_scale = v[k++];
  return in;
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

bool ParseDouble(const std::string& s, double& v) {
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end != s.c_str() && *end == '\0';
}

// A whole token as a decimal integer (from_chars: no locale, no silent 0 on garbage, no overflow).
bool ParseInt64(const std::string& s, std::int64_t& v) {
  const char* end = s.data() + s.size();
  const std::from_chars_result r = std::from_chars(s.data(), end, v);
  return r.ec == std::errc() && r.ptr == end;
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream is(line);
  std::string w;
  while (is >> w) out.push_back(w);
  return out;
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

void SetDiagnostic(TireConfig& c, Diagnostics group, bool on) {
  c.diagnostics = on ? c.diagnostics | group : c.diagnostics & ~std::uint32_t{group};
}

bool ParseConfig(const std::vector<std::string>& w, TireConfig& c, std::string& error) {
  if (w.size() % 2 == 0) {
    error = "config expects KEY VALUE pairs; " + w.back() + " has no value";
    return false;
  }
  for (std::size_t i = 1; i + 1 < w.size(); i += 2) {
    const std::string& k = w[i];
    double v = 0;
    if (!ParseDouble(w[i + 1], v)) {
      error = "config value of " + k + " is not a number: " + w[i + 1];
      return false;
    }
    if (k == "shape") c.shape = v > 0.5 ? ContactShape::kToroidal : ContactShape::kDisc;
    else if (k == "crown_radius_m") c.crown_radius_m = v;
    else if (k == "transient") c.transient = v > 0.5;
    else if (k == "continuous_touchdown") c.continuous_touchdown = v > 0.5;
    else if (k == "v_low_mps") c.v_low_mps = v;
    else if (k == "lowspeed_zeta") c.lowspeed_zeta = v;
    else if (k == "lowspeed_damping_Nspm") c.lowspeed_damping_Nspm = v;
    else if (k == "v_eps_mps") c.v_eps_mps = v;
    else if (k == "gravity_mps2") c.gravity_mps2 = v;
    else if (k == "road_height_m") c.road.height_m = v;
    else if (k == "road_grade_rad") c.road.grade_rad = v;
    else if (k == "road_heading_rad") c.road.heading_rad = v;
    else if (k == "road_mu") c.road.mu_scale = v;
    else if (k == "linearise_spin") SetDiagnostic(c, kDiagSpinLinearisation, v > 0.5);
    else if (k == "law_extras") SetDiagnostic(c, kDiagLawExtras, v > 0.5);
    else {
      error = "unknown config key " + k;
      return false;
    }
  }
  return true;
}

// The log records the contact and slip diagnostics (kOutputColumns), whatever the header asks.
bool MakeTire(const ReplayHeader& h, const Model& model, Tire& tire, std::string& error) {
  TireConfig cfg = h.config;
  cfg.diagnostics |= kDiagContact | kDiagSlips;
  const Status s = tire.Configure(model, cfg, h.dt);
  if (s != Status::kOk) {
    error = std::string("Tire::Configure failed: ") + ToString(s);
    return false;
  }
  return true;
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
  for (const char* c : kInputColumns) s += std::string(" ") + c;
  for (const char* c : kOutputColumns) s += std::string(" ") + c;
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
  std::istringstream is(text);
  std::string line;
  ReplayHeader h;
  bool have_version = false, have_columns = false, ended = false;
  Tire tire;
  StepOutput o;
  std::size_t line_no = 0;
  while (std::getline(is, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> w = Split(line);
    if (w.empty()) continue;  // blanks only (spaces, tabs, a CR)
    const std::string where = "line " + std::to_string(line_no) + ": ";
    if (w[0] == "rtire-replay") {
      if (w.size() != 2 || w[1] != std::to_string(kReplayFormatVersion)) {
        error = where + "unsupported log format version";
        return false;
      }
      have_version = true;
    } else if (w[0] == "tyre" && w.size() == 2) {
      h.tyre = w[1];
    } else if (w[0] == "scenario" && w.size() == 2) {
      h.scenario = w[1];
    } else if (w[0] == "dt_ns" && w.size() == 2) {
      if (!ParseInt64(w[1], h.dt.ns)) {
        error = where + "dt_ns is not an integer: " + w[1];
        return false;
      }
    } else if (w[0] == "config") {
      if (!ParseConfig(w, h.config, error)) {
        error = where + error;
        return false;
      }
    } else if (w[0] == "columns") {
      if (w.size() != 1 + kNumInputs + kNumOutputs) {
        error = where + "expected " + std::to_string(kNumInputs + kNumOutputs) + " columns";
        return false;
      }
      if (!have_version) {
        error = where + "missing rtire-replay line";
        return false;
      }
      const Model* model = resolve(h.tyre, error);
      if (model == nullptr || !MakeTire(h, *model, tire, error)) {
        error = where + error;
        return false;
      }
      have_columns = true;
    } else if (w[0] == "r") {
      if (!have_columns || w.size() != 1 + kNumInputs + kNumOutputs) {
        error = where + "row before the columns line or with the wrong field count";
        return false;
      }
      std::vector<double> v(kNumInputs);
      for (std::size_t i = 0; i < kNumInputs; ++i) {
        if (!ParseDouble(w[1 + i], v[i])) {
          error = where + "not a number in " + kInputColumns[i] + ": " + w[1 + i];
          return false;
        }
      }
      (void)tire.Step(InputsFrom(v), o);  // configured above; health compared as a column
      const std::vector<std::string> got = OutputFields(o, tire.diagnostics(), tire.state());
      bool row_ok = true;
      for (std::size_t i = 0; i < kNumOutputs; ++i) {
        if (got[i] != w[1 + kNumInputs + i]) {
          if (row_ok && result.mismatches == 0)
            result.first = "row " + std::to_string(result.rows + 1) + " (line " + std::to_string(line_no) +
                           ") column " + kOutputColumns[i] + ": log " + w[1 + kNumInputs + i] +
                           ", run " + got[i];
          row_ok = false;
        }
      }
      if (!row_ok) ++result.mismatches;
      ++result.rows;
    } else if (w[0] == "end" && w.size() == 2) {
      if (std::to_string(result.rows) != w[1]) {
        error = where + "end count " + w[1] + " but " + std::to_string(result.rows) + " rows";
        return false;
      }
      ended = true;
    } else {
      error = where + "unknown line '" + w[0] + "'";
      return false;
    }
  }
  if (!ended) {
    error = "log has no end line (truncated?)";
    return false;
  }
  return true;
}

}  // namespace rtire::tools
