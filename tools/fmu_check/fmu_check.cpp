// fmu_check: an FMI 2.0 co-simulation importer that checks rtire_tyre.fmu (docs/fmu.md).
//   unpacks the archive (cmake -E tar xf), checks modelDescription.xml against the FMI 2.0
//   rules, resolves every fmi2 function with dlsym, runs a manoeuvre through the FMU and the
//   same inputs through the C ABI (rtire.h, linked in) and compares every output bit for bit,
//   replays from saved and from serialized FMU states, and drives the error paths. Counts every
//   heap call of the process (tests/support/alloc_guard.cpp interposes malloc, free, operator new,
//   ... in this executable; the FMU's malloc and free, which its static libstdc++'s operator new
//   and delete call, resolve to them) from fmi2ExitInitializationMode to fmi2Terminate on every
//   built-in tyre.
// Usage: fmu_check --fmu rtire_tyre.fmu [--work DIR] [--cmake PATH] [--binary SO]
//   --binary: load this shared object instead of the archive's (the allocation probe's ctest).
// Exit status: 0 every check passed, 1 a check failed, 2 bad command line.
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "fmu_binary.h"
#include "model_description.h"
#include "rtire/rtire.h"
#include "support/alloc_guard.h"

#ifndef RTIRE_FMU_PLATFORM
#error "RTIRE_FMU_PLATFORM is set by tools/fmu_check/CMakeLists.txt"
#endif
#ifndef RTIRE_CMAKE_COMMAND
#define RTIRE_CMAKE_COMMAND "cmake"
#endif

namespace fs = std::filesystem;
using rtire::fmu_check::Fmi2Api;
using rtire::fmu_check::ModelDescription;

