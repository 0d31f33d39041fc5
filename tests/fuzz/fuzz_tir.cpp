// Fuzz target: .tir text -> parse -> load as every law (and as detected) -> evaluate at a set of
// operating points -> 20 tyre steps. Contract: no crash, no sanitizer finding; a loaded model's
// outputs are finite at every operating point; the steps keep the runtime contract
// (fuzz_common.h).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz_common.h"
#include "rtire/law_load.h"
#include "rtire/model.h"
#include "rtire/tir.h"
#include "rtire/tire.h"

namespace rtire::fuzz {
namespace {

constexpr ModelKind kKinds[] = {ModelKind::kNone,   KindOf<harty::Params>(), KindOf<mf::Params>(),
                                KindOf<linear::Params>(), KindOf<hsri::Params>(),  KindOf<fiala::Params>(),
                                KindOf<foundation::Params>(), KindOf<brush::Params>()};

// Operating points: load N, kappa, alpha rad, gamma rad, vx m/s (spin from the slip).
struct Point {
  double Fz_N, kappa, alpha_rad, gamma_rad, vx_mps;
};
constexpr Point kPoints[] = {{4000, 0, 0, 0, 20},       {4000, 0.1, 0.05, 0.02, 20},
                             {8000, -1, -0.3, 0, 5},     {0, 0.2, 0.1, 0, 10},
                             {1e5, 5, 1.2, 0.5, -3},     {2000, 0.05, -0.1, -0.1, 0},
                             {500, -0.5, 1.5, 3, 1e-3}};

void EvaluateAll(const Model& m) {
  for (const Point& p : kPoints) {
    SlipInput s;
    s.Fz_N = p.Fz_N;
    s.kappa = p.kappa;
    s.alpha_rad = p.alpha_rad;
    s.gamma_rad = p.gamma_rad;
    s.vx_mps = p.vx_mps;
    s.phit_1pm = 0.01;
    const ForceOutput f = Evaluate(m, MakeSteadyState(s));
    Check(Finite(f), "Evaluate gave a non-finite output");
    const ForceOutput w = Evaluate(m, MakeSteadyState(s), Outputs::kWrench);
    Check(Finite(w), "Evaluate (wrench only) gave a non-finite output");
  }
}

void Steps(const Model& m) {
  Tire t;
  TireConfig cfg;
  cfg.diagnostics = kDiagAll;
  if (t.Configure(m, cfg, Dt{}) != Status::kOk) return;
  const ModelGeometry g = Geometry(m);
  const double pen_m = g.Kz_Npm > 0 ? 4000 / g.Kz_Npm : 0.01;
  StepRecord out;
  for (int i = 0; i < 20; ++i) {
    const double t_s = 1e-3 * i;
    (void)StepChecked(t, Rolling(g, 15, pen_m, t_s, 0.01 * (i - 10), 0.02 * (i % 7 - 3)), out);
  }
}

tir::Document& Doc() {
  static tir::Document doc;  // ~130 KB: static, not on the stack
  return doc;
}

}  // namespace
}  // namespace rtire::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rtire;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  tir::Document& doc = fuzz::Doc();
  for (const ModelKind kind : fuzz::kKinds) {
    // Parsed again for each law: a loader adds warnings to the document.
    if (doc.Parse(text).status != Status::kOk) return 0;
    Model m;
    LoadError err;
    if (LoadModel(doc, m, err, kind) != Status::kOk) continue;
    fuzz::EvaluateAll(m);
    fuzz::Steps(m);
  }
  return 0;
}
