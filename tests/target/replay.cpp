#include "replay.h"

#include <cstring>

#include "harness.h"
#include "hexfloat.h"
#include "step.h"
#include "rtire/law_load.h"

namespace rtire::target {
namespace {

// Words of a line, split on spaces.
class Words {
 public:
  explicit Words(std::string_view line) noexcept : rest_(line) {}
  bool Next(std::string_view& word) noexcept {
    while (!rest_.empty() && rest_.front() == ' ') rest_.remove_prefix(1);
    if (rest_.empty()) return false;
    const std::size_t n = rest_.find(' ');
    word = rest_.substr(0, n);
    rest_.remove_prefix(n == std::string_view::npos ? rest_.size() : n);
    return true;
  }
  std::string_view rest() const noexcept { return rest_; }

 private:
  std::string_view rest_;
};

// Lines of a text ('\n' ends, '\r' dropped), with their 1-based numbers.
class Lines {
 public:
  explicit Lines(std::string_view text) noexcept : rest_(text) {}
  bool Next(std::string_view& line) noexcept {
    if (rest_.empty()) return false;
    const std::size_t n = rest_.find('\n');
    line = rest_.substr(0, n);
    rest_.remove_prefix(n == std::string_view::npos ? rest_.size() : n + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++number_;
    return true;
  }
  std::uint32_t number() const noexcept { return number_; }

 private:
  std::string_view rest_;
  std::uint32_t number_ = 0;
};

bool ParseFlag(std::string_view w, bool& flag) noexcept {
  std::uint64_t v = 0;
  if (!ParseUnsigned(w, v) || v > 1) return false;
  flag = v == 1;
  return true;
}

// A 0/1 flag that switches one diagnostic group (tire.h Diagnostics) in `groups`.
bool ParseDiagnostic(std::string_view w, Diagnostics group, std::uint32_t& groups) noexcept {
  bool on = false;
  if (!ParseFlag(w, on)) return false;
  groups = on ? groups | group : groups & ~std::uint32_t{group};
  return true;
}

bool ParseReal(std::string_view w, Real& r) noexcept {
  double v = 0;
  if (!ParseHexDouble(w, v)) return false;
  r = static_cast<Real>(v);
  return true;
}

// The "config" line: every TireConfig field the log records (replay_log.cpp ConfigLine).
bool ParseConfig(Words& words, TireConfig& c) noexcept {
  std::string_view key, value;
  while (words.Next(key)) {
    if (!words.Next(value)) return false;
    bool ok = false;
    if (key == "shape") {
      bool toroidal = false;
      ok = ParseFlag(value, toroidal);
      c.shape = toroidal ? ContactShape::kToroidal : ContactShape::kDisc;
    } else if (key == "crown_radius_m") ok = ParseReal(value, c.crown_radius_m);
    else if (key == "transient") ok = ParseFlag(value, c.transient);
    else if (key == "continuous_touchdown") ok = ParseFlag(value, c.continuous_touchdown);
    else if (key == "v_low_mps") ok = ParseReal(value, c.v_low_mps);
    else if (key == "lowspeed_zeta") ok = ParseReal(value, c.lowspeed_zeta);
    else if (key == "lowspeed_damping_Nspm") ok = ParseReal(value, c.lowspeed_damping_Nspm);
    else if (key == "v_eps_mps") ok = ParseReal(value, c.v_eps_mps);
    else if (key == "gravity_mps2") ok = ParseReal(value, c.gravity_mps2);
    else if (key == "road_height_m") ok = ParseReal(value, c.road.height_m);
    else if (key == "road_grade_rad") ok = ParseReal(value, c.road.grade_rad);
    else if (key == "road_heading_rad") ok = ParseReal(value, c.road.heading_rad);
    else if (key == "road_mu") ok = ParseReal(value, c.road.mu_scale);
    else if (key == "linearise_spin") ok = ParseDiagnostic(value, kDiagSpinLinearisation, c.diagnostics);
    else if (key == "law_extras") ok = ParseDiagnostic(value, kDiagLawExtras, c.diagnostics);
    if (!ok) return false;
  }
  return true;
}

// The 31 input columns (replay_log.cpp InputsFrom), as the host parses them: double, then Real.
bool ParseInputs(Words& words, WheelInput& in) noexcept {
  double v[kLogInputs];
  std::string_view w;
  for (double& x : v)
    if (!words.Next(w) || !ParseHexDouble(w, x)) return false;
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

// Output columns written as decimal integers: health, state.tick, state.in_contact.
bool IsIntegerColumn(std::size_t i) noexcept { return i == 0 || i == 33 || i == 36; }

bool ParseOutput(std::string_view w, std::size_t column, double& v) noexcept {
  if (!IsIntegerColumn(column)) return ParseHexDouble(w, v);
  std::uint64_t u = 0;
  if (!ParseUnsigned(w, u)) return false;
  v = static_cast<double>(u);
  return true;
}

struct Header {
  TireConfig config{};
  Dt dt{};
  std::string_view tyre;
  bool have_version = false;
};

// Reads header lines up to and including "columns"; configures ws.tire.
bool ReadHeader(Lines& lines, TyreTextLookup tyres, ReplayWorkspace& ws, const char*& error,
                LogSetup* setup = nullptr) noexcept {
  Header h;
  std::string_view line, word;
  while (lines.Next(line)) {
    if (line.empty() || line[0] == '#') continue;
    Words words(line);
    if (!words.Next(word)) continue;
    std::string_view arg;
    if (word == "rtire-replay") {
      h.have_version = words.Next(arg) && arg == "1";
      if (!h.have_version) return (error = "unsupported log format version"), false;
    } else if (word == "tyre" && words.Next(arg)) {
      h.tyre = arg;
    } else if (word == "scenario") {
    } else if (word == "dt_ns" && words.Next(arg)) {
      std::uint64_t ns = 0;
      if (!ParseUnsigned(arg, ns)) return (error = "bad dt_ns"), false;
      h.dt.ns = static_cast<std::int64_t>(ns);
    } else if (word == "config") {
      if (!ParseConfig(words, h.config)) return (error = "bad config line"), false;
    } else if (word == "columns") {
      std::size_t n = 0;
      while (words.Next(arg)) ++n;
      if (n != kLogInputs + kLogOutputs) return (error = "wrong column count"), false;
      if (!h.have_version) return (error = "missing rtire-replay line"), false;
      const std::string_view prefix = "builtin:";
      if (h.tyre.substr(0, prefix.size()) != prefix) return (error = "tyre is not builtin:NAME"), false;
      if (!ws.model_given) {
        const char* text = tyres(h.tyre.substr(prefix.size()));
        if (text == nullptr) return (error = "tyre not built in"), false;
        if (!LoadTyreText(text, ws, error)) return false;
      }
      TireConfig cfg = h.config;
      cfg.diagnostics |= kDiagContact | kDiagSlips;  // the log's columns
      if (ws.tire.Configure(ws.model, cfg, h.dt) != Status::kOk)
        return (error = "Tire::Configure failed"), false;
      if (setup != nullptr) *setup = LogSetup{h.config, h.dt};  // as the log's header gives it
      return true;
    } else {
      return (error = "unknown header line"), false;
    }
  }
  error = "no columns line";
  return false;
}

}  // namespace

bool LoadTyreText(const char* text, ReplayWorkspace& ws, const char*& error) noexcept {
  const tir::ParseError pe = ws.doc.Parse(text);
  if (pe.status != Status::kOk) return (error = pe.message), false;
  LoadError le;
  if (LoadModel(ws.doc, ws.model, le) != Status::kOk) return (error = le.message), false;
  return true;
}

void OutputValues(const StepOutput& o, const StepDiagnostics& d, const TireState& s,
                  double (&v)[kLogOutputs]) noexcept {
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

bool Replay(std::string_view log, TyreTextLookup tyres, ReplayWorkspace& ws, ReplayResult& r,
            bool compare, RowCallback callback, void* context) noexcept {
  r = ReplayResult{};
  Lines lines(log);
  if (!ReadHeader(lines, tyres, ws, r.error)) {
    r.error_line = lines.number();
    return false;
  }
  std::string_view line, word;
  WheelInput in;
  double got[kLogOutputs];
  while (lines.Next(line)) {
    if (line.empty() || line[0] == '#') continue;
    Words words(line);
    words.Next(word);
    if (word == "end") {
      std::uint64_t n = 0;
      if (!words.Next(word) || !ParseUnsigned(word, n) || n != r.rows) {
        r.error = "end count differs from the rows";
        r.error_line = lines.number();
        return false;
      }
      return true;
    }
    std::string_view inputs_start = words.rest();
    while (!inputs_start.empty() && inputs_start.front() == ' ') inputs_start.remove_prefix(1);
    if (word != "r" || !ParseInputs(words, in)) {
      r.error = "malformed row";
      r.error_line = lines.number();
      return false;
    }
    const std::string_view inputs_text =
        inputs_start.substr(0, inputs_start.size() - words.rest().size());
    static_cast<void>(StepTire(ws.tire, in, ws.out, ws.diag));  // the health column records a rejection
    ++r.rows;
    if (callback != nullptr) callback(context, inputs_text, ws.out, ws.diag, ws.tire.state());
    if (!compare) continue;
    OutputValues(ws.out, ws.diag, ws.tire.state(), got);
    bool row_ok = true;
    for (std::size_t i = 0; i < kLogOutputs; ++i) {
      double want = 0;
      if (!words.Next(word) || !ParseOutput(word, i, want)) {
        r.error = "malformed output field";
        r.error_line = lines.number();
        return false;
      }
      if (Bits(want) != Bits(got[i]) && row_ok) {
        row_ok = false;
        if (r.mismatches == 0) {
          r.first_row = r.rows;
          r.first_column = i;
          r.first_log_bits = Bits(want);
          r.first_run_bits = Bits(got[i]);
        }
      }
    }
    if (!row_ok) ++r.mismatches;
  }
  r.error = "log has no end line (truncated?)";
  r.error_line = lines.number();
  return false;
}

bool LoadInputs(std::string_view log, TyreTextLookup tyres, ReplayWorkspace& ws, WheelInput* inputs,
                std::size_t capacity, std::size_t& count, const char*& error,
                LogSetup* setup) noexcept {
  count = 0;
  Lines lines(log);
  if (!ReadHeader(lines, tyres, ws, error, setup)) return false;
  std::string_view line, word;
  while (count < capacity && lines.Next(line)) {
    Words words(line);
    if (!words.Next(word) || word != "r") continue;
    if (!ParseInputs(words, inputs[count])) return (error = "malformed row"), false;
    ++count;
  }
  return true;
}

}  // namespace rtire::target
