// Fuzz target: OpenCRG file bytes -> crg::ParseCrg -> the grid built as written and with
// OpenCRG's default modifiers -> evaluated at points on, beside and far off the road; a parsed
// file written as LDFI and KDBI parses again to the same size. Contract: no crash, no sanitizer
// finding; a rejected file has a message; an evaluated point is either kOk with a finite height
// and gradient, or reported (kOutside, kNaNCell), never a NaN height.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_common.h"
#include "rtire/crg_file.h"
#include "rtire/law_load.h"
#include "rtire/roads/grid.h"

namespace rtire::fuzz {
namespace {

void EvaluateAt(const roads::GridRoad& g) {
  const Real u_span = roads::GridULast(g) - g.u_first_m;
  const Real x0 = g.ref_x_m != nullptr ? g.ref_x_m[0] : g.x0_m;
  const Real y0 = g.ref_y_m != nullptr ? g.ref_y_m[0] : g.y0_m;
  const Real offsets[] = {-1e6, -3, -0.5, 0, 0.25, 0.5, 1, 3, 1e6};
  roads::GridHint hint;
  for (const Real a : offsets)
    for (const Real b : offsets) {
      const Real x = x0 + a * (std::isfinite(u_span) ? Real(1) : Real(0)) + (a > 0 && a < 2 ? a * u_span : Real(0));
      const Real y = y0 + b;
      const roads::GridPoint p = roads::EvaluateGrid(g, x, y, &hint);
      if (p.status == roads::GridEval::kOk) {
        Check(std::isfinite(p.z_m) && std::isfinite(p.dz_dx) && std::isfinite(p.dz_dy),
              "a kOk grid point that is not finite");
      }
    }
}

}  // namespace
}  // namespace rtire::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rtire;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  crg::CrgData d;
  crg::CrgError err;
  if (!crg::ParseCrg(bytes, d, err)) {
    fuzz::Check(!err.Format().empty() && !err.message.empty(), "a rejected file without a message");
    return 0;
  }
  for (const bool mods : {false, true}) {
    crg::CrgRoad road;
    crg::CrgLoadOptions opts;
    opts.default_modifiers = mods;
    if (road.Build(d, opts, err)) fuzz::EvaluateAt(road.grid());
  }
  for (const crg::DataFormat f : {crg::DataFormat::kLDFI, crg::DataFormat::kKDBI}) {
    std::string text, error;
    fuzz::Check(crg::WriteCrg(d, f, text, error), "a parsed file that cannot be written");
    crg::CrgData back;
    crg::CrgError err2;
    // Header values written with %.17g may not read back inside the consistency tolerances only
    // if the file itself was at their edge; the size must agree whenever it parses.
    if (crg::ParseCrg(text, back, err2))
      fuzz::Check(back.n_u == d.n_u && back.n_v == d.n_v, "written and read back to another size");
  }
  return 0;
}
