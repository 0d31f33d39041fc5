// rtire drive: runs a manoeuvre on a vehicle model and writes DIR/NAME.csv (every step), NAME.svg
// and summary.md (the checks), like the rig; --record / --check for whole-vehicle replay.
#include "rtire/drive_cmd.h"

#include <CLI/CLI.hpp>

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "plot/svg.h"
#include "rtire/csv_io.h"
#include "replay/hex_float.h"
#include "replay/replay_log.h"
#include "roads/road_inputs.h"
#include "rtire/tyre_source.h"
#include "vehicle/drive.h"
#include "vehicle/vehicle.h"

namespace rtire::tools {
namespace {

using vehicle::DriveOptions;
using vehicle::DriveResult;
using vehicle::ModelType;
using vehicle::Row;

constexpr int kLogVersion = 1;

struct Cli {
  std::string vehicle = "builtin:small_car";
  std::string model;  // "" = the manoeuvre's default
  std::string out = "drive-out";
  std::string record, check;
  std::string road;  // --road: FILE.crg or builtin:NAME ("" = none)
  std::string tyres;  // --tyres: every corner's tyre in place of the vehicle file's ("" = the file's)
  DriveOptions o;
};

bool ParseModel(const std::string& s, ModelType& m) {
  if (s == "single-track") m = ModelType::kSingleTrack;
  else if (s == "two-track") m = ModelType::kTwoTrack;
  else if (s == "quarter-car") m = ModelType::kQuarterCar;
  else return false;
  return true;
}

bool WriteFile(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  return static_cast<bool>(f);
}

std::string Num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string ToCsv(const DriveResult& r) {
  std::string s = "t_s,x_m,y_m,yaw_rad,vx_mps,vy_mps,yaw_rate_radps,ax_mps2,ay_mps2,steer_rad";
  const char* fields[] = {"fz", "fx", "fy", "kappa", "alpha", "omega"};
  const char* units[] = {"_N", "_N", "_N", "", "_rad", "_radps"};
  for (int f = 0; f < 6; ++f)
    for (int w = 0; w < vehicle::kWheels; ++w) s += std::string(",") + fields[f] + "_" + vehicle::kWheelNames[w] + units[f];
  s += ",drive_torque_Nm,brake_front_Nm,brake_rear_Nm,z_body_m,z_upright_m,road_z_m,health\n";
  for (const Row& row : r.rows) {
    const vehicle::Pose& p = row.pose;
    const double head[] = {row.t_s, p.x_m, p.y_m, p.yaw_rad, p.vx_mps, p.vy_mps, p.yaw_rate_radps,
                           row.out.ax_mps2, row.out.ay_mps2, row.out.steer_rad};
    std::string line;
    for (double v : head) line += (line.empty() ? "" : ",") + Num(v);
    for (int f = 0; f < 6; ++f)
      for (const vehicle::WheelSample& w : row.out.wheel) line += "," + Num((&w.fz_N)[f]);
    const double tail[] = {row.in.drive_torque_Nm, row.in.brake_front_Nm, row.in.brake_rear_Nm, p.z_m, p.z_upright_m,
                           row.in.road_z_m};
    for (double v : tail) line += "," + Num(v);
    s += line + "," + std::to_string(row.out.health.bits) + "\n";
  }
  return s;
}

plot::Series Line(const DriveResult& r, const char* label, const char* colour, bool dashed,
                      double (*get)(const Row&, int), int arg) {
  plot::Series s;
  s.label = label;
  s.colour = colour;
  s.dashed = dashed;
  // At most ~2000 points per line: the plot, not the data (the CSV has every step).
  const std::size_t stride = r.rows.size() / 2000 + 1;
  for (std::size_t i = 0; i < r.rows.size(); i += stride) {
    s.x.push_back(r.rows[i].t_s);
    s.y.push_back(get(r.rows[i], arg));
  }
  return s;
}

constexpr double kRad2Deg = 57.29577951308232;

std::string Plot(const DriveResult& r, const std::string& vehicle_name, const std::string& model, bool pass) {
  plot::Figure f;
  f.title = r.title;
  f.subtitle = vehicle_name + ", " + model + " model; " + (pass ? "all checks pass" : "A CHECK FAILED");
  using G = double (*)(const Row&, int);
  auto panel = [&](const char* title, const char* ylabel, std::vector<plot::Series> series) {
    plot::Panel p;
    p.title = title;
    p.y_label = ylabel;
    p.series = std::move(series);
    f.panels.push_back(std::move(p));
  };
  const char* colours[] = {"#1f5fbf", "#d0402a", "#2a9d4a", "#8a4fbf"};
  if (model == "quarter-car") {
    panel("heights", "z (mm)",
          {Line(r, "road", colours[2], false, [](const Row& x, int) { return 1e3 * x.in.road_z_m; }, 0),
           Line(r, "upright", colours[1], true, [](const Row& x, int) { return 1e3 * x.pose.z_upright_m; }, 0),
           Line(r, "body", colours[0], false, [](const Row& x, int) { return 1e3 * x.pose.z_m; }, 0)});
    panel("tyre load", "F_z (N)", {Line(r, "F_z", colours[0], false, [](const Row& x, int) { return x.out.wheel[0].fz_N; }, 0)});
    f.columns = 2;
    return plot::Render(f);
  }
  auto per_wheel = [&](G g) {
    std::vector<plot::Series> v;
    for (int w = 0; w < vehicle::kWheels; ++w) v.push_back(Line(r, vehicle::kWheelNames[w], colours[w], w % 2 == 1, g, w));
    return v;
  };
  panel("road-wheel steer", "delta (deg)", {Line(r, "delta", colours[0], false, [](const Row& x, int) { return x.out.steer_rad * kRad2Deg; }, 0)});
  panel("yaw rate", "r (deg/s)", {Line(r, "r", colours[0], false, [](const Row& x, int) { return x.pose.yaw_rate_radps * kRad2Deg; }, 0)});
  panel("lateral acceleration", "a_y (m/s^2)", {Line(r, "a_y", colours[0], false, [](const Row& x, int) { return x.out.ay_mps2; }, 0)});
  panel("speed", "v (m/s)", {Line(r, "v_x", colours[0], false, [](const Row& x, int) { return x.pose.vx_mps; }, 0),
                             Line(r, "v_y", colours[1], true, [](const Row& x, int) { return x.pose.vy_mps; }, 0)});
  panel("longitudinal acceleration", "a_x (m/s^2)", {Line(r, "a_x", colours[0], false, [](const Row& x, int) { return x.out.ax_mps2; }, 0)});
  panel("lateral position", "y (m)", {Line(r, "y", colours[0], false, [](const Row& x, int) { return x.pose.y_m; }, 0)});
  panel("vertical load", "F_z (N)", per_wheel([](const Row& x, int w) { return x.out.wheel[w].fz_N; }));
  panel("lateral force", "F_y (N)", per_wheel([](const Row& x, int w) { return x.out.wheel[w].fy_N; }));
  panel("longitudinal force", "F_x (N)", per_wheel([](const Row& x, int w) { return x.out.wheel[w].fx_N; }));
  panel("slip angle", "alpha (deg)", per_wheel([](const Row& x, int w) { return x.out.wheel[w].alpha_rad * kRad2Deg; }));
  panel("longitudinal slip", "kappa (-)", per_wheel([](const Row& x, int w) { return x.out.wheel[w].kappa; }));
  panel("wheel spin", "omega (rad/s)", per_wheel([](const Row& x, int w) { return x.out.wheel[w].omega_radps; }));
  f.columns = 3;
  return plot::Render(f);
}

std::string BodeCsv(const DriveResult& r) {
  std::string s =
      "f_Hz,body_gain,body_gain_ref,body_phase_deg,body_phase_ref_deg,upright_gain,upright_gain_ref,upright_phase_deg,"
      "upright_phase_ref_deg\n";
  for (const DriveResult::Bode& b : r.bode) {
    const double v[] = {b.f_Hz, b.body_gain, b.body_gain_ref, b.body_phase_deg, b.body_phase_ref_deg,
                        b.upright_gain, b.upright_gain_ref, b.upright_phase_deg, b.upright_phase_ref_deg};
    std::string line;
    for (double x : v) line += (line.empty() ? "" : ",") + Num(x);
    s += line + "\n";
  }
  return s;
}

std::string BodePlot(const DriveResult& r, const std::string& vehicle_name, bool pass) {
  plot::Figure f;
  f.title = r.title;
  f.subtitle = vehicle_name + ", quarter-car model; simulated solid, analytic 2-DoF dashed; " +
               (pass ? "all checks pass" : "A CHECK FAILED");
  f.x_label = "frequency (Hz)";
  using F = double DriveResult::Bode::*;
  auto series = [&](const char* label, const char* colour, bool dashed, F field) {
    plot::Series s;
    s.label = label;
    s.colour = colour;
    s.dashed = dashed;
    for (const DriveResult::Bode& b : r.bode) {
      s.x.push_back(b.f_Hz);
      s.y.push_back(r.bode.empty() ? 0 : b.*field);
    }
    return s;
  };
  using B = DriveResult::Bode;
  f.panels.push_back({"body gain z_s/z_r", "gain (-)",
                      {series("simulated", "#1f5fbf", false, &B::body_gain), series("analytic", "#d0402a", true, &B::body_gain_ref)}});
  f.panels.push_back({"body phase", "phase (deg)",
                      {series("simulated", "#1f5fbf", false, &B::body_phase_deg),
                       series("analytic", "#d0402a", true, &B::body_phase_ref_deg)}});
  f.panels.push_back({"upright gain z_u/z_r", "gain (-)",
                      {series("simulated", "#1f5fbf", false, &B::upright_gain),
                       series("analytic", "#d0402a", true, &B::upright_gain_ref)}});
  f.panels.push_back({"upright phase", "phase (deg)",
                      {series("simulated", "#1f5fbf", false, &B::upright_phase_deg),
                       series("analytic", "#d0402a", true, &B::upright_phase_ref_deg)}});
  f.columns = 2;
  return plot::Render(f);
}

std::string Summary(const DriveResult& r, const std::string& vehicle_spec, const DriveOptions& o, const std::string& model,
                    const std::string& tyres) {
  const bool pass = r.all_pass();
  std::string m = "# rtire drive: " + o.manoeuvre + "\n\n";
  m += "Vehicle `" + vehicle_spec + "` (tyres " + tyres + "), " + model + " model, dt = " + FormatExact(o.dt_s) +
       " s" + (o.linear_slip ? ", linearised slips (--linear-slip)" : "") +
       (o.parallel_steer ? ", parallel steer" : "") +
       (o.tyre_dynamics == vehicle::TyreDynamics::kRing ? ", the tyres on the rigid ring (--tyre-dynamics ring)" : "") +
       ". " + r.title +
       ". The model and the checks are explained in docs/vehicle.md.\n\n";
  m += std::string("**Result: ") + (pass ? "every check passed" : "A CHECK FAILED") + ".**\n\n";
  m += "| check | result | detail |\n|---|---|---|\n";
  for (const vehicle::Check& k : r.checks) {
    std::string detail;
    for (char ch : k.detail) detail += ch == '|' ? std::string("\\|") : std::string(1, ch);
    m += "| " + k.name + " | " + (k.pass ? "pass" : "**FAIL**") + " | " + detail + " |\n";
  }
  m += "\n";
  for (const std::string& n : r.notes) m += "- " + n + "\n";
  if (!r.bode.empty()) return m + "\n![" + o.manoeuvre + "](" + o.manoeuvre + ".svg)\n";
  char b[256];
  std::snprintf(b, sizeof b, "- per-step compute time of the model: p50 %.2f us, p99.9 %.2f us, max %.2f us%s\n",
                r.timing.p50_us, r.timing.p999_us, r.timing.max_us, o.realtime ? "" : " (not paced)");
  m += b;
  if (o.realtime) m += "- real time: " + std::to_string(r.timing.overruns) + " overruns; " + r.timing.rt_setup + "\n";
  m += "\n![" + o.manoeuvre + "](" + o.manoeuvre + ".svg)\n";
  return m;
}

// ---- replay log -----------------------------------------------------------------------------

std::string Hex(const std::string& bytes) {
  static const char* d = "0123456789abcdef";
  std::string s;
  s.reserve(bytes.size() * 2);
  for (const char c : bytes) {
    const auto ch = static_cast<unsigned char>(c);
    s += d[ch >> 4];
    s += d[ch & 15];
  }
  return s;
}

std::string FormatLog(const Cli& c, ModelType model, const DriveResult& r) {
  std::string s = "rtire-drive " + std::to_string(kLogVersion) + "\n";
  s += "# whole-vehicle replay log: the driver inputs of every step (C99 hex floats) and the model's whole state\n";
  s += "# after the step (its bytes in hex). rtire drive --check LOG re-runs the inputs and compares the states.\n";
  s += "vehicle " + c.vehicle + "\nmodel " + vehicle::ModelTypeName(model) + "\nmanoeuvre " + c.o.manoeuvre + "\n";
  s += "options " + HexDouble(c.o.speed_mps) + " " + HexDouble(c.o.steer_rad) + " " + HexDouble(c.o.step_time_s) + " " +
       HexDouble(c.o.duration_s) + " " + HexDouble(c.o.dt_s) + " " + (c.o.linear_slip ? "1" : "0") + " " +
       (c.o.parallel_steer ? "1" : "0") + "\n";
  if (c.o.tyre_dynamics == vehicle::TyreDynamics::kRing) s += "tyre-dynamics ring\n";
  if (!c.tyres.empty()) s += "tyres " + c.tyres + "\n";
  s += "columns steer_rad ax_mps2 drive_torque_Nm brake_front_Nm brake_rear_Nm road_z_m road_vz_mps state\n";
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const vehicle::DriverInput& in = r.rows[i].in;
    s += "r " + HexDouble(in.steer_rad) + " " + HexDouble(in.ax_mps2) + " " + HexDouble(in.drive_torque_Nm) + " " +
         HexDouble(in.brake_front_Nm) + " " + HexDouble(in.brake_rear_Nm) + " " + HexDouble(in.road_z_m) + " " +
         HexDouble(in.road_vz_mps) + " " + Hex(r.states[i]) + "\n";
  }
  s += "end " + std::to_string(r.rows.size()) + "\n";
  return s;
}

// The drive log's numbers are read as the replay logs' are: exact hex floats, no strtod.
using replay::ParseHexDouble;

struct LoadedVehicle {
  vehicle::VehicleFile file;
  vehicle::CornerTyres tyres;  ///< each corner's tyre, mounted on its side
};

// Loads each distinct tyre file once (its warnings printed once) and mounts it on every corner
// that names it; `tyres` (not empty) names every corner's tyre in place of the file's [TYRES].
bool LoadAll(const std::string& spec, const std::string& tyres, LoadedVehicle& v) {
  std::string err;
  if (!vehicle::LoadVehicle(spec, v.file, err)) {
    std::cerr << err << "\n";
    return false;
  }
  std::cerr << v.file.warnings;
  if (!tyres.empty())
    for (std::string& t : v.file.tyre) t = tyres;
  Model models[vehicle::kWheels];
  for (int w = 0; w < vehicle::kWheels; ++w) {
    int first = 0;
    while (v.file.tyre[first] != v.file.tyre[w]) ++first;
    if (first < w) {
      models[w] = models[first];
      continue;
    }
    LoadedTyre t;
    if (!LoadCommandTyre("rtire drive", v.file.tyre[w], "", t)) return false;
    models[w] = t.model;
  }
  v.tyres = vehicle::MountCorners(models[vehicle::kFL], models[vehicle::kFR], models[vehicle::kRL], models[vehicle::kRR]);
  return true;
}


int CheckLog(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    std::cerr << path << ": error: cannot open file\n";
    return 2;
  }
  Cli c;
  std::string line, model_name, version;
  std::vector<vehicle::DriverInput> inputs;
  std::vector<std::string> states;
  int line_no = 0;
  auto bad = [&](const std::string& why) {
    std::cerr << path << ":" << line_no << ": error: " << why << "\n";
    return 2;
  };
  while (std::getline(f, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string tag;
    ss >> tag;
    if (tag == "rtire-drive") {
      ss >> version;
      if (version != std::to_string(kLogVersion)) return bad("unsupported log version '" + version + "'");
    } else if (tag == "vehicle") {
      ss >> c.vehicle;
    } else if (tag == "model") {
      ss >> model_name;
    } else if (tag == "manoeuvre") {
      ss >> c.o.manoeuvre;
    } else if (tag == "options") {
      std::string t[7];
      for (std::string& x : t) ss >> x;
      if (!ParseHexDouble(t[0], c.o.speed_mps) || !ParseHexDouble(t[1], c.o.steer_rad) ||
          !ParseHexDouble(t[2], c.o.step_time_s) || !ParseHexDouble(t[3], c.o.duration_s) ||
          !ParseHexDouble(t[4], c.o.dt_s) || (t[5] != "0" && t[5] != "1") || (t[6] != "0" && t[6] != "1"))
        return bad("malformed options line");
      c.o.linear_slip = t[5] == "1";
      c.o.parallel_steer = t[6] == "1";
    } else if (tag == "tyres") {
      ss >> c.tyres;
    } else if (tag == "tyre-dynamics") {
      std::string d;
      ss >> d;
      if (d != "ring" && d != "relaxation") return bad("unknown tyre dynamics '" + d + "'");
      c.o.tyre_dynamics = d == "ring" ? vehicle::TyreDynamics::kRing : vehicle::TyreDynamics::kRelaxation;
    } else if (tag == "columns" || tag == "end") {
      continue;
    } else if (tag == "r") {
      std::string t[8];
      for (std::string& x : t) ss >> x;
      vehicle::DriverInput in;
      double* fields[] = {&in.steer_rad, &in.ax_mps2, &in.drive_torque_Nm, &in.brake_front_Nm,
                          &in.brake_rear_Nm, &in.road_z_m, &in.road_vz_mps};
      for (int k = 0; k < 7; ++k)
        if (!ParseHexDouble(t[k], *fields[k])) return bad("malformed number '" + t[k] + "'");
      inputs.push_back(in);
      states.push_back(t[7]);
    } else {
      return bad("unknown line '" + tag + "'");
    }
  }
  if (version.empty() || !ParseModel(model_name, c.o.model)) return bad("not an rtire drive log (header)");
  LoadedVehicle v;
  if (!LoadAll(c.vehicle, c.tyres, v)) return 2;
  // The run's initial state comes from the same options as the recording's.
  std::string err;
  std::unique_ptr<vehicle::Sim> sim = vehicle::MakeSim(c.o.model, v.file.params, v.tyres, c.o, err);
  if (!sim) {
    std::cerr << "rtire drive --check: " << err << "\n";
    return 2;
  }
  std::size_t mismatches = 0, first = 0;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    (void)sim->Step(inputs[i]);
    if (Hex(sim->StateBytes()) != states[i]) {
      if (mismatches == 0) first = i;
      ++mismatches;
    }
  }
  if (mismatches != 0) {
    std::printf("rtire drive --check: %zu of %zu rows differ; first at row %zu\n", mismatches, inputs.size(), first + 1);
    return 1;
  }
  std::printf("rtire drive --check: %zu rows identical bit for bit (%s, %s, %s)\n", inputs.size(), c.vehicle.c_str(),
              model_name.c_str(), c.o.manoeuvre.c_str());
  return 0;
}

}  // namespace

