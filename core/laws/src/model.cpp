#include "rtire/model.h"

#include <type_traits>

#include "rtire/ascii.h"
#include "visit_law.h"  // the registry's dispatch
#include "law_common.h"
#include "runtime_entries.h"

namespace rtire {

const char* ModelName(ModelKind k) noexcept {
  switch (k) {
#define RTIRE_LAW_NAME(Kind, ns) \
  case ModelKind::k##Kind:       \
    return #ns;
    RTIRE_LAW_LIST(RTIRE_LAW_NAME)
#undef RTIRE_LAW_NAME
    case ModelKind::kNone:
      break;
  }
  return "none";
}

ModelKind ModelFromName(std::string_view name) noexcept {
#define RTIRE_LAW_FROM_NAME(Kind, ns) \
  if (ascii::EqualsIgnoringCase(name, #ns)) return ModelKind::k##Kind;
  RTIRE_LAW_LIST(RTIRE_LAW_FROM_NAME)
#undef RTIRE_LAW_FROM_NAME
  return ModelKind::kNone;
}

void Prepare(Model& m) noexcept {
  (void)VisitLaw<bool>(m, [](auto& p) noexcept {
    PrepareInPlace(p);  // in place: the member's other bytes stay as they are
    return true;
  });
}

bool MountOnSide(Model& m, mf::Side side) noexcept {
  return m.kind == KindOf<mf::Params>() && mf::Mount(m.mf, side);  // mirrors and prepares again
}

mf::Side MountedSide(const Model& m) noexcept {
  const mf::Params* p = ParamsOf<mf::Params>(m);
  return p != nullptr ? mf::MountedSide(*p) : mf::Side::kAsFile;
}

const char* SideName(mf::Side side) noexcept {
  switch (side) {
    case mf::Side::kLeft: return "left";
    case mf::Side::kRight: return "right";
    case mf::Side::kAsFile: break;
  }
  return "as file";
}

Status ValidateModel(const Model& m, LoadError& err) noexcept {
  const bool is_law = VisitLaw<bool>(m, [](const auto&) noexcept { return true; });
  if (!is_law) {  // kNone, or a value that names no law
    err = LoadError{Status::kUnsupported, 0, "", "the model kind names no law"};
    return err.status;
  }
  return VisitLaw<Status>(m, [&err](const auto& p) noexcept { return Validate(p, err); });
}

namespace {

ForceOutput NoLaw() noexcept {  // the output of the kind none: no force, airborne
  ForceOutput none;
  none.health.Raise(Health::kAirborne);
  return none;
}

}  // namespace

ForceOutput Evaluate(const Model& m, const SlipInput& in, Outputs outputs) noexcept {
  if (m.kind == ModelKind::kNone) return NoLaw();
  return VisitLaw<ForceOutput>(m, [&in, outputs](const auto& p) noexcept { return Evaluate(p, in, outputs); });
}

ForceOutput EvaluateInRuntime(const Model& m, const LawInput& in, Outputs outputs) noexcept {
  if (m.kind == ModelKind::kNone) return NoLaw();
  return VisitLaw<ForceOutput>(m, [&in, outputs](const auto& p) noexcept { return EvaluateInRuntime(p, in, outputs); });
}

Real VerticalForce(const Model& m, Real pen_m, Real pen_rate_mps, const SlipInput& in) noexcept {
  if (!(pen_m > 0)) return Real(0);
  return VisitLaw<Real>(m, [=, &in](const auto& p) noexcept { return VerticalForce(p, pen_m, pen_rate_mps, in); });
}

LawTraits Traits(const Model& m) noexcept {
  if (m.kind == ModelKind::kNone) return LawTraits{};
  return VisitLaw<LawTraits>(m, [](const auto& p) noexcept { return Traits(p); });
}

ModelGeometry Geometry(const Model& m) noexcept {
  return VisitLaw<ModelGeometry>(m, [](const auto& p) noexcept { return Geometry(p); });
}

RuntimeProperties ZeroSlipProperties(const Model& m, Real Fz_N, Real gamma_rad, Real vx_mps,
                                     Real omega_radps, Real p_pa, Real mu_road) noexcept {
  constexpr InputLimits lim{};  // every law sanitises with the default limits
  ZeroSlipPoint z;
  z.Fz_N = laws::Clean(Fz_N, Real(0), Real(0), lim.Fz_max_N);
  z.mu_road = laws::Clean(mu_road, Real(1), Real(0), lim.mu_road_max);
  // Sanitised by the laws that use them (the Magic Formula).
  z.gamma_rad = gamma_rad;
  z.vx_mps = vx_mps;
  z.omega_radps = omega_radps;
  z.p_pa = p_pa;
  return VisitLaw<RuntimeProperties>(m, [&z](const auto& p) noexcept { return ZeroSlipProperties(p, z); });
}

namespace {

// A law's zero-slip properties in the runtime: its public ones, except where its runtime entry
// differs (runtime_entries.h: the Magic Formula's, with its low-speed model off).
template <class Prepared>
RuntimeProperties ZeroSlipInRuntime(const Prepared& p, const ZeroSlipPoint& z) noexcept {
  return ZeroSlipProperties(p, z);
}
RuntimeProperties ZeroSlipInRuntime(const mf::Prepared& p, const ZeroSlipPoint& z) noexcept {
  return mf::ZeroSlipPropertiesInRuntime(p, z);
}

}  // namespace

RuntimeProperties ZeroSlipPropertiesInRuntime(const Model& m, const ZeroSlipPoint& z) noexcept {
  return VisitLaw<RuntimeProperties>(m, [&z](const auto& p) noexcept { return ZeroSlipInRuntime(p, z); });
}

}  // namespace rtire
