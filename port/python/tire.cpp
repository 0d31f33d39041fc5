// rtire for Python: rtire.Tire, the tyre runtime at slip level through the C ABI (rtire.h), so a
// state saved here restores in a C host or the FMU of the same tyre and dt, and back.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstring>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "bindings.h"
#include "rtire/rtire.h"

namespace rtire::python {
namespace {

// One field of an input or output struct, by name.
template <class S>
struct Field {
  const char* name;
  double S::*member;
};

// The slip-level inputs (rtire_slip_level_input), by their names in Tire.step / Tire.run.
constexpr Field<rtire_slip_level_input> kInputs[] = {
    {"Fz_N", &rtire_slip_level_input::Fz_N},
    {"pen_m", &rtire_slip_level_input::pen_m},
    {"pen_rate_mps", &rtire_slip_level_input::pen_rate_mps},
    {"kappa", &rtire_slip_level_input::kappa},
    {"alpha_rad", &rtire_slip_level_input::alpha_rad},
    {"gamma_rad", &rtire_slip_level_input::gamma_rad},
    {"phit_1pm", &rtire_slip_level_input::phit_1pm},
    {"vx_mps", &rtire_slip_level_input::vx_mps},
    {"omega_radps", &rtire_slip_level_input::omega_radps},
    {"p_pa", &rtire_slip_level_input::p_pa},
    {"mu_road", &rtire_slip_level_input::mu_road},
    {"vsx_mps", &rtire_slip_level_input::vsx_mps},
    {"vsy_mps", &rtire_slip_level_input::vsy_mps},
};
constexpr std::size_t kInputCount = sizeof kInputs / sizeof kInputs[0];

// The wheel-level inputs (rtire_wheel_input), by name: where their doubles start and how many.
struct WheelField {
  const char* name;
  std::size_t offset;
  std::size_t width;
};
const WheelField kWheelInputs[] = {
    {"centre_pos_E_m", offsetof(rtire_wheel_input, centre_pos_E_m), 3},
    {"centre_vel_E_mps", offsetof(rtire_wheel_input, centre_vel_E_mps), 3},
    {"R_EC", offsetof(rtire_wheel_input, R_EC), 9},
    {"carrier_angvel_E_radps", offsetof(rtire_wheel_input, carrier_angvel_E_radps), 3},
    {"omega_radps", offsetof(rtire_wheel_input, omega_radps), 1},
    {"p_pa", offsetof(rtire_wheel_input, p_pa), 1},
    {"road_point_E_m", offsetof(rtire_wheel_input, road_point_E_m), 3},
    {"road_normal_E", offsetof(rtire_wheel_input, road_normal_E), 3},
    {"road_velocity_E_mps", offsetof(rtire_wheel_input, road_velocity_E_mps), 3},
    {"road_mu_scale", offsetof(rtire_wheel_input, road_mu_scale), 1},
};
constexpr std::size_t kFirstRoadInput = 6;  // road_point_E_m: a road input makes road_given true

// The wheel-level outputs beyond the slip level's: name, offset in rtire_output, width.
const WheelField kWheelOutputs[] = {
    {"Rl_m", offsetof(rtire_output, Rl_m), 1},
    {"F_E_N", offsetof(rtire_output, F_E_N), 3},
    {"M_E_Nm", offsetof(rtire_output, M_E_Nm), 3},
    {"P_E_m", offsetof(rtire_output, P_E_m), 3},
    {"R_EW", offsetof(rtire_output, R_EW), 9},
};

constexpr Field<rtire_force_output> kContact[] = {
    {"Fx_N", &rtire_force_output::Fx_N},   {"Fy_N", &rtire_force_output::Fy_N},
    {"Fz_N", &rtire_force_output::Fz_N},   {"Mx_Nm", &rtire_force_output::Mx_Nm},
    {"My_Nm", &rtire_force_output::My_Nm}, {"Mz_Nm", &rtire_force_output::Mz_Nm},
};
constexpr Field<rtire_output> kStep[] = {
    {"rho_m", &rtire_output::rho_m},
    {"rho_dot_mps", &rtire_output::rho_dot_mps},
    {"Re_m", &rtire_output::Re_m},
    {"gamma_rad", &rtire_output::gamma_rad},
    {"vx_mps", &rtire_output::vx_mps},
    {"vy_mps", &rtire_output::vy_mps},
    {"vsx_mps", &rtire_output::vsx_mps},
    {"vsy_mps", &rtire_output::vsy_mps},
    {"kappa", &rtire_output::kappa},
    {"alpha_rad", &rtire_output::alpha_rad},
    {"phit_1pm", &rtire_output::phit_1pm},
    {"kappa_t", &rtire_output::kappa_t},
    {"alpha_t_rad", &rtire_output::alpha_t_rad},
    {"low_speed_weight", &rtire_output::low_speed_weight},
    {"k_low_Nspm", &rtire_output::k_low_Nspm},
    {"dFx_domega_Nsprad", &rtire_output::dFx_domega_Nsprad},
};
// With law_extras, the law's extras under "law_" + name (every field of rtire_extras).
constexpr Field<rtire_extras> kExtras[] = {
    {"law_Re_m", &rtire_extras::Re_m},
    {"law_Rl_m", &rtire_extras::Rl_m},
    {"law_rho_m", &rtire_extras::rho_m},
    {"law_contact_length_m", &rtire_extras::contact_length_m},
    {"law_contact_width_m", &rtire_extras::contact_width_m},
    {"law_trail_m", &rtire_extras::trail_m},
    {"law_Mzr_Nm", &rtire_extras::Mzr_Nm},
    {"law_mu_x", &rtire_extras::mu_x},
    {"law_mu_y", &rtire_extras::mu_y},
    {"law_Cx_Npm", &rtire_extras::Cx_Npm},
    {"law_Cy_Npm", &rtire_extras::Cy_Npm},
    {"law_Cz_Npm", &rtire_extras::Cz_Npm},
    {"law_Kxk_N", &rtire_extras::Kxk_N},
    {"law_Kya_Nprad", &rtire_extras::Kya_Nprad},
    {"law_sigma_x_m", &rtire_extras::sigma_x_m},
    {"law_sigma_y_m", &rtire_extras::sigma_y_m},
    {"law_kappa_sat", &rtire_extras::kappa_sat},
    {"law_alpha_sat_rad", &rtire_extras::alpha_sat_rad},
};

// The configuration's scalar fields, by name (rtire_config).
constexpr Field<rtire_config> kConfigReals[] = {
    {"crown_radius_m", &rtire_config::crown_radius_m},
    {"v_low_mps", &rtire_config::v_low_mps},
    {"lowspeed_zeta", &rtire_config::lowspeed_zeta},
    {"lowspeed_damping_Nspm", &rtire_config::lowspeed_damping_Nspm},
    {"v_eps_mps", &rtire_config::v_eps_mps},
    {"gravity_mps2", &rtire_config::gravity_mps2},
    {"road_height_m", &rtire_config::road_height_m},
    {"road_grade_rad", &rtire_config::road_grade_rad},
    {"road_heading_rad", &rtire_config::road_heading_rad},
    {"road_mu_scale", &rtire_config::road_mu_scale},
};
struct FlagField {
  const char* name;
  bool rtire_config::*member;
};
constexpr FlagField kConfigFlags[] = {
    {"transient", &rtire_config::transient},
    {"continuous_touchdown", &rtire_config::continuous_touchdown},
    {"linearise_spin", &rtire_config::linearise_spin},
    {"law_extras", &rtire_config::law_extras},
};

std::string ConfigKeys() {
  std::string s = "shape, ring";
  for (const FlagField& f : kConfigFlags) s += std::string(", ") + f.name;
  for (const Field<rtire_config>& f : kConfigReals) s += std::string(", ") + f.name;
  return s;
}

rtire_config ConfigFromDict(const py::dict& d) {
  rtire_config c = rtire_config_default();
  for (const auto& item : d) {
    const std::string key = py::str(item.first);
    bool known = false;
    if (key == "shape") {
      const std::string shape = py::str(item.second);
      if (shape != "disc" && shape != "toroidal") throw py::value_error("rtire.Tire: shape must be 'disc' or 'toroidal'");
      c.shape = shape == "disc" ? RTIRE_SHAPE_DISC : RTIRE_SHAPE_TOROIDAL;
      known = true;
    }
    if (key == "ring") {  // rtire_config.ring: the rigid ring at wheel level (docs/comfort.md)
      const std::string ring = py::str(item.second);
      if (ring != "as_model" && ring != "off" && ring != "on")
        throw py::value_error("rtire.Tire: ring must be 'as_model', 'off' or 'on'");
      c.ring = ring == "off" ? RTIRE_RING_OFF : ring == "on" ? RTIRE_RING_ON : RTIRE_RING_AS_MODEL;
      known = true;
    }
    for (const FlagField& f : kConfigFlags)
      if (key == f.name) {
        c.*f.member = item.second.cast<bool>();
        known = true;
      }
    for (const Field<rtire_config>& f : kConfigReals)
      if (key == f.name) {
        c.*f.member = item.second.cast<double>();
        known = true;
      }
    if (!known) throw py::value_error("rtire.Tire: unknown config key '" + key + "' (have " + ConfigKeys() + ")");
  }
  return c;
}

class Tire {
 public:
  Tire(const Tyre& tyre, const py::dict& config, double dt_s) : name_(tyre.name) {
    const rtire_config c = ConfigFromDict(config);
    law_extras_ = c.law_extras;
    const std::size_t align = rtire_tyre_storage_align();
    storage_.reset(new unsigned char[rtire_tyre_storage_size() + align]);
    void* p = storage_.get();
    std::size_t space = rtire_tyre_storage_size() + align;
    void* aligned = std::align(align, rtire_tyre_storage_size(), p, space);
    std::vector<unsigned char> workspace(rtire_parse_workspace_size());
    rtire_error err;
    const rtire_status s = rtire_tyre_init(aligned, rtire_tyre_storage_size(), tyre.text.data(), tyre.text.size(), &c,
                                           dt_s, workspace.data(), workspace.size(), &tyre_, &err);
    if (s != RTIRE_OK) {
      const std::string where = err.key[0] != '\0' ? std::string(err.key) + ": " : "";
      if (s == RTIRE_INVALID_ARGUMENT) throw py::value_error("rtire.Tire: " + where + err.message);
      throw LoadFailure(name_ + ":" + std::to_string(err.line) + ":" + std::to_string(err.column) + ": " + where +
                            err.message,
                        err.key, err.line, err.column, rtire_status_name(s));
    }
  }

