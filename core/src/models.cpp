#include "rtire/models.h"

#include <type_traits>

#include "models/visit_law.h"  // the registry's dispatch
#include "models/law_common.h"
#include "models/runtime_entries.h"
#include "rtire/param_reader.h"
#include "rtire/tir.h"

namespace rtire {
namespace {

bool ContainsCi(std::string_view hay, std::string_view needle) noexcept {
  if (needle.size() > hay.size()) return false;
  for (std::size_t i = 0; i + needle.size() <= hay.size(); ++i)
    if (tir::NameEquals(hay.substr(i, needle.size()), needle)) return true;
  return false;
}

std::string_view StringValue(const tir::Document& doc, std::string_view key) noexcept {
  const tir::Entry* e = doc.Find("MODEL", key);
  return (e != nullptr && e->kind == tir::ValueKind::kString) ? e->text : std::string_view{};
}

}  // namespace

const char* ModelName(ModelKind k) noexcept {
  switch (k) {
    case ModelKind::kNone: return "none";
    case ModelKind::kHarty: return "harty";
    case ModelKind::kMagicFormula: return "mf";
    case ModelKind::kLinear: return "linear";
    case ModelKind::kHsri: return "hsri";
    case ModelKind::kFiala: return "fiala";
    case ModelKind::kFoundation: return "foundation";
    case ModelKind::kBrush: return "brush";
  }
  return "none";
}

ModelKind ModelFromName(std::string_view name) noexcept {
  for (const ModelKind k : {ModelKind::kHarty, ModelKind::kMagicFormula, ModelKind::kLinear,
                            ModelKind::kHsri, ModelKind::kFiala, ModelKind::kFoundation,
                            ModelKind::kBrush}) {
    if (tir::NameEquals(name, ModelName(k))) return k;
  }
  return ModelKind::kNone;
}

ModelKind DetectModel(const tir::Document& doc) noexcept {
  const std::string_view fn = StringValue(doc, "FUNCTION_NAME");
  const std::string_view fmt = StringValue(doc, "PROPERTY_FILE_FORMAT");
  if (ContainsCi(fn, "TYR501") || ContainsCi(fn, "HARTY") || tir::NameEquals(fmt, "HARTY"))
    return ModelKind::kHarty;
  // Magic Formula: any FITTYP (an unsupported one is rejected by mf::Load with its reason) or an
  // MF PROPERTY_FILE_FORMAT ('PAC2002', 'MF_05', ...).
  mf::Version v{};
  std::int32_t fittyp = 0;
  const char* why = "";
  const char* key = "";
  if (doc.Find("", "FITTYP") != nullptr || mf::DetectVersion(doc, v, fittyp, why, key))
    return ModelKind::kMagicFormula;
  if (tir::NameEquals(fmt, "RTIRE_LINEAR")) return ModelKind::kLinear;
  if (tir::NameEquals(fmt, "RTIRE_HSRI")) return ModelKind::kHsri;
  if (tir::NameEquals(fmt, "FIALA")) return ModelKind::kFiala;
  if (tir::NameEquals(fmt, "RTIRE_FOUNDATION")) return ModelKind::kFoundation;
  if (tir::NameEquals(fmt, "RTIRE_BRUSH")) return ModelKind::kBrush;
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
  // The law's Params made the union's active member with its defaults, then read (its Load).
  const Status s = VisitLaw<Status>(m, [&doc, &err](auto& p) noexcept {
    p = std::decay_t<decltype(p)>{};
    return Load(doc, p, err);
  });
  if (s == Status::kOk) out = m;
  return s;
}

bool MountOnSide(Model& m, mf::Side side) noexcept {
  return m.kind == ModelKind::kMagicFormula && mf::Mount(m.mf, side);
}

mf::Side MountedSide(const Model& m) noexcept {
  return m.kind == ModelKind::kMagicFormula ? mf::MountedSide(m.mf) : mf::Side::kAsFile;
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

ForceOutput EvaluateInRuntime(const Model& m, const SlipInput& in, Outputs outputs) noexcept {
  if (m.kind == ModelKind::kNone) return NoLaw();
  return VisitLaw<ForceOutput>(m, [&in, outputs](const auto& p) noexcept { return EvaluateInRuntime(p, in, outputs); });
}

Real VerticalForce(const Model& m, Real pen_m, Real pen_rate_mps, const SlipInput& in) noexcept {
  if (!(pen_m > 0)) return Real(0);
  return VisitLaw<Real>(m, [=, &in](const auto& p) noexcept { return VerticalForce(p, pen_m, pen_rate_mps, in); });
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
template <class Params>
RuntimeProperties ZeroSlipInRuntime(const Params& p, const ZeroSlipPoint& z) noexcept {
  return ZeroSlipProperties(p, z);
}
RuntimeProperties ZeroSlipInRuntime(const mf::Params& p, const ZeroSlipPoint& z) noexcept {
  return mf::ZeroSlipPropertiesInRuntime(p, z);
}

}  // namespace

RuntimeProperties ZeroSlipPropertiesInRuntime(const Model& m, const ZeroSlipPoint& z) noexcept {
  return VisitLaw<RuntimeProperties>(m, [&z](const auto& p) noexcept { return ZeroSlipInRuntime(p, z); });
}

}  // namespace rtire
