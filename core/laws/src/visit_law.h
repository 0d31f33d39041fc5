// The registry's one dispatch on the model kind (private to core), used by the registry
// (core/laws/src/model.cpp), the readers (core/io/src/model_load.cpp) and the model blob.
#pragma once

#include "rtire/model.h"

namespace rtire {

// The registry: VisitLaw's switch, generated from the law list (rtire/law_list.h), is the one
// dispatch; every function of model.cpp calls the law's function of the same name (found by
// argument-dependent lookup in the law's namespace: harty::Evaluate, linear::Geometry, ...).
// M: Model or const Model; f(params) is called with the active law's parameters; R{} for kNone.
template <class R, class M, class F>
R VisitLaw(M& m, F&& f) noexcept {
  switch (m.kind) {
#define RTIRE_LAW_CASE(Kind, ns) \
  case ModelKind::k##Kind:       \
    return f(m.ns);
    RTIRE_LAW_LIST(RTIRE_LAW_CASE)
#undef RTIRE_LAW_CASE
    case ModelKind::kNone:
      break;
  }
  return R{};
}

}  // namespace rtire