  /// One slip-level step; a dict of floats (the outputs of run, one row).
  py::dict Step(const py::kwargs& kw) {
    const py::dict rows = Run(kw, 1);
    py::dict out;
    for (const auto& item : rows) out[item.first] = item.second.attr("item")(0);
    return out;
  }

  /// Steps once per row of the input arrays (each 1-D of length n, by name as kInputs); a dict of
  /// arrays of length n.
  py::dict Run(const py::dict& inputs, py::ssize_t n) {
    std::array<const double*, kInputCount> src{};
    std::array<py::ssize_t, kInputCount> stride{};
    std::vector<InArray> keep;
    for (const auto& item : inputs) {
      const std::string key = py::str(item.first);
      std::size_t k = 0;
      while (k < kInputCount && key != kInputs[k].name) ++k;
      if (k == kInputCount) throw py::value_error("rtire.Tire: unknown input '" + key + "' (have " + InputKeys() + ")");
      keep.emplace_back(InArray(py::array::ensure(item.second)));
      const InArray& a = keep.back();
      if (a.ndim() > 1 || (a.ndim() == 1 && a.shape(0) != n && a.shape(0) != 1))
        throw py::value_error("rtire.Tire: input '" + key + "' is not a scalar or an array of length " +
                              std::to_string(n));
      src[k] = a.data();
      stride[k] = a.ndim() == 1 && a.shape(0) == n ? a.strides(0) : 0;
    }
    const bool use_pen = src[1] != nullptr;
    const bool slip_velocity = src[11] != nullptr || src[12] != nullptr;
    Outputs out(n, law_extras_, false);
    Busy guard(busy_);
    {
      py::gil_scoped_release unlocked;
      for (py::ssize_t i = 0; i < n; ++i) {
        rtire_slip_level_input s{};
        s.mu_road = 1;
        s.use_penetration = use_pen;
        s.slip_velocity_given = slip_velocity;
        for (std::size_t k = 0; k < kInputCount; ++k)
          if (src[k] != nullptr)
            std::memcpy(&(s.*kInputs[k].member), reinterpret_cast<const char*>(src[k]) + i * stride[k], sizeof(double));
        rtire_output o;
        const rtire_step_result r = rtire_tyre_step_slip(tyre_, &s, &o);
        out.Write(i, r, o);
      }
    }
    return out.ToDict();
  }