namespace {

// builtin:mf61_car, the FMU's default tyre: FNOMIN of data/tyres/mf61_car.tir. The inputs'
// start values put the wheel at rest at the height where it carries this load.
constexpr double kDefaultFnomin_N = 4500.0;
constexpr double kFixedStep_s = 0.001;  // the FMU's default fixed_step
constexpr int kStepsPerCall = 10;       // fixed steps per communication step
constexpr double kCommStep_s = kStepsPerCall * kFixedStep_s;
constexpr double kManoeuvreEnd_s = 5.0;

// ---- the host side: logger and memory -----------------------------------------------------------

std::vector<std::string> g_log;  // every logger message, "category: text"
long g_allocations = 0;          // allocateMemory calls
long g_live_blocks = 0;          // blocks allocated and not yet freed
long g_dostep_calls = 0;         // successful fmi2DoStep calls
long g_fixed_steps = 0;          // fixed steps they took

void Logger(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String category,
            fmi2String message, ...) {
  char text[4096];
  va_list args;
  va_start(args, message);
  std::vsnprintf(text, sizeof text, message, args);
  va_end(args);
  g_log.push_back(std::string(category != nullptr ? category : "") + ": " + text);
}

void* Allocate(std::size_t n, std::size_t size) {
  void* p = std::calloc(n, size);
  if (p != nullptr) {
    ++g_allocations;
    ++g_live_blocks;
  }
  return p;
}

void Release(void* p) {
  if (p != nullptr) --g_live_blocks;
  std::free(p);
}

const fmi2CallbackFunctions kCallbacks = {Logger, Allocate, Release, nullptr, nullptr};

bool LogHas(const std::string& text) {
  for (const std::string& m : g_log) {
    if (m.find(text) != std::string::npos) return true;
  }
  return false;
}

/// As Check's detail: the last logger message at the time Check runs (after its condition).
const char* const kLastLog = "\x01last log";

// ---- checks -------------------------------------------------------------------------------------

int g_passed = 0;
int g_failed = 0;

bool Check(bool ok, const std::string& what, std::string detail = "") {
  if (detail == kLastLog) detail = g_log.empty() ? "" : g_log.back();
  std::cout << (ok ? "ok    " : "FAIL  ") << what;
  if (!detail.empty()) std::cout << ": " << detail;
  std::cout << "\n";
  (ok ? g_passed : g_failed) += 1;
  return ok;
}

std::string Num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// ---- the manoeuvre ------------------------------------------------------------------------------

/// Wheel-centre kinematics, the FMU's inputs pos, vel, R_EC, angvel, omega in that order.
struct Kinematics {
  double pos_E_m[3];
  double vel_E_mps[3];
  double R_EC[9];
  double angvel_E_radps[3];
  double omega_radps;
};

const char* const kInputNames[] = {"pos[1]",    "pos[2]",    "pos[3]",    "vel[1]",  "vel[2]",
                                   "vel[3]",    "R_EC[1]",   "R_EC[2]",   "R_EC[3]", "R_EC[4]",
                                   "R_EC[5]",   "R_EC[6]",   "R_EC[7]",   "R_EC[8]", "R_EC[9]",
                                   "angvel[1]", "angvel[2]", "angvel[3]", "omega"};
constexpr std::size_t kInputCount = sizeof kInputNames / sizeof kInputNames[0];
static_assert(kInputCount * sizeof(double) == sizeof(Kinematics), "one name per input");

const char* const kRealOutputNames[] = {"F[1]",  "F[2]",  "F[3]",  "M[1]", "M[2]", "M[3]",
                                        "Fx",    "Fy",    "Fz",    "Mx",   "My",   "Mz",
                                        "kappa", "alpha", "gamma", "Rl",   "Re"};
constexpr std::size_t kRealOutputCount = sizeof kRealOutputNames / sizeof kRealOutputNames[0];

/// The outputs after one communication step.
struct Sample {
  double real[kRealOutputCount];
  int health;
  int rejected;
};

bool SameBits(const Sample& a, const Sample& b) {
  return std::memcmp(a.real, b.real, sizeof a.real) == 0 && a.health == b.health &&
         a.rejected == b.rejected;
}

bool Finite(const Sample& s) {
  for (double x : s.real) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

/// Roll straight at 15 m/s (0-1 s), steer left in a ramp to 0.05 rad (1-2 s), brake at
/// 6 m/s^2 with 8 % slip holding the steer (2-4.5 s), stand still (4.5-5 s). The wheel centre
/// moves along +x_E at its loaded height; the carrier turns about z_E by the steer angle.
Kinematics Manoeuvre(double t_s, double z_m) {
  constexpr double v0_mps = 15.0;
  constexpr double steer_rate_radps = 0.05;
  constexpr double decel_mps2 = 6.0;
  constexpr double brake_slip = -0.08;  // ISO kappa while braking
  constexpr double R_m = 0.305;         // rolling radius for the spin rate
  double x_m = 0;
  double v_mps = 0;
  double delta_rad = 0;
  double delta_rate_radps = 0;
  double slip = 0;
  const double t_stop_s = 2.0 + v0_mps / decel_mps2;
  if (t_s < 1.0) {
    x_m = v0_mps * t_s;
    v_mps = v0_mps;
  } else if (t_s < 2.0) {
    x_m = v0_mps * t_s;
    v_mps = v0_mps;
    delta_rad = steer_rate_radps * (t_s - 1.0);
    delta_rate_radps = steer_rate_radps;
  } else {
    const double tb_s = std::min(t_s, t_stop_s) - 2.0;
    x_m = v0_mps * 2.0 + v0_mps * tb_s - 0.5 * decel_mps2 * tb_s * tb_s;
    v_mps = t_s < t_stop_s ? v0_mps - decel_mps2 * tb_s : 0.0;
    delta_rad = steer_rate_radps;
    slip = t_s < t_stop_s ? brake_slip : 0.0;
  }
  const double c = std::cos(delta_rad);
  const double s = std::sin(delta_rad);
  Kinematics k = {{x_m, 0.0, z_m},
                  {v_mps, 0.0, 0.0},
                  {c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0},
                  {0.0, 0.0, delta_rate_radps},
                  v_mps * (1.0 + slip) / R_m};
  return k;
}

// ---- the FMU as the importer drives it ----------------------------------------------------------

struct Fmu {
  const Fmi2Api& api;
  const ModelDescription& md;
  std::string resource_uri;

  unsigned Vr(const std::string& name) const {
    const rtire::fmu_check::Variable* v = md.Find(name);
    return v != nullptr ? v->value_reference : 0xffffffffu;
  }

  fmi2Component Instantiate(const std::string& name, const char* guid = nullptr,
                            fmi2Type type = fmi2CoSimulation) const {
    return api.Instantiate(name.c_str(), type, guid != nullptr ? guid : md.guid.c_str(),
                           resource_uri.c_str(), &kCallbacks, fmi2False, fmi2False);
  }

  /// Instantiate, setupExperiment, enter/exit initialisation; `setup` runs in between.
  fmi2Status Start(fmi2Component c, const std::function<void(fmi2Component)>& setup = {}) const {
    if (api.SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK) return fmi2Error;
    if (api.EnterInitializationMode(c) != fmi2OK) return fmi2Error;
    if (setup) setup(c);
    return api.ExitInitializationMode(c);
  }

  fmi2Status SetInputs(fmi2Component c, const Kinematics& k) const {
    fmi2ValueReference vr[kInputCount];
    for (std::size_t i = 0; i < kInputCount; ++i) vr[i] = Vr(kInputNames[i]);
    double values[kInputCount];
    std::memcpy(values, &k, sizeof values);
    return api.SetReal(c, vr, kInputCount, values);
  }

  fmi2Status SetReal(fmi2Component c, const std::string& name, double value) const {
    const fmi2ValueReference vr = Vr(name);
    return api.SetReal(c, &vr, 1, &value);
  }
  fmi2Status SetInteger(fmi2Component c, const std::string& name, int value) const {
    const fmi2ValueReference vr = Vr(name);
    return api.SetInteger(c, &vr, 1, &value);
  }
  fmi2Status SetString(fmi2Component c, const std::string& name, const std::string& v) const {
    const fmi2ValueReference vr = Vr(name);
    const fmi2String value = v.c_str();
    return api.SetString(c, &vr, 1, &value);
  }
  double GetReal(fmi2Component c, const std::string& name) const {
    const fmi2ValueReference vr = Vr(name);
    double v = std::nan("");
    api.GetReal(c, &vr, 1, &v);
    return v;
  }

  Sample Outputs(fmi2Component c) const {
    Sample s{};
    fmi2ValueReference vr[kRealOutputCount];
    for (std::size_t i = 0; i < kRealOutputCount; ++i) vr[i] = Vr(kRealOutputNames[i]);
    if (api.GetReal(c, vr, kRealOutputCount, s.real) != fmi2OK) s.real[0] = std::nan("");
    const fmi2ValueReference health = Vr("health");
    const fmi2ValueReference rejected = Vr("rejected");
    api.GetInteger(c, &health, 1, &s.health);
    api.GetBoolean(c, &rejected, 1, &s.rejected);
    return s;
  }

  /// fmi2DoStep, counting the fixed steps of the calls that succeed (for the cost per step).
  fmi2Status DoStep(fmi2Component c, double t_s, double h_s, double dt_s = kFixedStep_s) const {
    const fmi2Status st = api.DoStep(c, t_s, h_s, fmi2True);
    if (st == fmi2OK) {
      ++g_dostep_calls;
      g_fixed_steps += std::lround(h_s / dt_s);
    }
    return st;
  }

  /// Communication steps k0 .. k1-1 of the manoeuvre; false at the first failing call.
  bool Run(fmi2Component c, int k0, int k1, double z_m, std::vector<Sample>& out,
           double dt_s = kFixedStep_s) const {
    for (int k = k0; k < k1; ++k) {
      const double t_s = k * kCommStep_s;
      if (SetInputs(c, Manoeuvre(t_s, z_m)) != fmi2OK) return false;
      if (DoStep(c, t_s, kCommStep_s, dt_s) != fmi2OK) return false;
      out.push_back(Outputs(c));
    }
    return true;
  }
};

// ---- the C ABI reference ------------------------------------------------------------------------

/// The FMU's parameters and road inputs, as the reference sets them through rtire.h.
struct Setup {
  const char* tir = "builtin:mf61_car";
  int transient = 1;
  int shape = RTIRE_SHAPE_DISC;
  int side = RTIRE_SIDE_AS_FILE;
  double road_mu = 1.0;
  double fixed_step_s = kFixedStep_s;
  bool road_given = false;
  double road_height_m = 0.0;
  double road_normal_E[3] = {0.0, 0.0, 1.0};
  double road_mu_in = 1.0;
  const char* rigid_ring = "as_model";  ///< the FMU's rigid_ring; rtire_config.ring
};

/// rtire_config.ring of a rigid_ring name (as_model for any other: the FMU refuses those).
std::int32_t RingOf(const char* name) {
  if (std::strcmp(name, "off") == 0) return RTIRE_RING_OFF;
  if (std::strcmp(name, "on") == 0) return RTIRE_RING_ON;
  return RTIRE_RING_AS_MODEL;
}

/// The same inputs through rtire.h: communication steps k0 .. k1-1 of the manoeuvre, each a
/// whole number of fixed steps with the inputs held.
bool ReferenceRun(const Setup& setup, int k0, int k1, double z_m, std::vector<Sample>& out,
                  std::string& error) {
  rtire_config config = rtire_config_default();
  config.shape = setup.shape;
  config.side = setup.side;
  config.transient = setup.transient;
  config.road_mu_scale = setup.road_mu;
  config.ring = RingOf(setup.rigid_ring);
  rtire_tyre* tyre = nullptr;
  rtire_error err{};
  if (rtire_tyre_create(setup.tir, &config, setup.fixed_step_s, &tyre, &err) != RTIRE_OK) {
    error = err.message;
    return false;
  }
  const long steps_per_call = std::lround(kCommStep_s / setup.fixed_step_s);
  rtire_output o{};
  for (int k = 0; k < k1; ++k) {
    const Kinematics kin = Manoeuvre(k * kCommStep_s, z_m);
    rtire_wheel_input in{};
    std::memcpy(in.centre_pos_E_m, kin.pos_E_m, sizeof in.centre_pos_E_m);
    std::memcpy(in.centre_vel_E_mps, kin.vel_E_mps, sizeof in.centre_vel_E_mps);
    std::memcpy(in.R_EC, kin.R_EC, sizeof in.R_EC);
    std::memcpy(in.carrier_angvel_E_radps, kin.angvel_E_radps, sizeof in.carrier_angvel_E_radps);
    in.omega_radps = kin.omega_radps;
    // The road sample as docs/fmu.md defines it: the plane through (pos[1], pos[2],
    // road_height) with road_normal (its fields are passed even when road_given is false).
    in.road_given = setup.road_given ? 1 : 0;
    in.road_point_E_m[0] = kin.pos_E_m[0];
    in.road_point_E_m[1] = kin.pos_E_m[1];
    in.road_point_E_m[2] = setup.road_height_m;
    std::memcpy(in.road_normal_E, setup.road_normal_E, sizeof in.road_normal_E);
    in.road_mu_scale = setup.road_mu_in;
    std::uint32_t health = 0;
    rtire_step_result r = RTIRE_STEP_ACCEPTED;
    for (long i = 0; i < steps_per_call; ++i) {
      r = rtire_tyre_step(tyre, &in, &o);
      health |= o.health;
    }
    if (k < k0) continue;
    const double real[kRealOutputCount] = {
        o.F_E_N[0],      o.F_E_N[1],      o.F_E_N[2],     o.M_E_Nm[0],    o.M_E_Nm[1],
        o.M_E_Nm[2],     o.contact.Fx_N,  o.contact.Fy_N, o.contact.Fz_N, o.contact.Mx_Nm,
        o.contact.My_Nm, o.contact.Mz_Nm, o.kappa,        o.alpha_rad,    o.gamma_rad,
        o.Rl_m,          o.Re_m};
    Sample s{};
    std::memcpy(s.real, real, sizeof real);
    s.health = static_cast<int>(health);
    s.rejected = r == RTIRE_STEP_REJECTED_HELD ? 1 : 0;
    out.push_back(s);
  }
  rtire_tyre_destroy(tyre);
  return true;
}

/// The index of the first sample that differs in any bit, -1 if none (sizes must agree).
int FirstDifference(const std::vector<Sample>& a, const std::vector<Sample>& b) {
  if (a.size() != b.size()) return 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!SameBits(a[k], b[k])) return static_cast<int>(k);
  }
  return -1;
}

