// Which law a property file declares, and LoadModel: the law's Params read by its Load, then
// prepared.
#include "rtire/law_load.h"

#include <new>
#include <type_traits>

#include "visit_law.h"  // the registry's dispatch
#include "rtire/tir.h"

namespace rtire {
namespace {

// p's derived values from the parameters just read, in place (the law's PrepareInPlace). Out of
// line, so that its locals are on the stack only after the reader has returned (a target's
// start-up stack budget).
template <class Prepared>
[[gnu::noinline]] void PrepareRead(Prepared& p) noexcept {
  PrepareInPlace(p);
}

}  // namespace

ModelKind DetectModel(const tir::Document& doc) noexcept {
  // The list's order: the first law whose reader says the file is its own.
#define RTIRE_LAW_DETECT(Kind, ns) \
  if (ns::Declares(doc)) return ModelKind::k##Kind;
  RTIRE_LAW_LIST(RTIRE_LAW_DETECT)
#undef RTIRE_LAW_DETECT
  return ModelKind::kNone;
}

Status LoadModel(tir::Document& doc, Model& out, LoadError& err, ModelKind force_kind) noexcept {
  const ModelKind kind = force_kind != ModelKind::kNone ? force_kind : DetectModel(doc);
  if (kind == ModelKind::kNone) {
    const tir::Entry* e = doc.Find("MODEL", "PROPERTY_FILE_FORMAT");
    err = LoadError{Status::kUnsupported, e != nullptr ? e->line : 0, "PROPERTY_FILE_FORMAT",
                    "cannot tell the tyre model from [MODEL] (FUNCTION_NAME, "
                    "PROPERTY_FILE_FORMAT, FITTYP); choose one with --model"};
    return err.status;
  }
  Model m;
  m.kind = kind;
  // The law's Prepared made the union's active member with its defaults, its Params read (the
  // law's Load), then prepared.
  const Status s = VisitLaw<Status>(m, [&doc, &err](auto& p) noexcept {
    ::new (static_cast<void*>(&p)) std::decay_t<decltype(p)>();  // starts the member's lifetime
    const Status read = Load(doc, p, err);
    if (read == Status::kOk) PrepareRead(p);
    return read;
  });
  if (s == Status::kOk) out = m;
  return s;
}

}  // namespace rtire