  /// Wheel-level steps, one per row of the inputs: each a C-contiguous (n, width) array by name
  /// as kWheelInputs (rtire/__init__.py shapes them); a dict of arrays, (n) or (n, width).
  py::dict RunWheel(const py::dict& inputs, py::ssize_t n) {
    std::array<const double*, std::size(kWheelInputs)> src{};
    std::vector<InArray> keep;
    bool road_given = false;
    for (const auto& item : inputs) {
      const std::string key = py::str(item.first);
      std::size_t k = 0;
      while (k < std::size(kWheelInputs) && key != kWheelInputs[k].name) ++k;
      if (k == std::size(kWheelInputs))
        throw py::value_error("rtire.Tire: unknown wheel input '" + key + "' (have " + WheelInputKeys() + ")");
      keep.emplace_back(InArray(py::array::ensure(item.second)));
      const InArray& a = keep.back();
      if (a.ndim() != 2 || a.shape(0) != n || a.shape(1) != static_cast<py::ssize_t>(kWheelInputs[k].width) ||
          (a.flags() & py::array::c_style) == 0)
        throw py::value_error("rtire.Tire: wheel input '" + key + "' is not a C-contiguous (n, width) array");
      src[k] = a.data();
      road_given = road_given || k >= kFirstRoadInput;
    }
    Outputs out(n, law_extras_, true);
    Busy guard(busy_);
    {
      py::gil_scoped_release unlocked;
      for (py::ssize_t i = 0; i < n; ++i) {
        rtire_wheel_input w = DefaultWheelInput();
        w.road_given = road_given;
        for (std::size_t k = 0; k < std::size(kWheelInputs); ++k) {
          if (src[k] == nullptr) continue;
          const std::size_t width = kWheelInputs[k].width;
          std::memcpy(reinterpret_cast<char*>(&w) + kWheelInputs[k].offset, src[k] + static_cast<std::size_t>(i) * width,
                      width * sizeof(double));
        }
        rtire_output o;
        const rtire_step_result r = rtire_tyre_step(tyre_, &w, &o);
        out.Write(i, r, o);
      }
    }
    return out.ToDict();
  }

