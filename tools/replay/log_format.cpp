#include "replay/log_format.h"

#include "replay/hex_float.h"

namespace rtire::replay {

const char* const kInputColumns[kInputs] = {
    "in.px_m", "in.py_m", "in.pz_m", "in.vx_mps", "in.vy_mps", "in.vz_mps",
    "in.R00", "in.R01", "in.R02", "in.R10", "in.R11", "in.R12", "in.R20", "in.R21", "in.R22",
    "in.wx_radps", "in.wy_radps", "in.wz_radps", "in.omega_radps", "in.p_pa", "in.road_given",
    "in.road_px_m", "in.road_py_m", "in.road_pz_m", "in.road_nx", "in.road_ny", "in.road_nz",
    "in.road_vx_mps", "in.road_vy_mps", "in.road_vz_mps", "in.road_mu"};

const char* const kOutputColumns[kOutputs] = {
    "out.health", "out.Fx_N", "out.Fy_N", "out.Fz_N", "out.Mx_Nm", "out.My_Nm", "out.Mz_Nm",
    "out.Fcx_N", "out.Fcy_N", "out.Fcz_N", "out.Mcx_Nm", "out.Mcy_Nm", "out.Mcz_Nm",
    "out.Px_m", "out.Py_m", "out.Pz_m", "out.rho_m", "out.rho_dot_mps", "out.Rl_m", "out.Re_m",
    "out.gamma_rad", "out.vx_mps", "out.vy_mps", "out.vsx_mps", "out.vsy_mps", "out.kappa",
    "out.alpha_rad", "out.phit_1pm", "out.kappa_t", "out.alpha_t_rad", "out.w_low",
    "out.k_low_Nspm", "out.dFx_domega_Nsprad",
    "state.tick", "state.u_m", "state.v_m", "state.in_contact"};

namespace {

bool IsBlank(char c) noexcept { return c == ' ' || c == '\t' || c == '\r'; }

bool Fail(LogError& error, const char* text, std::string_view subject = {}, const char* suffix = "") noexcept {
  error.text = text;
  error.subject = subject;
  error.suffix = suffix;
  return false;
}

bool ParseFlag(std::string_view w, bool& flag) noexcept {
  std::uint64_t v = 0;
  if (!ParseUnsigned(w, v) || v > 1) return false;
  flag = v == 1;
  return true;
}

// A diagnostic group's flag (the log keeps the TireConfig flags linearise_spin and law_extras).
bool ParseDiagnostic(std::string_view w, Diagnostics group, TireConfig& c) noexcept {
  bool on = false;
  if (!ParseFlag(w, on)) return false;
  c.diagnostics = on ? c.diagnostics | group : c.diagnostics & ~std::uint32_t{group};
  return true;
}

bool ParseReal(std::string_view w, Real& r) noexcept {
  double v = 0;
  if (!ParseHexDouble(w, v)) return false;
  r = static_cast<Real>(v);
  return true;
}

// The field of TireConfig a "config" key names; false if none.
bool ParseConfigValue(std::string_view key, std::string_view value, TireConfig& c, bool& known) noexcept {
  known = true;
  if (key == "shape") {
    bool toroidal = false;
    const bool ok = ParseFlag(value, toroidal);
    c.shape = toroidal ? ContactShape::kToroidal : ContactShape::kDisc;
    return ok;
  }
  if (key == "crown_radius_m") return ParseReal(value, c.crown_radius_m);
  if (key == "transient") return ParseFlag(value, c.transient);
  if (key == "continuous_touchdown") return ParseFlag(value, c.continuous_touchdown);
  if (key == "v_low_mps") return ParseReal(value, c.v_low_mps);
  if (key == "lowspeed_zeta") return ParseReal(value, c.lowspeed_zeta);
  if (key == "lowspeed_damping_Nspm") return ParseReal(value, c.lowspeed_damping_Nspm);
  if (key == "v_eps_mps") return ParseReal(value, c.v_eps_mps);
  if (key == "gravity_mps2") return ParseReal(value, c.gravity_mps2);
  if (key == "road_height_m") return ParseReal(value, c.road.height_m);
  if (key == "road_grade_rad") return ParseReal(value, c.road.grade_rad);
  if (key == "road_heading_rad") return ParseReal(value, c.road.heading_rad);
  if (key == "road_mu") return ParseReal(value, c.road.mu_scale);
  if (key == "linearise_spin") return ParseDiagnostic(value, kDiagSpinLinearisation, c);
  if (key == "law_extras") return ParseDiagnostic(value, kDiagLawExtras, c);
  known = false;
  return false;
}

// The "config" line's KEY VALUE pairs (replay_log.cpp writes every TireConfig field).
bool ParseConfig(Words& words, TireConfig& c, LogError& error) noexcept {
  std::string_view key, value;
  while (words.Next(key)) {
    if (!words.Next(value)) return Fail(error, "config expects KEY VALUE pairs; ", key, " has no value");
    bool known = false;
    if (ParseConfigValue(key, value, c, known)) continue;
    if (!known) return Fail(error, "unknown config key ", key);
    return Fail(error, "config value of a key is not a hex float or a 0/1 flag: ", value);
  }
  return true;
}

// The one argument of a header line; false if there is none or more than one.
bool OneArgument(Words& words, std::string_view& arg) noexcept {
  std::string_view extra;
  return words.Next(arg) && !words.Next(extra);
}

// One header line before "columns"; sets `done` at the columns line.
bool ReadHeaderLine(std::string_view word, Words& words, Header& h, bool& have_version, bool& done,
                    LogError& error) noexcept {
  std::string_view arg;
  if (word == "rtire-replay") {
    if (!OneArgument(words, arg) || arg != "1") return Fail(error, "unsupported log format version");
    have_version = true;
  } else if (word == "tyre" && OneArgument(words, arg)) {
    h.tyre = arg;
  } else if (word == "scenario" && OneArgument(words, arg)) {
    h.scenario = arg;
  } else if (word == "dt_ns" && OneArgument(words, arg)) {
    std::uint64_t ns = 0;
    if (!ParseUnsigned(arg, ns) || ns > static_cast<std::uint64_t>(INT64_MAX))
      return Fail(error, "dt_ns is not an integer: ", arg);
    h.dt.ns = static_cast<std::int64_t>(ns);
  } else if (word == "config") {
    return ParseConfig(words, h.config, error);
  } else if (word == "columns") {
    std::size_t n = 0;
    while (words.Next(arg)) ++n;
    if (n != kInputs + kOutputs) return Fail(error, "expected 68 columns");
    if (!have_version) return Fail(error, "missing rtire-replay line");
    done = true;
  } else {
    return Fail(error, "unknown line ", word);
  }
  return true;
}

}  // namespace

bool Words::Next(std::string_view& word) noexcept {
  while (!rest_.empty() && IsBlank(rest_.front())) rest_.remove_prefix(1);
  if (rest_.empty()) return false;
  std::size_t n = 0;
  while (n < rest_.size() && !IsBlank(rest_[n])) ++n;
  word = rest_.substr(0, n);
  rest_.remove_prefix(n);
  return true;
}

bool Lines::Next(std::string_view& line) noexcept {
  if (rest_.empty()) return false;
  const std::size_t n = rest_.find('\n');
  line = rest_.substr(0, n);
  rest_.remove_prefix(n == std::string_view::npos ? rest_.size() : n + 1);
  ++number_;
  return true;
}

bool ReadHeader(Lines& lines, Header& h, LogError& error) noexcept {
  h = Header{};
  bool have_version = false, done = false;
  std::string_view line, word;
  while (lines.Next(line)) {
    if (!line.empty() && line[0] == '#') continue;
    Words words(line);
    if (!words.Next(word)) continue;
    if (!ReadHeaderLine(word, words, h, have_version, done, error)) {
      error.line = lines.number();
      return false;
    }
    if (done) return true;
  }
  error = LogError{"log has no end line (truncated?)", {}, "", 0};
  return false;
}

bool ParseInputs(Words& words, WheelInput& in, LogError& error) noexcept {
  double v[kInputs];
  std::string_view w;
  for (std::size_t i = 0; i < kInputs; ++i) {
    if (!words.Next(w)) return Fail(error, "row with the wrong field count");
    if (!ParseHexDouble(w, v[i])) return Fail(error, "not a hex float in ", kInputColumns[i]);
  }
  std::size_t k = 0;
  const auto next = [&v, &k] { return static_cast<Real>(v[k++]); };
  in = WheelInput{};
  CarrierMotion& c = in.carrier;
  for (int i = 0; i < 3; ++i) c.centre_pos_E_m[i] = next();
  for (int i = 0; i < 3; ++i) c.centre_vel_E_mps[i] = next();
  for (int r = 0; r < 3; ++r)
    for (int j = 0; j < 3; ++j) c.R_EC(r, j) = next();
  for (int i = 0; i < 3; ++i) c.carrier_angvel_E_radps[i] = next();
  in.omega_radps = next();
  in.p_pa = next();
  in.road_given = v[k++] > 0.5;
  for (int i = 0; i < 3; ++i) in.road.point_E_m[i] = next();
  for (int i = 0; i < 3; ++i) in.road.normal_E[i] = next();
  for (int i = 0; i < 3; ++i) in.road.velocity_E_mps[i] = next();
  in.road.mu_scale = next();
  return true;
}

bool IsIntegerColumn(std::size_t i) noexcept { return i == 0 || i == 33 || i == 36; }

bool ParseOutputs(Words& words, double (&values)[kOutputs], LogError& error) noexcept {
  std::string_view w;
  for (std::size_t i = 0; i < kOutputs; ++i) {
    if (!words.Next(w)) return Fail(error, "row with the wrong field count");
    std::uint64_t u = 0;
    const bool ok = IsIntegerColumn(i) ? ParseUnsigned(w, u) : ParseHexDouble(w, values[i]);
    if (!ok) return Fail(error, "malformed output field ", kOutputColumns[i]);
    if (IsIntegerColumn(i)) values[i] = static_cast<double>(u);
  }
  if (words.Next(w)) return Fail(error, "row with the wrong field count");
  return true;
}

void OutputValues(const StepOutput& o, const StepDiagnostics& d, const TireState& s,
                  double (&v)[kOutputs]) noexcept {
  std::size_t k = 0;
  v[k++] = static_cast<double>(o.health.bits);
  const ContactWrench& c = o.contact;
  for (const Real x : {c.Fx_N, c.Fy_N, c.Fz_N, c.Mx_Nm, c.My_Nm, c.Mz_Nm}) v[k++] = static_cast<double>(x);
  for (int i = 0; i < 3; ++i) v[k++] = static_cast<double>(o.centre.F_E_N[i]);
  for (int i = 0; i < 3; ++i) v[k++] = static_cast<double>(o.centre.M_E_Nm[i]);
  for (int i = 0; i < 3; ++i) v[k++] = static_cast<double>(d.P_E_m[i]);
  for (const Real x : {d.rho_m, d.rho_dot_mps, o.Rl_m, o.Re_m, d.gamma_rad, d.vx_mps, d.vy_mps,
                       d.vsx_mps, d.vsy_mps, d.kappa, d.alpha_rad, d.phit_1pm, d.kappa_t,
                       d.alpha_t_rad, d.low_speed_weight, d.k_low_Nspm, d.dFx_domega_Nsprad})
    v[k++] = static_cast<double>(x);
  v[k++] = static_cast<double>(s.tick);
  v[k++] = static_cast<double>(s.defl.u_m);
  v[k++] = static_cast<double>(s.defl.v_m);
  v[k++] = static_cast<double>(s.in_contact);
}

namespace detail {

BodyLine ReadBodyLine(std::string_view line, Words& words, WheelInput& in, std::string_view& inputs_text,
                      std::uint32_t rows, LogError& error) noexcept {
  std::string_view word;
  if ((!line.empty() && line[0] == '#') || !words.Next(word)) return BodyLine::kSkip;
  if (word == "end") {
    std::uint64_t n = 0;
    std::string_view count;
    if (!OneArgument(words, count) || !ParseUnsigned(count, n) || n != rows) {
      Fail(error, "end count differs from the rows: end ", count);
      return BodyLine::kError;
    }
    return BodyLine::kEnd;
  }
  if (word != "r") {
    Fail(error, "unknown line ", word);
    return BodyLine::kError;
  }
  std::string_view start = words.rest();
  while (!start.empty() && IsBlank(start.front())) start.remove_prefix(1);
  if (!ParseInputs(words, in, error)) return BodyLine::kError;
  inputs_text = start.substr(0, start.size() - words.rest().size());
  return BodyLine::kRow;
}

}  // namespace detail
}  // namespace rtire::replay
