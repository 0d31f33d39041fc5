// rtire for Python: rtire.Tyre (a loaded property file) and the steady-state law over numpy
// arrays (Tyre.evaluate). The loop runs in C++ with the GIL released.
#include <array>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bindings.h"
#include "rtire/builtin_tyres.h"
#include "rtire/law_load.h"
#include "rtire/text_file.h"
#include "rtire/tir.h"
#include "rtire/tyre_source.h"
#include "strided.h"

namespace rtire::python {

Tyre LoadTyreText(const std::string& name, std::string text) {
  tools::LoadedTyre t;
  t.name = name;
  t.text = std::move(text);
  t.doc = std::make_unique<tir::Document>();
  const tir::ParseError pe = t.doc->Parse(t.text);
  if (pe.status != Status::kOk) {
    throw LoadFailure(name + ":" + std::to_string(pe.line) + ":" + std::to_string(pe.column) + ": " + pe.message +
                          (pe.key.empty() ? "" : " (" + std::string(pe.key) + ")"),
                      std::string(pe.key), pe.line, pe.column, ToString(pe.status));
  }
  LoadError le;
  if (LoadModel(*t.doc, t.model, le) != Status::kOk) {
    throw LoadFailure(name + ":" + std::to_string(le.line) + ": " + (le.key.empty() ? "" : std::string(le.key) + ": ") +
                          le.message + " [" + ToString(le.status) + "]",
                      std::string(le.key), le.line, 0, ToString(le.status));
  }
  Tyre out;
  out.name = name;
  out.model = t.model;
  out.warnings = tools::FormatWarnings(t);
  out.text = std::move(t.text);
  return out;
}

namespace {

Tyre LoadTyreFile(const std::string& path) {
  std::string text, error;
  if (!tools::ReadTextFile(path, text, error)) throw LoadFailure(error, "", 0, 0, "file error");
  return LoadTyreText(path, std::move(text));
}

Tyre LoadBuiltinTyre(const std::string& name) {
  const BuiltinTyre* b = FindBuiltinTyre(name);
  if (b == nullptr) {
    throw LoadFailure("builtin:" + name + ": no such built-in tyre (have " + tools::BuiltinList() + ")", "", 0, 0,
                      "file error");
  }
  return LoadTyreText("builtin:" + name, b->text);
}

// The extras in rtire.Tyre.evaluate(outputs="all"): name (the C++ field) and member.
struct ExtraField {
  const char* name;
  Real ModelExtras::*member;
};
constexpr ExtraField kExtras[] = {
    {"rho_m", &ModelExtras::rho_m},
    {"contact_length_m", &ModelExtras::contact_length_m},
    {"contact_width_m", &ModelExtras::contact_width_m},
    {"trail_m", &ModelExtras::trail_m},
    {"Mzr_Nm", &ModelExtras::Mzr_Nm},
    {"mu_x", &ModelExtras::mu_x},
    {"mu_y", &ModelExtras::mu_y},
    {"Cx_Npm", &ModelExtras::Cx_Npm},
    {"Cy_Npm", &ModelExtras::Cy_Npm},
    {"Cz_Npm", &ModelExtras::Cz_Npm},
    {"Kxk_N", &ModelExtras::Kxk_N},
    {"Kya_Nprad", &ModelExtras::Kya_Nprad},
    {"sigma_x_m", &ModelExtras::sigma_x_m},
    {"sigma_y_m", &ModelExtras::sigma_y_m},
    {"kappa_sat", &ModelExtras::kappa_sat},
    {"alpha_sat_rad", &ModelExtras::alpha_sat_rad},
};
constexpr std::size_t kExtraCount = sizeof kExtras / sizeof kExtras[0];

// The wrench outputs, in the order the loop writes them.
constexpr const char* kWrenchNames[] = {"Fx_N", "Fy_N", "Fz_N", "Mx_Nm", "My_Nm", "Mz_Nm", "Re_m", "Rl_m"};
constexpr std::size_t kWrenchCount = sizeof kWrenchNames / sizeof kWrenchNames[0];

enum Input : std::size_t { kFz, kKappa, kAlpha, kGamma, kVx, kOmega, kP, kPhit, kMu, kInputCount };

// The law over one row of the inputs into the outputs at flat + i. Its own function, so its
// pointers are locals the compiler may keep in registers across the law calls.
void EvaluateRow(const Model& model, Outputs what, bool omega_given, const std::array<const double*, kInputCount>& rows,
                 const std::array<py::ssize_t, kInputCount>& steps, py::ssize_t n,
                 const std::array<double*, kWrenchCount>& w, std::uint32_t* health, const std::vector<double*>& extras,
                 py::ssize_t flat) {
  const double *fz = rows[kFz], *kappa = rows[kKappa], *alpha = rows[kAlpha], *gamma = rows[kGamma], *vx = rows[kVx],
               *omega = rows[kOmega], *p = rows[kP], *phit = rows[kPhit], *mu = rows[kMu];
  double *fx = w[0] + flat, *fy = w[1] + flat, *fzo = w[2] + flat, *mx = w[3] + flat, *my = w[4] + flat,
         *mz = w[5] + flat, *re = w[6] + flat, *rl = w[7] + flat;
  std::uint32_t* hb = health + flat;
  for (py::ssize_t i = 0; i < n; ++i) {
    SlipInput s;
    s.Fz_N = fz[i * steps[kFz]];
    s.kappa = kappa[i * steps[kKappa]];
    s.alpha_rad = alpha[i * steps[kAlpha]];
    s.gamma_rad = gamma[i * steps[kGamma]];
    s.vx_mps = vx[i * steps[kVx]];
    s.omega_radps = omega[i * steps[kOmega]];
    s.omega_given = omega_given;
    s.p_pa = p[i * steps[kP]];
    s.phit_1pm = phit[i * steps[kPhit]];
    s.mu_road = mu[i * steps[kMu]];
    const ForceOutput f = rtire::Evaluate(model, MakeSteadyState(s), what);
    fx[i] = f.Fx_N;
    fy[i] = f.Fy_N;
    fzo[i] = f.Fz_N;
    mx[i] = f.Mx_Nm;
    my[i] = f.My_Nm;
    mz[i] = f.Mz_Nm;
    re[i] = f.extras.Re_m;
    rl[i] = f.extras.Rl_m;
    hb[i] = f.health.bits;
    for (std::size_t k = 0; k < extras.size(); ++k) extras[k][flat + i] = f.extras.*kExtras[k].member;
  }
}

// out[name] when `out` is a dict holding a writable, C-contiguous array of type T and this
// shape (Tyre.evaluate(out=...) reuses a previous result's arrays), else a new array.
template <class T>
py::array_t<T> OutputArray(const py::object& out, const char* name, const std::vector<py::ssize_t>& shape) {
  if (out.is_none()) return py::array_t<T>(shape);
  const py::dict d = out.cast<py::dict>();
  if (!d.contains(name)) throw py::value_error(std::string("rtire.Tyre.evaluate: out has no '") + name + "'");
  const py::object a = d[name];
  if (!py::isinstance<py::array_t<T>>(a) || !py::array_t<T>::check_(a))
    throw py::value_error(std::string("rtire.Tyre.evaluate: out['") + name + "'] is not an array of the output's type");
  py::array_t<T> arr = a.cast<py::array_t<T>>();
  if ((arr.flags() & py::array::c_style) == 0 || !arr.writeable() || arr.ndim() != static_cast<py::ssize_t>(shape.size()) ||
      !std::equal(shape.begin(), shape.end(), arr.shape()))
    throw py::value_error(std::string("rtire.Tyre.evaluate: out['") + name +
                          "'] is not a writable C-contiguous array of the inputs' broadcast shape");
  return arr;
}

py::dict Evaluate(const Tyre& tyre, const InArray& Fz_N, const InArray& kappa, const InArray& alpha_rad,
                  const InArray& gamma_rad, const InArray& vx_mps, const InArray& omega_radps, bool omega_given,
                  const InArray& p_pa, const InArray& phit_1pm, const InArray& mu_road, bool all,
                  const py::object& out_arrays) {
  const StridedInputs<kInputCount> in({&Fz_N, &kappa, &alpha_rad, &gamma_rad, &vx_mps, &omega_radps, &p_pa,
                                       &phit_1pm, &mu_road});
  std::vector<py::array_t<double>> wrench, extras;
  std::array<double*, kWrenchCount> w{};
  std::vector<double*> x;
  for (std::size_t i = 0; i < kWrenchCount; ++i) {
    wrench.push_back(OutputArray<double>(out_arrays, kWrenchNames[i], in.shape));
    w[i] = wrench.back().mutable_data();
  }
  for (std::size_t i = 0; all && i < kExtraCount; ++i) {
    extras.push_back(OutputArray<double>(out_arrays, kExtras[i].name, in.shape));
    x.push_back(extras.back().mutable_data());
  }
  py::array_t<std::uint32_t> health = OutputArray<std::uint32_t>(out_arrays, "health", in.shape);
  std::uint32_t* h = health.mutable_data();
  const Model& model = tyre.model;
  const Outputs what = all ? Outputs::kAll : Outputs::kWrench;
  {
    py::gil_scoped_release unlocked;
    in.ForEachRow([&](py::ssize_t flat, const auto& rows, const auto& steps, py::ssize_t n) {
      EvaluateRow(model, what, omega_given, rows, steps, n, w, h, x, flat);
    });
  }
  py::dict out;
  for (std::size_t i = 0; i < kWrenchCount; ++i) out[kWrenchNames[i]] = wrench[i];
  out["health"] = health;
  for (std::size_t k = 0; k < extras.size(); ++k) out[kExtras[k].name] = extras[k];
  return out;
}

py::dict Geometry(const Tyre& t) {
  const ModelGeometry g = rtire::Geometry(t.model);
  py::dict d;
  d["R0_m"] = g.R0_m;
  d["width_m"] = g.width_m;
  d["crown_radius_m"] = g.crown_radius_m;
  d["Kz_Npm"] = g.Kz_Npm;
  d["Cz_Nspm"] = g.Cz_Nspm;
  d["vx_low_mps"] = g.vx_low_mps;
  d["Fz_rated_N"] = g.Fz_rated_N;
  return d;
}

}  // namespace

void BindTyre(py::module_& m) {
  static py::exception<LoadFailure> load_error(m, "LoadError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const LoadFailure& f) {
      py::object e = py::handle(load_error.ptr())(f.what());
      e.attr("key") = f.key;
      e.attr("line") = f.line;
      e.attr("column") = f.column;
      e.attr("status") = f.status;
      PyErr_SetObject(load_error.ptr(), e.ptr());
    }
  });
  py::class_<Tyre>(m, "Tyre", "A loaded tyre property file (rtire.Tyre.load / rtire.Tyre.builtin).")
      .def_static("load", &LoadTyreFile, py::arg("path"),
                  "Reads and loads a property file (.tir); raises rtire.LoadError (key, line, column).")
      .def_static("builtin", &LoadBuiltinTyre, py::arg("name"),
                  "A built-in property file by name (rtire.builtin_names()), e.g. 'mf61_car'.")
      .def_static("from_text", &LoadTyreText, py::arg("name"), py::arg("text"),
                  "Loads a property file given as text; `name` is used in messages.")
      .def_readonly("name", &Tyre::name, "As given: the path or builtin:NAME.")
      .def_readonly("text", &Tyre::text, "The whole property file.")
      .def_readonly("warnings", &Tyre::warnings, "The parser's warning lines (unknown keys, ...), '' if none.")
      .def_property_readonly(
          "law", [](const Tyre& t) { return std::string(ModelName(t.model.kind)); },
          "The force law: 'harty', 'mf', 'linear', 'hsri', 'fiala', 'foundation' or 'brush'.")
      .def_property_readonly("geometry", &Geometry,
                             "Unloaded radius R0_m (m), width_m (m), crown_radius_m (m), Kz_Npm (N/m), Cz_Nspm "
                             "(N s/m), vx_low_mps (m/s), Fz_rated_N (N).")
      .def("_evaluate", &Evaluate, py::arg("Fz_N"), py::arg("kappa"), py::arg("alpha_rad"), py::arg("gamma_rad"),
           py::arg("vx_mps"), py::arg("omega_radps"), py::arg("omega_given"), py::arg("p_pa"), py::arg("phit_1pm"),
           py::arg("mu_road"), py::arg("all"), py::arg("out"),
           "The law over arrays of one shape (rtire.Tyre.evaluate broadcasts them first).")
      .def("__repr__", [](const Tyre& t) { return "rtire.Tyre('" + t.name + "', law='" + ModelName(t.model.kind) + "')"; });
  m.def(
      "builtin_names",
      [] {
        std::vector<std::string> v;
        for (std::size_t i = 0; i < kBuiltinTyreCount; ++i) v.emplace_back(kBuiltinTyres[i].name);
        return v;
      },
      "The names of the built-in property files (data/tyres/*.tir).");
  std::vector<std::string> extras;
  for (const ExtraField& e : kExtras) extras.emplace_back(e.name);
  m.attr("EXTRA_NAMES") = extras;
}

}  // namespace rtire::python