  py::bytes Save() const {
    std::string blob(rtire_tyre_state_size(), '\0');
    const rtire_status s = rtire_tyre_get_state(tyre_, blob.data(), blob.size());
    if (s != RTIRE_OK) throw std::runtime_error(std::string("rtire.Tire.save: ") + rtire_status_name(s));
    return py::bytes(blob);
  }

  void Restore(const py::bytes& blob) {
    const std::string b = blob;
    const rtire_status s = rtire_tyre_set_state(tyre_, b.data(), b.size());
    if (s != RTIRE_OK) throw py::value_error(std::string("rtire.Tire.restore: ") + rtire_status_name(s));
  }

  void Reset() { (void)rtire_tyre_reset(tyre_); }
  double time_s() const { return rtire_tyre_time(tyre_); }
  double dt_s() const { return rtire_tyre_dt(tyre_); }
  const std::string& name() const { return name_; }

 private:
  // The output arrays of a run.
  struct Outputs {
    Outputs(py::ssize_t n, bool extras, bool wheel) : status(n), health(n) {
      for (std::size_t k = 0; k < std::size(kContact) + std::size(kStep) + (extras ? std::size(kExtras) : 0); ++k) {
        columns.emplace_back(n);
        data.push_back(columns.back().mutable_data());
      }
      for (std::size_t k = 0; wheel && k < std::size(kWheelOutputs); ++k) {
        const auto width = static_cast<py::ssize_t>(kWheelOutputs[k].width);
        vectors.push_back(width == 1 ? py::array_t<double>(n) : py::array_t<double>({n, width}));
        vector_data.push_back(vectors.back().mutable_data());
      }
      s = status.mutable_data();
      h = health.mutable_data();
    }
    void Write(py::ssize_t i, rtire_step_result r, const rtire_output& o) const {
      std::size_t c = 0;
      for (const auto& f : kContact) data[c++][i] = o.contact.*f.member;
      for (const auto& f : kStep) data[c++][i] = o.*f.member;
      for (std::size_t k = 0; c < data.size(); ++k) data[c++][i] = o.contact.extras.*kExtras[k].member;
      for (std::size_t k = 0; k < vector_data.size(); ++k) {
        const std::size_t width = kWheelOutputs[k].width;
        std::memcpy(vector_data[k] + static_cast<std::size_t>(i) * width,
                    reinterpret_cast<const char*>(&o) + kWheelOutputs[k].offset, width * sizeof(double));
      }
      s[i] = r;
      h[i] = o.health;
    }
    py::dict ToDict() const {
      py::dict d;
      std::size_t c = 0;
      for (const auto& f : kContact) d[f.name] = columns[c++];
      for (const auto& f : kStep) d[f.name] = columns[c++];
      for (std::size_t k = 0; c < columns.size(); ++k) d[kExtras[k].name] = columns[c++];
      for (std::size_t k = 0; k < vectors.size(); ++k) d[kWheelOutputs[k].name] = vectors[k];
      d["health"] = health;
      d["status"] = status;
      return d;
    }
    std::vector<py::array_t<double>> columns, vectors;
    std::vector<double*> data, vector_data;
    py::array_t<std::int32_t> status;
    py::array_t<std::uint32_t> health;
    std::int32_t* s = nullptr;
    std::uint32_t* h = nullptr;
  };
  // One call at a time on a tyre (rtire.h): a second thread's call is refused, not interleaved.
  struct Busy {
    explicit Busy(std::atomic<bool>& b) : flag(b) {
      if (flag.exchange(true)) throw std::runtime_error("rtire.Tire: already stepping in another thread");
    }
    ~Busy() { flag = false; }
    Busy(const Busy&) = delete;
    Busy& operator=(const Busy&) = delete;
    std::atomic<bool>& flag;
  };
  static std::string WheelInputKeys() {
    std::string s;
    for (const auto& f : kWheelInputs) s += (s.empty() ? "" : ", ") + std::string(f.name);
    return s;
  }
  // Upright wheel heading +x_E (R_EC the identity), flat road normal +z_E, friction 1.
  static rtire_wheel_input DefaultWheelInput() {
    rtire_wheel_input w{};
    w.R_EC[0] = w.R_EC[4] = w.R_EC[8] = 1;
    w.road_normal_E[2] = 1;
    w.road_mu_scale = 1;
    return w;
  }
  static std::string InputKeys() {
    std::string s;
    for (const auto& f : kInputs) s += (s.empty() ? "" : ", ") + std::string(f.name);
    return s;
  }

