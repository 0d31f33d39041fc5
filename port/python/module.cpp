// rtire for Python: the extension module rtire._rtire (docs/python.md). The package rtire
// (port/python/rtire/__init__.py) re-exports it with the numpy-facing signatures.
#include "bindings.h"
#include "rtire/status.h"

PYBIND11_MODULE(_rtire, m) {
  namespace py = pybind11;
  m.doc() = "rtire's C++ half: tyres, the law over arrays, the runtime, drive and rig (see the rtire package).";
  m.attr("__version__") = RTIRE_VERSION_STRING;
  py::dict bits;
  for (std::uint32_t b = 1; b <= rtire::Health::kRejected; b <<= 1) {
    char name[64];
    rtire::FormatHealth(rtire::Health{b}, name, sizeof name);
    bits[name] = b;
  }
  m.attr("HEALTH_BITS") = bits;
  rtire::python::BindTyre(m);
  rtire::python::BindTire(m);
  rtire::python::BindDrive(m);
  rtire::python::BindRig(m);
}