// ---- unpacking ----------------------------------------------------------------------------------

/// Runs `cmake -E tar xf fmu` in dir (no shell). True if it exited 0.
bool Unpack(const std::string& cmake, const fs::path& fmu, const fs::path& dir) {
  const pid_t pid = fork();
  if (pid < 0) return false;
  if (pid == 0) {
    if (chdir(dir.c_str()) != 0) _exit(127);
    execlp(cmake.c_str(), cmake.c_str(), "-E", "tar", "xf", fmu.c_str(),
           static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return false;
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

std::string FileUri(const fs::path& p) {
  std::string uri = "file://";
  for (const char c : p.string()) {
    if (c == '%' || c == ' ' || c == '#' || c == '?') {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X",
                    static_cast<unsigned>(static_cast<unsigned char>(c)));
      uri += buf;
    } else {
      uri += c;
    }
  }
  return uri;
}

std::string ReadText(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// A copy of `text` with the line starting with `key` replaced by `key  = value`; `line` gets
/// its 1-based number (0 if the key is absent).
std::string ReplaceKey(const std::string& text, const std::string& key, const std::string& value,
                       int& line) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string l;
  int n = 0;
  line = 0;
  while (std::getline(in, l)) {
    ++n;
    if (line == 0 && l.rfind(key, 0) == 0 && l.size() > key.size() &&
        (l[key.size()] == ' ' || l[key.size()] == '=')) {
      l = key + "                   = " + value;
      line = n;
    }
    out << l << "\n";
  }
  return out.str();
}

// ---- the checks, in order -----------------------------------------------------------------------

void CheckArchive(const fs::path& root) {
  const fs::path so = root / "binaries" / RTIRE_FMU_PLATFORM / "rtire_tyre.so";
  Check(fs::is_regular_file(root / "modelDescription.xml"), "archive holds modelDescription.xml");
  Check(fs::is_regular_file(so),
        std::string("archive holds binaries/") + RTIRE_FMU_PLATFORM + "/rtire_tyre.so");
  int tirs = 0;
  if (fs::is_directory(root / "resources")) {
    for (const auto& e : fs::directory_iterator(root / "resources")) {
      if (e.path().extension() == ".tir") ++tirs;
    }
  }
  Check(fs::is_regular_file(root / "resources" / "mf61_car.tir") && tirs >= 1,
        "archive holds resources/ with the built-in property files",
        std::to_string(tirs) + " .tir files");
  Check(fs::is_regular_file(root / "documentation" / "index.html"),
        "archive holds documentation/index.html");
}

/// The variable names, types and causalities (they are the FMU's interface).
void CheckInterface(const ModelDescription& md) {
  struct Want {
    const char* name;
    const char* type;
    const char* causality;
  };
  std::vector<Want> want = {
      {"tir", "String", "parameter"},        {"fixed_step", "Real", "parameter"},
      {"transient", "Boolean", "parameter"}, {"shape", "Integer", "parameter"},
      {"side", "Integer", "parameter"},      {"road_mu", "Real", "parameter"},      {"road_height", "Real", "input"},
      {"road_normal[1]", "Real", "input"},   {"road_normal[2]", "Real", "input"},
      {"road_normal[3]", "Real", "input"},   {"road_mu_in", "Real", "input"},
      {"road_given", "Boolean", "input"},    {"health", "Integer", "output"},
      {"rejected", "Boolean", "output"}};
  for (const char* n : kInputNames) want.push_back({n, "Real", "input"});
  for (const char* n : kRealOutputNames) want.push_back({n, "Real", "output"});
  std::string bad;
  for (const Want& w : want) {
    const rtire::fmu_check::Variable* v = md.Find(w.name);
    if (v == nullptr || v->type != w.type || v->causality != w.causality) {
      bad += std::string(bad.empty() ? "" : ", ") + w.name;
    }
  }
  Check(bad.empty(),
        "model description has the " + std::to_string(want.size()) +
            " variables of the interface (name, type, causality)",
        bad.empty() ? "" : "wrong or missing: " + bad);
  std::string no_unit;
  for (const rtire::fmu_check::Variable& v : md.variables) {
    const bool dimensionless = v.name.rfind("R_EC", 0) == 0 ||
                               v.name.rfind("road_normal", 0) == 0 || v.name == "kappa" ||
                               v.name == "road_mu" || v.name == "road_mu_in";
    if (v.type == "Real" && v.unit.empty() && !dimensionless) no_unit += " " + v.name;
  }
  Check(no_unit.empty() && !md.units.empty(),
        "every dimensional Real has an SI unit from <UnitDefinitions>", no_unit);
}

void CheckStartState(const Fmu& fmu) {
  g_log.clear();
  fmi2Component c = fmu.Instantiate("start");
  if (!Check(c != nullptr && fmu.Start(c) == fmi2OK, "start values: initialisation succeeds",
             kLastLog)) {
    return;
  }
  const double z_m = fmu.GetReal(c, "pos[3]");
  const Sample s0 = fmu.Outputs(c);
  const double Fz = s0.real[8];
  Check(Finite(s0) && std::fabs(Fz - kDefaultFnomin_N) < 0.01 && std::fabs(s0.real[6]) < 1.0 &&
            std::fabs(s0.real[7]) < 1.0,
        "start values: a wheel at rest at its loaded height carries FNOMIN",
        "pos[3] = " + Num(z_m) + " m, Fz = " + Num(Fz) + " N, Fx = " + Num(s0.real[6]) +
            " N, Fy = " + Num(s0.real[7]) + " N");
  double t0_s = -1.0;
  fmu.api.GetRealStatus(c, fmi2LastSuccessfulTime, &t0_s);
  Check(t0_s == 0.0, "initial outputs leave the time at the start (0 s)", Num(t0_s) + " s");
  bool ok = true;
  for (int k = 0; k < 100 && ok; ++k) ok = fmu.DoStep(c, k * kCommStep_s, kCommStep_s) == fmi2OK;
  const Sample s1 = fmu.Outputs(c);
  Check(ok && Finite(s1) && std::fabs(s1.real[8] - kDefaultFnomin_N) < 1.0 &&
            std::fabs(s1.real[2] - kDefaultFnomin_N) < 1.0,
        "start values held for 1 s: static equilibrium (Fz and F[3] stay at FNOMIN)",
        "Fz = " + Num(s1.real[8]) + " N, F[3] = " + Num(s1.real[2]) + " N");
  fmu.api.Terminate(c);
  fmu.api.FreeInstance(c);
}

/// The full run: instantiate -> setupExperiment -> initialisation -> the manoeuvre ->
/// terminate -> freeInstance, compared with the C ABI; states saved and replayed mid-run.
void CheckRun(const Fmu& fmu) {
  const int n = static_cast<int>(std::lround(kManoeuvreEnd_s / kCommStep_s));
  const int k_save = n / 2;
  const int k_replay = k_save + 100;
  g_log.clear();
  const long blocks_before = g_live_blocks;
  fmi2Component c = fmu.Instantiate("run");
  if (!Check(c != nullptr && fmu.Start(c) == fmi2OK,
             "full run: instantiate, setupExperiment, "
             "enter/exit initialisation",
             kLastLog)) {
    return;
  }
  const double z_m = fmu.GetReal(c, "pos[3]");
  const long allocations_after_init = g_allocations;

  std::vector<Sample> got;
  const bool ran_first = fmu.Run(c, 0, k_save, z_m, got);
  fmi2FMUstate saved = nullptr;
  const bool got_state = fmu.api.GetFMUstate(c, &saved) == fmi2OK;
  const bool ran = ran_first && fmu.Run(c, k_save, n, z_m, got);
  std::vector<Sample> ref;
  std::string error;
  const bool ref_ok = ReferenceRun(Setup{}, 0, n, z_m, ref, error);
  Check(ran && got.size() == static_cast<std::size_t>(n),
        "full run: " + std::to_string(n) + " fmi2DoStep of " + Num(kCommStep_s) + " s (" +
            std::to_string(n * kStepsPerCall) +
            " fixed steps): roll at 15 m/s, steer ramp, brake, stop",
        kLastLog);
  int first_diff = -1;
  for (std::size_t k = 0; ref_ok && k < got.size() && k < ref.size(); ++k) {
    if (!SameBits(got[k], ref[k])) {
      first_diff = static_cast<int>(k);
      break;
    }
  }
  Check(ref_ok && got.size() == ref.size() && first_diff < 0,
        "full run: the " + std::to_string(kRealOutputCount) +
            " Real outputs, health and rejected equal the C ABI bit for bit at every step",
        ref_ok ? (first_diff < 0 ? "" : "first difference at step " + std::to_string(first_diff))
               : error);

  // What the manoeuvre must show (signs as docs/fmu.md): Fy > 0 steering left, Fx < 0 braking.
  if (got.size() == static_cast<std::size_t>(n)) {
    const Sample& steer = got[static_cast<std::size_t>(n) * 19 / 50];  // t = 1.9 s
    const Sample& brake = got[static_cast<std::size_t>(n) * 30 / 50];  // t = 3.0 s
    const Sample& stop = got.back();
    bool finite = true;
    for (const Sample& s : got) finite = finite && Finite(s);
    Check(finite, "full run: every output finite");
    Check(steer.real[7] > 500.0 && steer.real[13] < 0.0,
          "full run: steering left gives alpha < 0 and Fy > 0 (ISO-W)",
          "t = 1.9 s: alpha = " + Num(steer.real[13]) + " rad, Fy = " + Num(steer.real[7]) + " N");
    Check(brake.real[6] < -1000.0 && brake.real[12] < 0.0,
          "full run: braking gives kappa < 0 and Fx < 0",
          "t = 3.0 s: kappa = " + Num(brake.real[12]) + ", Fx = " + Num(brake.real[6]) + " N");
    Check(std::fabs(stop.real[8] - kDefaultFnomin_N) < 0.02 * kDefaultFnomin_N,
          "full run: standing still at the end carries FNOMIN",
          "Fz = " + Num(stop.real[8]) + " N, Fx = " + Num(stop.real[6]) + " N");
  }

  // Replay from the state saved at k_save: the same outputs, bit for bit.
  std::vector<Sample> replay;
  const bool set_ok = got_state && fmu.api.SetFMUstate(c, saved) == fmi2OK;
  double t_restored = -1;
  fmu.api.GetRealStatus(c, fmi2LastSuccessfulTime, &t_restored);
  const bool replay_ok = set_ok && fmu.Run(c, k_save, k_replay, z_m, replay);
  bool same = replay_ok;
  for (int k = k_save; same && k < k_replay; ++k) {
    same = SameBits(replay[static_cast<std::size_t>(k - k_save)], got[static_cast<std::size_t>(k)]);
  }
  Check(same && std::fabs(t_restored - k_save * kCommStep_s) < 1e-9,
        "get/set FMU state at t = " + Num(k_save * kCommStep_s) +
            " s: " + std::to_string(k_replay - k_save) + " steps replay bit for bit",
        kLastLog);

  // Serialize, free, deserialize (into this instance and into a second one), replay.
  std::size_t size = 0;
  std::vector<fmi2Byte> bytes;
  bool ser_ok = fmu.api.SerializedFMUstateSize(c, saved, &size) == fmi2OK && size > 0;
  if (ser_ok) {
    bytes.resize(size);
    ser_ok = fmu.api.SerializeFMUstate(c, saved, bytes.data(), size) == fmi2OK;
  }
  ser_ok = ser_ok && fmu.api.FreeFMUstate(c, &saved) == fmi2OK && saved == nullptr;
  fmi2FMUstate restored = nullptr;
  ser_ok = ser_ok && fmu.api.DeSerializeFMUstate(c, bytes.data(), size, &restored) == fmi2OK &&
           fmu.api.SetFMUstate(c, restored) == fmi2OK;
  replay.clear();
  ser_ok = ser_ok && fmu.Run(c, k_save, k_replay, z_m, replay);
  for (int k = k_save; ser_ok && k < k_replay; ++k) {
    ser_ok =
        SameBits(replay[static_cast<std::size_t>(k - k_save)], got[static_cast<std::size_t>(k)]);
  }
  Check(ser_ok,
        "serialize / free / deserialize / set FMU state (" + std::to_string(size) +
            " bytes): replay bit for bit",
        kLastLog);
  fmu.api.FreeFMUstate(c, &restored);
  Check(g_allocations == allocations_after_init,
        "no allocateMemory after fmi2ExitInitializationMode (doStep, get/set/serialize state)",
        std::to_string(g_allocations - allocations_after_init) + " calls");

  fmi2Component c2 = fmu.Instantiate("replay");
  bool other_ok = c2 != nullptr && fmu.Start(c2) == fmi2OK;
  fmi2FMUstate in_c2 = nullptr;
  other_ok = other_ok && fmu.api.DeSerializeFMUstate(c2, bytes.data(), size, &in_c2) == fmi2OK &&
             fmu.api.SetFMUstate(c2, in_c2) == fmi2OK;
  replay.clear();
  other_ok = other_ok && fmu.Run(c2, k_save, k_replay, z_m, replay);
  for (int k = k_save; other_ok && k < k_replay; ++k) {
    other_ok =
        SameBits(replay[static_cast<std::size_t>(k - k_save)], got[static_cast<std::size_t>(k)]);
  }
  Check(other_ok, "a serialized state restored into a second instance replays bit for bit",
        kLastLog);
  if (c2 != nullptr) {
    fmu.api.FreeFMUstate(c2, &in_c2);
    fmu.api.Terminate(c2);
    fmu.api.FreeInstance(c2);
  }
  Check(fmu.api.Terminate(c) == fmi2OK, "full run: fmi2Terminate");
  fmu.api.FreeInstance(c);
  Check(g_live_blocks == blocks_before, "fmi2FreeInstance returns every block to freeMemory",
        std::to_string(g_live_blocks - blocks_before) + " blocks left");
}

/// Heap calls by kind since a guard's start, copied out before anything is formatted (a string
/// allocates).
struct HeapCallCounts {
  std::int64_t by_kind[static_cast<int>(rtire::test::HeapCall::kCount)] = {};
  explicit HeapCallCounts(const rtire::test::AllocGuard& guard) {
    for (int k = 0; k < static_cast<int>(rtire::test::HeapCall::kCount); ++k) {
      by_kind[k] = guard.calls(static_cast<rtire::test::HeapCall>(k));
    }
  }
  /// "malloc 1000, free 1000": the non-zero kinds, "" when none.
  std::string List() const {
    std::string list;
    for (int k = 0; k < static_cast<int>(rtire::test::HeapCall::kCount); ++k) {
      if (by_kind[k] == 0) continue;
      list += (list.empty() ? "" : ", ") +
              std::string(rtire::test::HeapCallName(static_cast<rtire::test::HeapCall>(k))) + " " +
              std::to_string(by_kind[k]);
    }
    return list;
  }
};

/// No heap call at all (the process's interposed allocator, callbacks included) from the return
/// of fmi2ExitInitializationMode to that of fmi2Terminate, on every built-in tyre: 1,000
/// communication steps of the manoeuvre with inputs set and outputs read, get / set / serialize /
/// deserialize / free an FMU state. Everything the host needs is made before the window.
void CheckNoHeapAfterInitialisation(const Fmu& fmu) {
  constexpr int kSteps = 1000;
  fmi2ValueReference in_vr[kInputCount];
  for (std::size_t i = 0; i < kInputCount; ++i) in_vr[i] = fmu.Vr(kInputNames[i]);
  fmi2ValueReference out_vr[kRealOutputCount];
  for (std::size_t i = 0; i < kRealOutputCount; ++i) out_vr[i] = fmu.Vr(kRealOutputNames[i]);
  std::vector<fmi2Byte> bytes(1u << 16);
  std::cout << "fmu_check: heap check on " << rtire_builtin_count() << " built-in tyres\n";
  for (std::size_t t = 0; t < rtire_builtin_count(); ++t) {
    const std::string tir = std::string("builtin:") + rtire_builtin_name(t);
    g_log.clear();
    fmi2Component c = fmu.Instantiate("heap");
    const bool started = c != nullptr && fmu.Start(c, [&](fmi2Component cc) {
      fmu.SetString(cc, "tir", tir);
    }) == fmi2OK;
    const double z_m = started ? fmu.GetReal(c, "pos[3]") : 0.0;
    const long dosteps_before = g_dostep_calls;
    bool ok = started;
    double Fz_N = 0.0;
    std::size_t size = 0;
    rtire::test::AllocGuard guard;
    for (int k = 0; ok && k < kSteps; ++k) {
      const double t_s = k * kCommStep_s;
      const Kinematics kin = Manoeuvre(t_s, z_m);
      double values[kInputCount];
      std::memcpy(values, &kin, sizeof values);
      double out[kRealOutputCount] = {};
      ok = fmu.api.SetReal(c, in_vr, kInputCount, values) == fmi2OK &&
           fmu.DoStep(c, t_s, kCommStep_s) == fmi2OK &&
           fmu.api.GetReal(c, out_vr, kRealOutputCount, out) == fmi2OK;
      Fz_N = out[8];
      if (k == kSteps / 2) {
        fmi2FMUstate state = nullptr;
        fmi2FMUstate restored = nullptr;
        ok = ok && fmu.api.GetFMUstate(c, &state) == fmi2OK &&
             fmu.api.SetFMUstate(c, state) == fmi2OK &&
             fmu.api.SerializedFMUstateSize(c, state, &size) == fmi2OK && size <= bytes.size() &&
             fmu.api.SerializeFMUstate(c, state, bytes.data(), size) == fmi2OK &&
             fmu.api.DeSerializeFMUstate(c, bytes.data(), size, &restored) == fmi2OK &&
             fmu.api.SetFMUstate(c, restored) == fmi2OK &&
             fmu.api.FreeFMUstate(c, &restored) == fmi2OK &&
             fmu.api.FreeFMUstate(c, &state) == fmi2OK;
      }
    }
    ok = ok && fmu.api.Terminate(c) == fmi2OK;
    const std::int64_t heap_calls = guard.allocations();
    const HeapCallCounts counts(guard);
    const std::string calls = counts.List();
    Check(ok && g_dostep_calls - dosteps_before == kSteps && Fz_N > 0.0,
          tir + ": " + std::to_string(kSteps) + " fmi2DoStep, get/set/serialize/deserialize/free "
              "FMU state, fmi2Terminate",
          ok ? "Fz = " + Num(Fz_N) + " N, state " + std::to_string(size) + " bytes"
             : std::string(kLastLog));
    Check(heap_calls == 0,
          tir + ": no heap call from fmi2ExitInitializationMode to fmi2Terminate (interposed "
              "malloc/free/new/delete, allocateMemory)",
          std::to_string(heap_calls) + " calls" + (calls.empty() ? "" : ": " + calls));
    if (c != nullptr) fmu.api.FreeInstance(c);
  }
}

/// Parameters and road inputs reach the tyre as the C ABI takes them: each setup run through
/// the FMU and through rtire.h, 200 communication steps (roll, steer), compared bit for bit.
void CheckSetups(const Fmu& fmu) {
  struct Case {
    std::string what;
    Setup setup;
  };
  Setup no_transient;
  no_transient.transient = 0;
  no_transient.shape = RTIRE_SHAPE_TOROIDAL;
  no_transient.road_mu = 0.6;
  no_transient.fixed_step_s = 0.0005;
  Setup road;
  road.road_given = true;
  road.road_height_m = 0.01;
  road.road_normal_E[1] = std::sin(0.02);
  road.road_normal_E[2] = std::cos(0.02);
  road.road_mu_in = 0.8;
  Setup harty;
  harty.tir = "builtin:harty_car";
  Setup right;  // builtin:mf61_car is a LEFT file: mounted on the right it is mirrored
  right.side = RTIRE_SIDE_RIGHT;
  Setup swift_off;  // builtin:swift_car asks for the rigid ring (USE_MODE 434): off is the relaxation
  swift_off.tir = "builtin:swift_car";
  swift_off.rigid_ring = "off";
  Setup mf_ring;  // builtin:mf61_car on the ring of its file's placeholder structure
  mf_ring.rigid_ring = "on";
  const std::vector<Case> cases = {
      {"transient=false shape=1 road_mu=0.6 fixed_step=0.0005", no_transient},
      {"road_given=true road_height=0.01 road_normal tilted 0.02 rad road_mu_in=0.8", road},
      {"tir=builtin:harty_car", harty},
      {"side=2 (right: the LEFT file mirrored)", right},
      {"tir=builtin:swift_car rigid_ring=off", swift_off},
      {"rigid_ring=on (mf61_car)", mf_ring}};
  const int n = 200;
  for (const Case& cs : cases) {
    g_log.clear();
    const Setup& su = cs.setup;
    fmi2Component c = fmu.Instantiate("setup");
    const bool started = c != nullptr && fmu.Start(c, [&](fmi2Component cc) {
      fmu.SetString(cc, "tir", su.tir);
      fmu.SetString(cc, "rigid_ring", su.rigid_ring);
      const fmi2ValueReference transient = fmu.Vr("transient");
      const fmi2ValueReference road_given = fmu.Vr("road_given");
      const fmi2Boolean b_transient = su.transient != 0 ? fmi2True : fmi2False;
      const fmi2Boolean b_road = su.road_given ? fmi2True : fmi2False;
      fmu.api.SetBoolean(cc, &transient, 1, &b_transient);
      fmu.api.SetBoolean(cc, &road_given, 1, &b_road);
      fmu.SetInteger(cc, "shape", su.shape);
      fmu.SetInteger(cc, "side", su.side);
      fmu.SetReal(cc, "road_mu", su.road_mu);
      fmu.SetReal(cc, "fixed_step", su.fixed_step_s);
      fmu.SetReal(cc, "road_height", su.road_height_m);
      fmu.SetReal(cc, "road_normal[1]", su.road_normal_E[0]);
      fmu.SetReal(cc, "road_normal[2]", su.road_normal_E[1]);
      fmu.SetReal(cc, "road_normal[3]", su.road_normal_E[2]);
      fmu.SetReal(cc, "road_mu_in", su.road_mu_in);
    }) == fmi2OK;
    const double z_m = started ? fmu.GetReal(c, "pos[3]") : 0.0;
    std::vector<Sample> got;
    std::vector<Sample> ref;
    std::string error;
    const bool ran = started && fmu.Run(c, 0, n, z_m, got, su.fixed_step_s);
    const bool ref_ok = ReferenceRun(su, 0, n, z_m, ref, error);
    const int diff = ran && ref_ok ? FirstDifference(got, ref) : 0;
    bool finite = true;
    for (const Sample& x : got) finite = finite && Finite(x);
    Check(ran && ref_ok && diff < 0 && finite && !got.empty() && got.back().real[8] > 0.0,
          cs.what + ": " + std::to_string(n) + " steps equal the C ABI bit for bit",
          !ran        ? std::string(g_log.empty() ? "run failed" : g_log.back())
          : !ref_ok   ? error
          : diff >= 0 ? "first difference at step " + std::to_string(diff)
                      : "Fz = " + Num(got.back().real[8]) + " N");
    if (c != nullptr) fmu.api.FreeInstance(c);
  }
  // The side reaches the law: the right-mounted LEFT file steers with other lateral forces.
  std::vector<Sample> as_file, mirrored;
  std::string error;
  const bool ok = ReferenceRun(Setup{}, 0, n, 0.2964479142971852, as_file, error) &&
                  ReferenceRun(right, 0, n, 0.2964479142971852, mirrored, error);
  Check(ok && FirstDifference(as_file, mirrored) >= 0, "side=2 changes the run (the mirrored law)",
        ok ? "" : error);
  // The ring reaches the tyre: swift_car off (the relaxation) is another run than as its file asks.
  Setup swift_file;
  swift_file.tir = "builtin:swift_car";
  std::vector<Sample> ring, relaxation;
  const bool ring_ok = ReferenceRun(swift_file, 0, n, 0.2964479142971852, ring, error) &&
                       ReferenceRun(swift_off, 0, n, 0.2964479142971852, relaxation, error);
  Check(ring_ok && FirstDifference(ring, relaxation) >= 0, "rigid_ring=off changes swift_car's run (the relaxation)",
        ring_ok ? "" : error);
}

/// A started instance (defaults, optionally a tir), for one error path.
fmi2Component Started(const Fmu& fmu, const char* name) {
  fmi2Component c = fmu.Instantiate(name);
  if (c != nullptr && fmu.Start(c) != fmi2OK) {
    fmu.api.FreeInstance(c);
    return nullptr;
  }
  return c;
}

/// Initialisation with one parameter changed must fail with `expect` in the log.
void CheckBadInit(const Fmu& fmu, const std::string& what,
                  const std::function<void(fmi2Component)>& setup,
                  const std::vector<std::string>& expect) {
  g_log.clear();
  fmi2Component c = fmu.Instantiate("bad-init");
  const fmi2Status st = c != nullptr ? fmu.Start(c, setup) : fmi2OK;
  bool logged = true;
  for (const std::string& e : expect) logged = logged && LogHas(e);
  Check(c != nullptr && st == fmi2Error && logged,
        what + ": fmi2ExitInitializationMode gives fmi2Error, logged", kLastLog);
  if (c != nullptr) {
    // The instance stays usable: reset, initialise with the defaults, step.
    const bool recovered = fmu.api.Reset(c) == fmi2OK && fmu.Start(c) == fmi2OK &&
                           fmu.DoStep(c, 0.0, kCommStep_s) == fmi2OK;
    if (!recovered) Check(false, what + ": fmi2Reset and a default initialisation work after it");
    fmu.api.FreeInstance(c);
  }
}

void CheckErrors(const Fmu& fmu, const fs::path& work, const fs::path& root) {
  // Communication steps: whole fixed steps only (within 1e-12 s).
  if (fmi2Component c = Started(fmu, "steps")) {
    g_log.clear();
    const fmi2Status odd = fmu.DoStep(c, 0.0, 0.0105);
    Check(odd == fmi2Error && LogHas("not a whole number"),
          "fmi2DoStep of 0.0105 s (10.5 fixed steps): fmi2Error, logged", kLastLog);
    g_log.clear();
    Check(fmu.DoStep(c, 0.0, 0.0) == fmi2Error && !g_log.empty(),
          "fmi2DoStep of 0 s: fmi2Error, logged", kLastLog);
    Check(fmu.DoStep(c, 0.0, 0.01 + 5e-13) == fmi2OK,
          "fmi2DoStep of 0.01 s + 5e-13 s (within 1e-12 s of 10 fixed steps): accepted");
    Check(fmu.DoStep(c, 0.01, 0.01 + 1e-11) == fmi2Error,
          "fmi2DoStep of 0.01 s + 1e-11 s: fmi2Error");
    // Parameters are fixed after initialisation; outputs are never set.
    g_log.clear();
    Check(fmu.SetReal(c, "fixed_step", 0.002) == fmi2Error && !g_log.empty(),
          "setting the fixed parameter fixed_step after initialisation: fmi2Error, logged",
          kLastLog);
    Check(fmu.SetReal(c, "Fz", 1.0) == fmi2Error, "setting the output Fz: fmi2Error");
    const fmi2ValueReference nobody = 999999;
    double v = 0;
    Check(fmu.api.GetReal(c, &nobody, 1, &v) == fmi2Error, "an unknown value reference: fmi2Error");
    // A non-finite input: the step is rejected, flagged, and the outputs stay finite.
    Check(fmu.SetReal(c, "vel[1]", std::nan("")) == fmi2OK &&
              fmu.DoStep(c, 0.02, kCommStep_s) == fmi2OK,
          "a NaN input: fmi2DoStep returns fmi2OK");
    const Sample s = fmu.Outputs(c);
    Check(s.rejected == fmi2True && (s.health & RTIRE_HEALTH_NONFINITE_INPUT) != 0 &&
              (s.health & RTIRE_HEALTH_REJECTED) != 0 && Finite(s),
          "a NaN input: rejected, health bits 'non-finite input' and 'rejected', every output "
          "finite",
          "health = " + std::to_string(s.health));
    fmu.api.FreeInstance(c);
    c = nullptr;
  }
  // A rejected step leaves the state untouched: a run with one NaN communication step in the
  // middle continues as the run without it. Time starts at 10 s (fmi2SetupExperiment).
  {
    fmi2Component a = fmu.Instantiate("with-nan");
    fmi2Component b = Started(fmu, "without-nan");
    const bool a_ok = a != nullptr &&
                      fmu.api.SetupExperiment(a, fmi2False, 0.0, 10.0, fmi2False, 0.0) == fmi2OK &&
                      fmu.api.EnterInitializationMode(a) == fmi2OK &&
                      fmu.api.ExitInitializationMode(a) == fmi2OK;
    const double z_m = a_ok ? fmu.GetReal(a, "pos[3]") : 0.0;
    std::vector<Sample> sa;
    std::vector<Sample> sb;
    bool ok = a_ok && b != nullptr && fmu.Run(a, 0, 100, z_m, sa) && fmu.Run(b, 0, 150, z_m, sb);
    ok = ok && fmu.SetReal(a, "omega", std::nan("")) == fmi2OK &&
         fmu.DoStep(a, 11.0, kCommStep_s) == fmi2OK && fmu.Outputs(a).rejected == fmi2True;
    sa.clear();
    ok = ok && fmu.Run(a, 100, 150, z_m, sa);
    for (std::size_t k = 0; ok && k < sa.size(); ++k) ok = SameBits(sa[k], sb[100 + k]);
    double t_s = 0.0;
    fmu.api.GetRealStatus(a, fmi2LastSuccessfulTime, &t_s);
    Check(ok && std::fabs(t_s - (10.0 + 151 * kCommStep_s)) < 1e-9,
          "a rejected (NaN) step leaves the state untouched: the run continues bit for bit as "
          "without it; time from startTime 10 s",
          "time " + Num(t_s) + " s");
    if (a != nullptr) fmu.api.FreeInstance(a);
    if (b != nullptr) fmu.api.FreeInstance(b);
  }
  if (fmi2Component c = Started(fmu, "model-exchange")) {
    // Model exchange only: fmi2Error, logged.
    int me_ok = 0;
    fmi2Real x[1] = {0};
    fmi2EventInfo info{};
    fmi2Boolean b1 = 0;
    fmi2Boolean b2 = 0;
    const std::vector<std::function<fmi2Status()>> me = {
        [&] { return fmu.api.EnterEventMode(c); },
        [&] { return fmu.api.NewDiscreteStates(c, &info); },
        [&] { return fmu.api.EnterContinuousTimeMode(c); },
        [&] { return fmu.api.CompletedIntegratorStep(c, fmi2True, &b1, &b2); },
        [&] { return fmu.api.SetTime(c, 0.0); },
        [&] { return fmu.api.SetContinuousStates(c, x, 0); },
        [&] { return fmu.api.GetDerivatives(c, x, 0); },
        [&] { return fmu.api.GetEventIndicators(c, x, 0); },
        [&] { return fmu.api.GetContinuousStates(c, x, 0); },
        [&] { return fmu.api.GetNominalsOfContinuousStates(c, x, 0); }};
    for (const auto& call : me) {
      g_log.clear();
      if (call() == fmi2Error && LogHas("model exchange")) ++me_ok;
    }
    Check(me_ok == static_cast<int>(me.size()),
          "the " + std::to_string(me.size()) + " model-exchange functions: fmi2Error, logged",
          std::to_string(me_ok) + " did");
    // Corrupted and foreign states.
    fmi2FMUstate st = nullptr;
    std::size_t size = 0;
    std::vector<fmi2Byte> bytes;
    if (fmu.api.GetFMUstate(c, &st) == fmi2OK &&
        fmu.api.SerializedFMUstateSize(c, st, &size) == fmi2OK) {
      bytes.resize(size);
      fmu.api.SerializeFMUstate(c, st, bytes.data(), size);
      fmu.api.FreeFMUstate(c, &st);
      bytes[size / 2] = static_cast<fmi2Byte>(bytes[size / 2] ^ 0x5a);
      fmi2FMUstate bad = nullptr;
      g_log.clear();
      Check(fmu.api.DeSerializeFMUstate(c, bytes.data(), size, &bad) == fmi2Error &&
                bad == nullptr && LogHas("checksum"),
            "a corrupted serialized state: fmi2DeSerializeFMUstate gives fmi2Error, logged",
            kLastLog);
      Check(fmu.api.DeSerializeFMUstate(c, bytes.data(), size - 1, &bad) == fmi2Error,
            "a truncated serialized state: fmi2Error");
    } else {
      Check(false, "fmi2GetFMUstate / fmi2SerializedFMUstateSize for the corruption check");
    }
    // Eight states at once (docs/fmu.md); a ninth is refused until one is freed.
    std::vector<fmi2FMUstate> held(8, nullptr);
    int taken = 0;
    for (fmi2FMUstate& h : held) taken += fmu.api.GetFMUstate(c, &h) == fmi2OK ? 1 : 0;
    fmi2FMUstate ninth = nullptr;
    g_log.clear();
    const bool refused = fmu.api.GetFMUstate(c, &ninth) == fmi2Error && LogHas("in use");
    fmu.api.FreeFMUstate(c, &held[3]);
    const bool after_free = fmu.api.GetFMUstate(c, &ninth) == fmi2OK;
    fmu.api.FreeFMUstate(c, &ninth);
    for (fmi2FMUstate& h : held) fmu.api.FreeFMUstate(c, &h);
    Check(taken == 8 && refused && after_free,
          "8 FMU states held at once; a 9th gives fmi2Error (logged) until one is freed", kLastLog);
    fmu.api.FreeInstance(c);
  }
  // A state of another tyre is refused by the C ABI's tag.
  {
    fmi2Component a = Started(fmu, "tyre-a");
    fmi2Component b = fmu.Instantiate("tyre-b");
    const bool b_ok = b != nullptr && fmu.Start(b, [&](fmi2Component cc) {
      fmu.SetString(cc, "tir", "builtin:harty_car");
    }) == fmi2OK;
    fmi2FMUstate st = nullptr;
    std::size_t size = 0;
    std::vector<fmi2Byte> bytes;
    bool refused = false;
    if (a != nullptr && b_ok && fmu.api.GetFMUstate(a, &st) == fmi2OK &&
        fmu.api.SerializedFMUstateSize(a, st, &size) == fmi2OK) {
      bytes.resize(size);
      fmu.api.SerializeFMUstate(a, st, bytes.data(), size);
      fmi2FMUstate in_b = nullptr;
      g_log.clear();
      refused = fmu.api.DeSerializeFMUstate(b, bytes.data(), size, &in_b) != fmi2OK ||
                fmu.api.SetFMUstate(b, in_b) == fmi2Error;
      fmu.api.FreeFMUstate(b, &in_b);
      fmu.api.FreeFMUstate(a, &st);
    }
    Check(refused, "a state of builtin:mf61_car set into a builtin:harty_car instance: fmi2Error",
          kLastLog);
    if (a != nullptr) fmu.api.FreeInstance(a);
    if (b != nullptr) fmu.api.FreeInstance(b);
  }
  // Instantiation refusals.
  g_log.clear();
  Check(fmu.Instantiate("guid", "{00000000-0000-0000-0000-000000000000}") == nullptr &&
            LogHas("GUID"),
        "fmi2Instantiate with another GUID: NULL, logged", kLastLog);
  g_log.clear();
  Check(fmu.Instantiate("me", nullptr, fmi2ModelExchange) == nullptr && LogHas("model exchange"),
        "fmi2Instantiate for model exchange: NULL, logged", kLastLog);
  // Before initialisation nothing steps.
  if (fmi2Component c = fmu.Instantiate("early")) {
    g_log.clear();
    Check(fmu.DoStep(c, 0.0, kCommStep_s) == fmi2Error && !g_log.empty(),
          "fmi2DoStep before initialisation: fmi2Error, logged", kLastLog);
    fmu.api.FreeInstance(c);
  }

  // Parameters outside their domain; bad property files: file, line and key logged.
  CheckBadInit(fmu, "fixed_step = -0.001",
               [&](fmi2Component c) { fmu.SetReal(c, "fixed_step", -0.001); }, {"fixed_step"});
  CheckBadInit(fmu, "fixed_step = 1.5 s",
               [&](fmi2Component c) { fmu.SetReal(c, "fixed_step", 1.5); }, {"fixed_step"});
  CheckBadInit(fmu, "road_mu = 10.5", [&](fmi2Component c) { fmu.SetReal(c, "road_mu", 10.5); },
               {"road_mu"});
  CheckBadInit(fmu, "shape = 7", [&](fmi2Component c) { fmu.SetInteger(c, "shape", 7); },
               {"shape"});
  CheckBadInit(fmu, "side = 3", [&](fmi2Component c) { fmu.SetInteger(c, "side", 3); }, {"side"});
  CheckBadInit(fmu, "rigid_ring = sometimes", [&](fmi2Component c) { fmu.SetString(c, "rigid_ring", "sometimes"); },
               {"rigid_ring"});
  CheckBadInit(fmu, "rigid_ring = on for a law without [STRUCTURAL] (linear_car)",
               [&](fmi2Component c) {
                 fmu.SetString(c, "tir", "builtin:linear_car");
                 fmu.SetString(c, "rigid_ring", "on");
               },
               {"with rigid_ring on", "ring_structure"});
  CheckBadInit(fmu, "road_mu = NaN",
               [&](fmi2Component c) { fmu.SetReal(c, "road_mu", std::nan("")); }, {"road_mu"});
  const fs::path missing = work / "no_such_tyre.tir";
  CheckBadInit(fmu, "tir = a file that does not exist",
               [&](fmi2Component c) { fmu.SetString(c, "tir", missing.string()); },
               {missing.string()});
  CheckBadInit(fmu, "tir = builtin:no_such_tyre",
               [&](fmi2Component c) { fmu.SetString(c, "tir", "builtin:no_such_tyre"); },
               {"no_such_tyre"});
  const std::string text = ReadText(root / "resources" / "mf61_car.tir");
  int line = 0;
  const fs::path bad_value = work / "bad_value.tir";
  std::ofstream(bad_value) << ReplaceKey(text, "FNOMIN", "-4500", line);
  CheckBadInit(fmu, "tir with FNOMIN = -4500 (line " + std::to_string(line) + ")",
               [&](fmi2Component c) { fmu.SetString(c, "tir", bad_value.string()); },
               {bad_value.string(), "line " + std::to_string(line), "FNOMIN"});
  const fs::path bad_syntax = work / "bad_syntax.tir";
  std::ofstream(bad_syntax) << ReplaceKey(text, "UNLOADED_RADIUS", "'0.317", line);
  CheckBadInit(fmu, "tir with a malformed value (line " + std::to_string(line) + ")",
               [&](fmi2Component c) { fmu.SetString(c, "tir", bad_syntax.string()); },
               {bad_syntax.string(), "line " + std::to_string(line)});

  // resources:FILE.tir resolves against fmuResourceLocation: the same tyre, the same bits.
  {
    g_log.clear();
    fmi2Component a = Started(fmu, "builtin");
    fmi2Component b = fmu.Instantiate("resources");
    const bool b_ok = b != nullptr && fmu.Start(b, [&](fmi2Component cc) {
      fmu.SetString(cc, "tir", "resources:mf61_car.tir");
    }) == fmi2OK;
    std::vector<Sample> sa;
    std::vector<Sample> sb;
    const double z_m = a != nullptr ? fmu.GetReal(a, "pos[3]") : 0.0;
    bool same = a != nullptr && b_ok && fmu.Run(a, 0, 150, z_m, sa) && fmu.Run(b, 0, 150, z_m, sb);
    for (std::size_t k = 0; same && k < sa.size(); ++k) same = SameBits(sa[k], sb[k]);
    Check(same, "tir = resources:mf61_car.tir gives the bits of builtin:mf61_car", kLastLog);
    if (a != nullptr) fmu.api.FreeInstance(a);
    if (b != nullptr) fmu.api.FreeInstance(b);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fmu_check: checks an FMI 2.0 co-simulation FMU (rtire_tyre.fmu)"};
  std::string fmu_path;
  std::string work_dir;
  std::string cmake = RTIRE_CMAKE_COMMAND;
  app.add_option("--fmu", fmu_path, "the .fmu archive")->required()->check(CLI::ExistingFile);
  app.add_option("--work", work_dir, "scratch directory (default: a new one under /tmp)");
  app.add_option("--cmake", cmake, "the cmake that unpacks the archive (cmake -E tar xf)");
  std::string binary;
  app.add_option("--binary", binary, "load this shared object instead of the archive's")
      ->check(CLI::ExistingFile);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  fs::path work;
  if (work_dir.empty()) {
    char tmpl[] = "/tmp/fmu_check.XXXXXX";
    if (mkdtemp(tmpl) == nullptr) {
      std::cerr << "fmu_check: cannot create a scratch directory\n";
      return 1;
    }
    work = tmpl;
  } else {
    work = fs::absolute(work_dir);
  }
  const fs::path fmu_file = fs::absolute(fmu_path);
  const fs::path root = work / "unpacked";
  std::error_code ec;
  fs::remove_all(root, ec);
  fs::create_directories(root, ec);
  std::cout << "fmu_check: " << fmu_file.string() << " (" << fs::file_size(fmu_file) << " bytes)\n";

  if (!Check(Unpack(cmake, fmu_file, root), "unpack with " + cmake + " -E tar xf")) return 1;
  CheckArchive(root);

  ModelDescription md;
  std::string error;
  if (!Check(rtire::fmu_check::ReadModelDescription((root / "modelDescription.xml").string(), md,
                                                    error),
             "modelDescription.xml is well-formed XML", error)) {
    return 1;
  }
  const std::vector<std::string> problems = rtire::fmu_check::CheckModelDescription(md);
  std::string joined;
  for (const std::string& p : problems) joined += "\n        " + p;
  Check(problems.empty(),
        "model description follows FMI 2.0: " + std::to_string(md.variables.size()) +
            " variables, unique value references, legal causality/variability/initial, "
            "start values where required, every output in ModelStructure",
        joined);
  Check(md.fmi_version == "2.0" && md.has_co_simulation && !md.has_model_exchange &&
            md.model_identifier == "rtire_tyre" && md.can_get_and_set_fmu_state &&
            md.can_serialize_fmu_state,
        "CoSimulation modelIdentifier=\"rtire_tyre\", canGetAndSetFMUstate and "
        "canSerializeFMUstate true, no ModelExchange",
        "guid " + md.guid);
  CheckInterface(md);

  Fmi2Api api;
  std::vector<std::string> missing;
  const fs::path so = binary.empty()
                         ? root / "binaries" / RTIRE_FMU_PLATFORM / (md.model_identifier + ".so")
                         : fs::absolute(binary);
  if (!Check(rtire::fmu_check::LoadFmi2Binary(so.string(), api, missing, error),
             "dlopen " + (binary.empty() ? "binaries/" RTIRE_FMU_PLATFORM "/" + md.model_identifier + ".so"
                                         : so.string()),
             error)) {
    return 1;
  }
  std::string missing_list;
  for (const std::string& m : missing) missing_list += " " + m;
  if (!Check(missing.empty(),
             "all " + std::to_string(api.function_count) + " fmi2 functions resolve (dlsym)",
             missing_list)) {
    return 1;
  }
  Check(std::strcmp(api.GetVersion(), "2.0") == 0 &&
            std::strcmp(api.GetTypesPlatform(), "default") == 0,
        "fmi2GetVersion \"2.0\", fmi2GetTypesPlatform \"default\"");

  const Fmu fmu{api, md, FileUri(root / "resources")};
  CheckStartState(fmu);
  CheckRun(fmu);
  CheckNoHeapAfterInitialisation(fmu);
  CheckSetups(fmu);
  CheckErrors(fmu, work, root);

  std::cout << "fmu_check: " << g_dostep_calls << " successful fmi2DoStep calls took "
            << g_fixed_steps << " fixed steps\n";
  std::cout << "fmu_check: " << g_passed << " checks passed, " << g_failed << " failed\n";
  UnloadFmi2Binary(api);
  if (work_dir.empty()) fs::remove_all(work, ec);
  return g_failed == 0 ? 0 : 1;
}
