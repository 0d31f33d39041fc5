// rtire for Python: rtire.drive (tools/vehicle's RunManoeuvre) and rtire.rig (tools/rig's Run),
// their time histories as numpy arrays. Thin: the runs, their checks and their files are the
// tools' own; this file only converts.
#include <functional>
#include <string>
#include <vector>

#include "bindings.h"
#include "rig/rig.h"
#include "rtire/drive_cmd.h"
#include "rtire/tyre_source.h"
#include "vehicle/corner_tyres.h"
#include "vehicle/drive.h"
#include "vehicle/vehicle.h"

namespace rtire::python {
namespace {

using vehicle::Row;

// One column of a history: its name (the CSV's) and how to read it from a row.
template <class R>
struct Column {
  std::string name;
  std::function<double(const R&)> get;
};

// The columns of `rtire drive`'s CSV, in its order (tools/rtire/drive_cmd.cpp ToCsv).
std::vector<Column<Row>> DriveColumns() {
  std::vector<Column<Row>> c = {
      {"t_s", [](const Row& r) { return r.t_s; }},
      {"x_m", [](const Row& r) { return r.pose.x_m; }},
      {"y_m", [](const Row& r) { return r.pose.y_m; }},
      {"yaw_rad", [](const Row& r) { return r.pose.yaw_rad; }},
      {"vx_mps", [](const Row& r) { return r.pose.vx_mps; }},
      {"vy_mps", [](const Row& r) { return r.pose.vy_mps; }},
      {"yaw_rate_radps", [](const Row& r) { return r.pose.yaw_rate_radps; }},
      {"ax_mps2", [](const Row& r) { return r.out.ax_mps2; }},
      {"ay_mps2", [](const Row& r) { return r.out.ay_mps2; }},
      {"steer_rad", [](const Row& r) { return r.out.steer_rad; }},
  };
  const char* fields[] = {"fz", "fx", "fy", "kappa", "alpha", "omega"};
  const char* units[] = {"_N", "_N", "_N", "", "_rad", "_radps"};
  for (std::size_t f = 0; f < 6; ++f)
    for (std::size_t w = 0; w < vehicle::kWheels; ++w)
      c.push_back({std::string(fields[f]) + "_" + vehicle::kWheelNames[w] + units[f],
                   [f, w](const Row& r) { return (&r.out.wheel[w].fz_N)[f]; }});
  c.push_back({"drive_torque_Nm", [](const Row& r) { return r.in.drive_torque_Nm; }});
  c.push_back({"brake_front_Nm", [](const Row& r) { return r.in.brake_front_Nm; }});
  c.push_back({"brake_rear_Nm", [](const Row& r) { return r.in.brake_rear_Nm; }});
  c.push_back({"z_body_m", [](const Row& r) { return r.pose.z_m; }});
  c.push_back({"z_upright_m", [](const Row& r) { return r.pose.z_upright_m; }});
  c.push_back({"road_z_m", [](const Row& r) { return r.in.road_z_m; }});
  return c;
}

template <class R>
py::dict ToArrays(const std::vector<R>& rows, const std::vector<Column<R>>& columns) {
  py::dict d;
  const auto n = static_cast<py::ssize_t>(rows.size());
  for (const Column<R>& c : columns) {
    py::array_t<double> a(n);
    double* p = a.mutable_data();
    for (std::size_t i = 0; i < rows.size(); ++i) p[i] = c.get(rows[i]);
    d[c.name.c_str()] = a;
  }
  return d;
}

bool ParseModelType(const std::string& s, vehicle::ModelType& m) {
  if (s == "single-track") m = vehicle::ModelType::kSingleTrack;
  else if (s == "two-track") m = vehicle::ModelType::kTwoTrack;
  else if (s == "quarter-car") m = vehicle::ModelType::kQuarterCar;
  else return false;
  return true;
}

// A tyre given as an rtire.Tyre, or as a spec (path or builtin:NAME) loaded here.
Model TyreModel(const py::object& tyre) {
  if (py::isinstance<Tyre>(tyre)) return tyre.cast<const Tyre&>().model;
  tools::LoadedTyre t;
  std::string err;
  if (!tools::LoadTyre(py::str(tyre), ModelKind::kNone, t, err)) throw LoadFailure(err, "", 0, 0, "load error");
  return t.model;
}

std::string TyreName(const py::object& tyre) {
  return py::isinstance<Tyre>(tyre) ? tyre.cast<const Tyre&>().name : std::string(py::str(tyre));
}

vehicle::DriveOptions DriveOptionsFrom(const std::string& manoeuvre, const std::string& model, const py::dict& kw) {
  vehicle::DriveOptions o;
  o.manoeuvre = manoeuvre;
  std::string err;
  if (model.empty() ? !vehicle::DefaultModel(manoeuvre, o.model) : !ParseModelType(model, o.model))
    throw py::value_error("rtire.drive: unknown " + (model.empty() ? "manoeuvre '" + manoeuvre : "model '" + model) + "'");
  for (const auto& item : kw) {
    const std::string key = py::str(item.first);
    if (key == "speed_mps") o.speed_mps = item.second.cast<double>();
    else if (key == "steer_rad") o.steer_rad = item.second.cast<double>();
    else if (key == "step_time_s") o.step_time_s = item.second.cast<double>();
    else if (key == "duration_s") o.duration_s = item.second.cast<double>();
    else if (key == "dt_s") o.dt_s = item.second.cast<double>();
    else if (key == "linear_slip") o.linear_slip = item.second.cast<bool>();
    else if (key == "parallel_steer") o.parallel_steer = item.second.cast<bool>();
    else
      throw py::value_error("rtire.drive: unknown option '" + key +
                            "' (have speed_mps, steer_rad, step_time_s, duration_s, dt_s, linear_slip, parallel_steer)");
  }
  if (!vehicle::ResolveDefaults(o, err)) throw py::value_error("rtire.drive: " + err);
  return o;
}

py::dict Drive(const std::string& vehicle_spec, const std::string& manoeuvre, const std::string& model,
               const py::object& front, const py::object& rear, const std::string& out_dir, const py::dict& options) {
  const vehicle::DriveOptions o = DriveOptionsFrom(manoeuvre, model, options);
  vehicle::VehicleFile v;
  std::string err;
  if (!vehicle::LoadVehicle(vehicle_spec, v, err)) throw LoadFailure(err, "", 0, 0, "load error");
  // Each corner mounted on its own side (tools/vehicle/corner_tyres.h): the file's tyres per
  // corner, or the given front and rear tyres on both sides of their axle.
  Model models[vehicle::kWheels];
  std::string name[vehicle::kWheels];
  for (int w = 0; w < vehicle::kWheels; ++w) {
    const bool front_axle = w == vehicle::kFL || w == vehicle::kFR;
    const py::object& given = front_axle ? front : rear;
    models[w] = TyreModel(given.is_none() ? py::str(v.tyre[w]) : given);
    name[w] = given.is_none() ? v.tyre[w] : TyreName(given);
  }
  const std::string names = tools::CornerTyreNames(name);
  const vehicle::CornerTyres tyres =
      vehicle::MountCorners(models[vehicle::kFL], models[vehicle::kFR], models[vehicle::kRL], models[vehicle::kRR]);
  vehicle::DriveResult r;
  bool ran = false;
  {
    py::gil_scoped_release unlocked;
    ran = vehicle::RunManoeuvre(v.params, tyres, o, r, err);
  }
  if (!ran) throw py::value_error("rtire.drive: " + err);
  if (!out_dir.empty() && !tools::WriteDriveFiles(r, vehicle_spec, o, names, out_dir, err))
    throw std::runtime_error(err);
  std::vector<Column<Row>> columns = DriveColumns();
  py::dict history = ToArrays(r.rows, columns);
  py::array_t<std::uint32_t> health(static_cast<py::ssize_t>(r.rows.size()));
  for (std::size_t i = 0; i < r.rows.size(); ++i) health.mutable_data()[i] = r.rows[i].out.health.bits;
  history["health"] = health;
  py::list checks;
  for (const vehicle::Check& c : r.checks) checks.append(py::make_tuple(c.name, c.pass, c.detail));
  using B = vehicle::DriveResult::Bode;
  const std::vector<Column<B>> bode_columns = {
      {"f_Hz", [](const B& b) { return b.f_Hz; }},
      {"body_gain", [](const B& b) { return b.body_gain; }},
      {"body_gain_ref", [](const B& b) { return b.body_gain_ref; }},
      {"body_phase_deg", [](const B& b) { return b.body_phase_deg; }},
      {"body_phase_ref_deg", [](const B& b) { return b.body_phase_ref_deg; }},
      {"upright_gain", [](const B& b) { return b.upright_gain; }},
      {"upright_gain_ref", [](const B& b) { return b.upright_gain_ref; }},
      {"upright_phase_deg", [](const B& b) { return b.upright_phase_deg; }},
      {"upright_phase_ref_deg", [](const B& b) { return b.upright_phase_ref_deg; }},
  };
  py::dict d;
  d["history"] = history;
  d["checks"] = checks;
  d["notes"] = r.notes;
  d["title"] = r.title;
  d["model"] = std::string(vehicle::ModelTypeName(o.model));
  d["bode"] = ToArrays(r.bode, bode_columns);
  return d;
}

// ---- the rig ----------------------------------------------------------------------------------

// A rig input given as a number (held) or as (v0, v1, t0_s, t1_s) (rig.h Ramp).
rig::Ramp RampFrom(const py::handle& v) {
  if (py::isinstance<py::tuple>(v) || py::isinstance<py::list>(v)) {
    const py::sequence s = py::reinterpret_borrow<py::sequence>(v);
    if (s.size() != 4) throw py::value_error("rtire.rig: a ramp is (v0, v1, t0_s, t1_s)");
    return rig::Ramp{s[0].cast<double>(), s[1].cast<double>(), s[2].cast<double>(), s[3].cast<double>()};
  }
  return rig::Const(v.cast<double>());
}

rig::SpinMode SpinFrom(const std::string& s) {
  for (const rig::SpinMode m : {rig::SpinMode::kFree, rig::SpinMode::kOverspeed, rig::SpinMode::kStationary,
                                rig::SpinMode::kTorque})
    if (s == rig::SpinModeName(m)) return m;
  throw py::value_error("rtire.rig: unknown spin mode '" + s + "'");
}

rig::RigSetup RigSetupFrom(const py::dict& kw) {
  rig::RigSetup s;
  for (const auto& item : kw) {
    const std::string key = py::str(item.first);
    const py::handle v = item.second;
    if (key == "speed_mps") s.speed_mps = v.cast<double>();
    else if (key == "mass_kg") s.mass_kg = v.cast<double>();
    else if (key == "damping_zeta") s.damping_zeta = v.cast<double>();
    else if (key == "anti_rad") s.anti_rad = v.cast<double>();
    else if (key == "drop_m") s.drop_m = v.cast<double>();
    else if (key == "spin_inertia_kgm2") s.spin_inertia_kgm2 = v.cast<double>();
    else if (key == "slip_angle_rad") s.slip_angle_rad = RampFrom(v);
    else if (key == "camber_rad") s.camber_rad = RampFrom(v);
    else if (key == "overspeed") s.overspeed = RampFrom(v);
    else if (key == "torque_Nm") s.torque_Nm = RampFrom(v);
    else if (key == "spin") s.spin = SpinFrom(py::str(v));
    else
      throw py::value_error("rtire.rig: unknown option '" + key +
                            "' (have speed_mps, mass_kg, damping_zeta, anti_rad, drop_m, spin_inertia_kgm2, "
                            "slip_angle_rad, camber_rad, overspeed, torque_Nm, spin)");
  }
  return s;
}

py::dict Rig(const Tyre& tyre, bool toroidal, double duration_s, double dt_s, const py::dict& options) {
  rig::TyreSetup t;
  t.model = tyre.model;
  t.config.shape = toroidal ? ContactShape::kToroidal : ContactShape::kDisc;
  const rig::RigSetup setup = RigSetupFrom(options);
  if (!(dt_s > 0 && dt_s <= 0.01) || !(duration_s > 0 && duration_s <= 1000))
    throw py::value_error("rtire.rig: dt_s must be in (0, 0.01] s and duration_s in (0, 1000] s");
  const Dt dt{static_cast<std::int64_t>(dt_s * 1e9 + 0.5)};
  rig::RunResult r;
  {
    py::gil_scoped_release unlocked;
    r = rig::Run(t, setup, dt, duration_s);
  }
  using S = rig::Sample;
  const std::vector<Column<S>> columns = {
      {"t_s", [](const S& s) { return s.t_s; }},         {"speed_mps", [](const S& s) { return s.speed_mps; }},
      {"yaw_rad", [](const S& s) { return s.yaw_rad; }}, {"camber_rad", [](const S& s) { return s.camber_rad; }},
      {"kappa", [](const S& s) { return s.kappa; }},     {"alpha_rad", [](const S& s) { return s.alpha_rad; }},
      {"gamma_rad", [](const S& s) { return s.gamma_rad; }}, {"Fx_N", [](const S& s) { return s.Fx_N; }},
      {"Fy_N", [](const S& s) { return s.Fy_N; }},       {"Fz_N", [](const S& s) { return s.Fz_N; }},
      {"Mx_Nm", [](const S& s) { return s.Mx_Nm; }},     {"My_Nm", [](const S& s) { return s.My_Nm; }},
      {"Mz_Nm", [](const S& s) { return s.Mz_Nm; }},     {"omega_radps", [](const S& s) { return s.omega_radps; }},
      {"Re_m", [](const S& s) { return s.Re_m; }},       {"Rl_m", [](const S& s) { return s.Rl_m; }},
      {"z_m", [](const S& s) { return s.z_m; }},         {"travel_m", [](const S& s) { return s.travel_m; }},
      {"mu_x", [](const S& s) { return s.mu_x; }},       {"mu_y", [](const S& s) { return s.mu_y; }},
  };
  py::dict history = ToArrays(r.samples, columns);
  py::array_t<std::uint32_t> health(static_cast<py::ssize_t>(r.samples.size()));
  for (std::size_t i = 0; i < r.samples.size(); ++i) health.mutable_data()[i] = r.samples[i].health;
  history["health"] = health;
  py::dict d;
  d["history"] = history;
  d["status"] = std::string(rig::RunStatusName(r.status));
  d["message"] = r.message;
  d["dead_load_N"] = r.dead_load_N;
  return d;
}

}  // namespace

void BindDrive(py::module_& m) {
  m.def("_drive", &Drive, py::arg("vehicle"), py::arg("manoeuvre"), py::arg("model"), py::arg("front"),
        py::arg("rear"), py::arg("out"), py::arg("options"));
  std::vector<std::string> names = vehicle::ManoeuvreNames();
  m.attr("MANOEUVRE_NAMES") = names;
}

void BindRig(py::module_& m) {
  m.def("_rig", &Rig, py::arg("tyre"), py::arg("toroidal"), py::arg("duration_s"), py::arg("dt_s"), py::arg("options"));
}

}  // namespace rtire::python