std::string CornerTyreNames(const std::string (&tyre)[vehicle::kWheels]) {
  bool same = true;
  for (const std::string& t : tyre) same = same && t == tyre[0];
  if (same) return tyre[0];
  std::string s;
  for (int w = 0; w < vehicle::kWheels; ++w) s += std::string(w == 0 ? "" : ", ") + vehicle::kWheelNames[w] + " " + tyre[w];
  return s;
}

bool WriteDriveFiles(const DriveResult& r, const std::string& vehicle_spec, const DriveOptions& o,
                     const std::string& tyres, const std::string& out_dir, std::string& error) {
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    error = out_dir + ": error: cannot create directory: " + ec.message();
    return false;
  }
  const std::string model = vehicle::ModelTypeName(o.model);
  const std::string base = out_dir + "/" + o.manoeuvre;
  const bool ride = !r.bode.empty();
  bool ok = WriteFile(base + ".csv", ride ? BodeCsv(r) : ToCsv(r));
  ok = WriteFile(base + ".svg", ride ? BodePlot(r, vehicle_spec, r.all_pass()) : Plot(r, vehicle_spec, model, r.all_pass())) && ok;
  ok = WriteFile(out_dir + "/summary.md", Summary(r, vehicle_spec, o, model, tyres)) && ok;
  if (!ok) error = out_dir + ": error: cannot write the output files";
  return ok;
}

