// The registry's one dispatch on the model kind (private to core/src), used by the registry
// core/src/models.cpp and by the model blob (core/src/model_blob.cpp).
#pragma once

#include "rtire/models.h"

namespace rtire {

// The registry: the only place that knows which laws exist. VisitLaw's switch is the one
// dispatch; every function of models.cpp calls the law module's function of the same name (found by
// argument-dependent lookup in the law's namespace: harty::Evaluate, linear::Geometry, ...).
// Adding a law: its module (rtire/models/NAME.h + core/src/models/NAME.cpp with Load, Evaluate,
// VerticalForce, Geometry, ZeroSlipProperties), its ModelKind and Model member (models.h), a
// name in ModelName, a line in VisitLaw and in LoadModel's switch, and its detection in DetectModel.
// M: Model or const Model; f(params) is called with the active law's parameters; R{} for kNone.
template <class R, class M, class F>
R VisitLaw(M& m, F&& f) noexcept {
  switch (m.kind) {
    case ModelKind::kHarty: return f(m.harty);
    case ModelKind::kMagicFormula: return f(m.mf);
    case ModelKind::kLinear: return f(m.linear);
    case ModelKind::kHsri: return f(m.hsri);
    case ModelKind::kFiala: return f(m.fiala);
    case ModelKind::kFoundation: return f(m.foundation);
    case ModelKind::kBrush: return f(m.brush);
    case ModelKind::kNone: break;
  }
  return R{};
}

}  // namespace rtire