  std::string name_;
  std::unique_ptr<unsigned char[]> storage_;
  rtire_tyre* tyre_ = nullptr;
  bool law_extras_ = false;
  std::atomic<bool> busy_{false};
};

}  // namespace

void BindTire(py::module_& m) {
  py::class_<Tire>(m, "Tire", "The tyre runtime at slip level (rtire.Tire).")
      .def(py::init<const Tyre&, const py::dict&, double>(), py::arg("tyre"), py::arg("config"), py::arg("dt_s"))
      .def("step", &Tire::Step, "One step; keyword inputs by name (see rtire.Tire).")
      .def("_run", &Tire::Run, py::arg("inputs"), py::arg("n"))
      .def("_run_wheel", &Tire::RunWheel, py::arg("inputs"), py::arg("n"))
      .def("save", &Tire::Save, "The state as a checked blob (bytes, the C ABI's rtire_tyre_get_state).")
      .def("restore", &Tire::Restore, py::arg("state"),
           "Restores a blob from save() of a tyre with the same property text, law and dt; ValueError otherwise.")
      .def("reset", &Tire::Reset, "Zero deflections, tick 0, no held wrench.")
      .def_property_readonly("time_s", &Tire::time_s, "Time of the state: tick * dt, s.")
      .def_property_readonly("dt_s", &Tire::dt_s, "The fixed step, s (whole nanoseconds).")
      .def_property_readonly("name", &Tire::name, "The tyre's name (path or builtin:NAME).");
  std::vector<std::string> inputs;
  for (const auto& f : kInputs) inputs.emplace_back(f.name);
  m.attr("TIRE_INPUT_NAMES") = inputs;
  py::dict wheel;
  for (const auto& f : kWheelInputs) wheel[f.name] = f.width;
  m.attr("TIRE_WHEEL_INPUTS") = wheel;
}

}  // namespace rtire::python