int RunDrive(int argc, char** argv) {
  Cli c;
  CLI::App app{"rtire drive: a vehicle on rtire's tyres through a manoeuvre (docs/vehicle.md). Writes DIR/NAME.csv "
               "(every step), DIR/NAME.svg and DIR/summary.md. Exit status: 0 every check passed, 1 a check failed, "
               "2 bad usage or input.",
               "rtire drive"};
  std::string manoeuvres;
  for (const std::string& n : vehicle::ManoeuvreNames()) manoeuvres += (manoeuvres.empty() ? "" : "|") + n;
  app.add_option("--vehicle", c.vehicle, "vehicle file or builtin:NAME (" + vehicle::BuiltinVehicleList() + ")");
  app.add_option("--tyres", c.tyres, "every corner's tyre, FILE.tir or builtin:NAME, in place of the vehicle file's [TYRES]");
  app.add_option("--model", c.model, "single-track|two-track|quarter-car (default: the manoeuvre's)");
  app.add_option("--manoeuvre", c.o.manoeuvre, manoeuvres);
  app.add_option("--speed", c.o.speed_mps, "speed, m/s (default: the manoeuvre's)")->check(CLI::Range(0.1, 100.0));
  app.add_option("--steer-rad", c.o.steer_rad, "road-wheel steer (amplitude), rad (default: the manoeuvre's)")
      ->check(CLI::Range(0.0, 0.6));
  app.add_option("--step-time", c.o.step_time_s, "start of the input: steer, brakes or road step, s")->check(CLI::Range(0.0, 1000.0));
  app.add_option("--duration", c.o.duration_s, "run length, s")->check(CLI::Range(0.01, 1000.0));
  app.add_option("--dt", c.o.dt_s, "fixed step, s (default 0.001; quarter car 0.0001)")->check(CLI::Range(1e-5, 0.01));
  app.add_flag("--linear-slip", c.o.linear_slip, "linearised axle slip angles (single-track)");
  app.add_flag("--parallel-steer", c.o.parallel_steer, "parallel instead of Ackermann steering (two-track)");
  app.add_flag("--realtime", c.o.realtime, "pace the loop at the wall clock; print p50/p99.9/max and overruns");
  app.add_option("--record", c.record, "write a whole-vehicle replay log");
  app.add_option("--check", c.check, "re-run a replay log and compare every state bit for bit");
  app.add_option("--out", c.out, "output directory (default drive-out)");
  app.add_option("--road", c.road, "ride-road: the road, FILE.crg or builtin:NAME (alone, it selects ride-road)");
  app.add_option("--road-y", c.o.road_y_m, "ride-road, drive-road: the wheel's (car's) lateral offset from the reference line, m (> 0 left)");
  std::string contact = "point";
  app.add_option("--contact", contact, "drive-road: the tyres' contact with the road, point or envelope")
      ->check(CLI::IsMember({"point", "envelope"}));
  std::string dynamics = "relaxation";
  app.add_option("--tyre-dynamics", dynamics,
                 "the tyres' dynamics: relaxation (default, whatever the files say) or ring (the rigid-ring belt on "
                 "every wheel, docs/comfort.md; two-track, tyres with [STRUCTURAL] keys)")
      ->check(CLI::IsMember({"relaxation", "ring"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  if (!c.check.empty()) return CheckLog(c.check);
  crg::CrgRoad road;
  if (!c.road.empty()) {
    std::string error;
    if (!LoadGridRoad(c.road, false, road, error)) {
      std::cerr << "rtire drive: " << error << "\n";
      return 2;
    }
    c.o.road = &road.grid();
    // --road alone: the quarter car's ride-road; with --model two-track: drive-road.
    if (app.count("--manoeuvre") == 0) c.o.manoeuvre = c.model == "two-track" ? "drive-road" : "ride-road";
  }
  c.o.contact = contact == "envelope" ? roads::ContactMethod::kEnvelope : roads::ContactMethod::kPoint;
  c.o.tyre_dynamics = dynamics == "ring" ? vehicle::TyreDynamics::kRing : vehicle::TyreDynamics::kRelaxation;
  if (c.o.manoeuvre == "drive-road" && !c.record.empty()) {
    std::cerr << "rtire drive: drive-road steps its tyres on the road: --record applies to the other manoeuvres\n";
    return 2;
  }
  if (c.model.empty()) {
    if (!vehicle::DefaultModel(c.o.manoeuvre, c.o.model)) {
      std::cerr << "rtire drive: unknown manoeuvre '" << c.o.manoeuvre << "' (have " << manoeuvres << ")\n";
      return 2;
    }
  } else if (!ParseModel(c.model, c.o.model)) {
    std::cerr << "rtire drive: --model: unknown model '" << c.model << "'\n";
    return 2;
  }
  std::string err;
  if (!vehicle::ResolveDefaults(c.o, err)) {
    std::cerr << "rtire drive: " << err << "\n";
    return 2;
  }
  if (c.o.manoeuvre == "ride" && (c.o.realtime || !c.record.empty())) {
    std::cerr << "rtire drive: ride is a frequency sweep: --realtime and --record apply to the driving manoeuvres\n";
    return 2;
  }
  LoadedVehicle v;
  if (!LoadAll(c.vehicle, c.tyres, v)) return 2;
  if (const std::string why = vehicle::TyreDynamicsProblem(v.tyres, c.o.tyre_dynamics, v.file.tyre); !why.empty()) {
    std::cerr << "rtire drive: --tyre-dynamics ring: " << why << "\n";
    return 2;
  }
  DriveResult r;
  r.record_states = !c.record.empty();
  if (!vehicle::RunManoeuvre(v.file.params, v.tyres, c.o, r, err)) {
    std::cerr << "rtire drive: " << err << "\n";
    return 2;
  }
  const std::string model = vehicle::ModelTypeName(c.o.model);
  const std::string base = c.out + "/" + c.o.manoeuvre;
  const bool ride = !r.bode.empty();
  bool io_ok = WriteDriveFiles(r, c.vehicle, c.o, CornerTyreNames(v.file.tyre), c.out, err);
  if (io_ok && !c.record.empty() && !WriteFile(c.record, FormatLog(c, c.o.model, r))) {
    err = c.record + ": error: cannot write the replay log";
    io_ok = false;
  }
  if (!io_ok) {
    std::cerr << err << "\n";
    return 2;
  }
  std::printf("rtire drive: %s, %s model, %s, tyres on the %s: %zu steps\n", c.vehicle.c_str(), model.c_str(),
              c.o.manoeuvre.c_str(), c.o.tyre_dynamics == vehicle::TyreDynamics::kRing ? "rigid ring" : "relaxation",
              ride ? r.bode.size() : r.rows.size());
  for (const vehicle::Check& k : r.checks) std::printf("  %s %s: %s\n", k.pass ? "pass" : "FAIL", k.name.c_str(), k.detail.c_str());
  for (const std::string& n : r.notes) std::printf("  %s\n", n.c_str());
  if (!ride) std::printf("  compute per step: p50 %.2f us, p99.9 %.2f us, max %.2f us", r.timing.p50_us, r.timing.p999_us,
              r.timing.max_us);
  if (c.o.realtime) std::printf("; %" PRId64 " overruns; %s", r.timing.overruns, r.timing.rt_setup.c_str());
  if (!ride) std::printf("\n");
  std::printf("%s. Wrote %s.csv, %s.svg, %s/summary.md%s\n", r.all_pass() ? "Every check passed" : "SOME CHECKS FAILED",
              base.c_str(), base.c_str(), c.out.c_str(), c.record.empty() ? "" : (", " + c.record).c_str());
  return r.all_pass() ? 0 : 1;
}

}  // namespace rtire::tools
