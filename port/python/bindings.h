// rtire for Python: what the binding's translation units share (docs/python.md). The module
// `rtire._rtire` is the C++ half of the package `rtire`; the Python half (rtire/__init__.py)
// broadcasts the inputs with numpy and gives the results their documented shape.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <stdexcept>
#include <string>

#include "rtire/model.h"

namespace rtire::python {

namespace py = pybind11;

/// A property file rejected by the parser or the law: raised as rtire.LoadError with these fields.
struct LoadFailure : std::runtime_error {
  LoadFailure(const std::string& message, std::string key_, int line_, int column_, std::string status_)
      : std::runtime_error(message), key(std::move(key_)), line(line_), column(column_), status(std::move(status_)) {}
  std::string key;     ///< the property-file key concerned, "" if none
  int line = 0;        ///< 1-based line, 0 if none
  int column = 0;      ///< 1-based column, 0 if none
  std::string status;  ///< rtire::ToString(Status): "parse error", "missing key", ...
};

/// A loaded tyre: the property text (a Tire re-reads it through the C ABI) and the law.
struct Tyre {
  std::string name;      ///< as given: a path, or builtin:NAME
  std::string text;      ///< the whole property file
  Model model{};         ///< the law's parameters
  std::string warnings;  ///< "NAME:LINE: warning: KEY: message" lines of the parse
};

/// Parses and loads `text` (named `name` in messages); throws LoadFailure.
Tyre LoadTyreText(const std::string& name, std::string text);

/// One double array per input, every one of the same shape (rtire/__init__.py broadcasts them;
/// strides may be 0). Read-only views: nothing is copied.
using InArray = py::array_t<double, py::array::forcecast>;

void BindTyre(py::module_& m);
void BindTire(py::module_& m);
void BindDrive(py::module_& m);
void BindRig(py::module_& m);

}  // namespace rtire::python
