// rtire: every force law behind one value type. `Model` is a tagged union of the laws'
// trivially copyable prepared parameters (no heap, no virtual calls), so the runtime, the rig and
// `rtire eval` work with any law. Each law is a module (rtire/laws/NAME.h and
// core/laws/src/NAME.cpp); core/laws/src/model.cpp is the registry, the one place that
// dispatches on the kind. How to add a law: docs/conventions.md, "Adding a law".
#pragma once

#include <cstdint>
#include <new>
#include <string_view>
#include <type_traits>

#include "rtire/load_error.h"
#include "rtire/law.h"
#include "rtire/law_list.h"

namespace rtire {

/// Which law a Model holds. The values come from the law list (rtire/law_list.h): kNone is 0,
/// the laws follow in the list's order. Outside the list's file a law's kind is written
/// KindOf<harty::Params>(), so that no other file enumerates the laws.
enum class ModelKind : std::uint8_t {
  kNone = 0,
#define RTIRE_LAW_KIND(Kind, ns) k##Kind,
  RTIRE_LAW_LIST(RTIRE_LAW_KIND)
#undef RTIRE_LAW_KIND
};

/// Name used on the command line and in files: the law's namespace ("harty", "mf", ...);
/// "none" for kNone.
const char* ModelName(ModelKind k) noexcept;
/// Parses a model name (case-insensitive); kNone if unknown.
ModelKind ModelFromName(std::string_view name) noexcept;

/// Any law's prepared parameters (rtire/law.h, "Prepared"), tagged with its kind (one member per
/// law of the list, named as the law's namespace: m.harty, m.mf, ...). Trivially copyable: no
/// heap, no virtual calls. A member is a Params with the law's derived values: after editing
/// its parameters in place, Prepare(m).
struct Model {
  ModelKind kind = ModelKind::kNone;
  union {
#define RTIRE_LAW_MEMBER(Kind, ns) ns::Prepared ns;
    RTIRE_LAW_LIST(RTIRE_LAW_MEMBER)
#undef RTIRE_LAW_MEMBER
  };
  Model() noexcept : harty() {}
};

/// The kind of the law whose parameters are P (harty::Params -> its ModelKind).
template <class P>
constexpr ModelKind KindOf() noexcept;
#define RTIRE_LAW_KIND_OF(Kind, ns) \
  template <>                       \
  constexpr ModelKind KindOf<ns::Params>() noexcept { return ModelKind::k##Kind; }
RTIRE_LAW_LIST(RTIRE_LAW_KIND_OF)
#undef RTIRE_LAW_KIND_OF

/// MakeModel(p): a Model holding law p, prepared in place (ns::PrepareInPlace on the Model's
/// member, whose lifetime starts value-initialised). ParamsOf<P>(m): the parameters
/// of law P that m holds, or nullptr when m holds another law (or none); after editing them
/// through the non-const form, Prepare(m).
#define RTIRE_LAW_ACCESS(Kind, ns)                                                  \
  inline Model MakeModel(const ns::Params& p) noexcept {                            \
    Model m;                                                                        \
    m.kind = ModelKind::k##Kind;                                                    \
    ::new (static_cast<void*>(&m.ns)) ns::Prepared();                               \
    static_cast<ns::Params&>(m.ns) = p;                                             \
    ns::PrepareInPlace(m.ns);                                                       \
    return m;                                                                       \
  }                                                                                 \
  inline const ns::Params* ParamsOf(const Model& m, const ns::Params*) noexcept {   \
    return m.kind == ModelKind::k##Kind ? &m.ns : nullptr;                          \
  }                                                                                 \
  inline ns::Params* ParamsOf(Model& m, const ns::Params*) noexcept {               \
    return m.kind == ModelKind::k##Kind ? &m.ns : nullptr;                          \
  }
RTIRE_LAW_LIST(RTIRE_LAW_ACCESS)
#undef RTIRE_LAW_ACCESS
template <class P>
const P* ParamsOf(const Model& m) noexcept {
  return ParamsOf(m, static_cast<const P*>(nullptr));
}
template <class P>
P* ParamsOf(Model& m) noexcept {
  return ParamsOf(m, static_cast<const P*>(nullptr));
}

static_assert(std::is_trivially_copyable_v<Model>, "snapshot/replay copy models by value");

/// Derives the active law's values from its parameters again, in place (ns::PrepareInPlace),
/// after an edit of m's parameters in place. Nothing for kNone.
void Prepare(Model& m) noexcept;

/// Mounts the tyre on one side of a vehicle (left corners mf::Side::kLeft, right kRight): a law
/// whose file is handed (the Magic Formula's TYRESIDE LEFT or RIGHT) is mirrored from the file's
/// side as ADAMS does (mf::Mount); kAsFile gives the file's own orientation. Laws without
/// sidedness (Harty, linear, HSRI, Fiala, foundation, brush, and MF files with TYRESIDE
/// 'UNKNOWN' or 'SYMMETRIC') are unchanged. Idempotent. True when the law is handed.
bool MountOnSide(Model& m, mf::Side side) noexcept;
/// The side the model describes now (mf::MountedSide); kAsFile for a law without sidedness.
mf::Side MountedSide(const Model& m) noexcept;
/// "left", "right" or "as file" (static storage).
const char* SideName(mf::Side side) noexcept;

/// Checks the active law's parameters as loading does (the law's Validate: harty::Validate, ...),
/// e.g. for a model that did not come from LoadModel (rtire/model_blob.h). kUnsupported for kNone.
Status ValidateModel(const Model& m, LoadError& err) noexcept;

/// Steady-state force law of any model, after SanitizeSlipInput. `outputs` selects whether the
/// extras are computed (model.h Outputs).
ForceOutput Evaluate(const Model& m, const SlipInput& in, Outputs outputs = Outputs::kAll) noexcept;

/// The law's runtime properties at zero slip (R_e, relaxation lengths, slip stiffnesses,
/// saturation slips) without evaluating forces: equal, bit for bit, to
/// Evaluate(m, MakeSteadyState(s)).extras for a SlipInput s with zero slips and these fields
/// (omega_given = true). The inputs are sanitised as SanitizeSlipInput does. A few
/// multiplications for Harty and the simple laws; the Magic Formula uses its own R_e, K and sigma
/// equations (mf::ZeroSlipProperties). kNone: all zero.
RuntimeProperties ZeroSlipProperties(const Model& m, Real Fz_N, Real gamma_rad, Real vx_mps,
                                     Real omega_radps, Real p_pa, Real mu_road) noexcept;

/// Vertical law of any model: load from penetration (m, > 0 in contact) and its rate (m/s,
/// > 0 compressing), N, >= 0. Slip-dependent terms (MF 6.2) use `in` where the law has them.
Real VerticalForce(const Model& m, Real pen_m, Real pen_rate_mps, const SlipInput& in) noexcept;

/// The physical facts the law states of itself (law.h LawTraits); the defaults for kNone.
LawTraits Traits(const Model& m) noexcept;

/// The law's geometry and vertical properties (law.h ModelGeometry).
ModelGeometry Geometry(const Model& m) noexcept;

}  // namespace rtire
