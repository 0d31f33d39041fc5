#include "rtire/models.h"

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
  }
  return "none";
}

ModelKind ModelFromName(std::string_view name) noexcept {
  for (const ModelKind k : {ModelKind::kHarty, ModelKind::kMagicFormula}) {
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
  return ModelKind::kNone;
}

Status LoadModel(tir::Document& doc, Model& out, LoadError& err, ModelKind force_kind) noexcept {
  const ModelKind kind = force_kind != ModelKind::kNone ? force_kind : DetectModel(doc);
  Model m;
  m.kind = kind;
  Status s = Status::kUnsupported;
  switch (kind) {
    case ModelKind::kHarty: s = harty::Load(doc, m.harty, err); break;
    case ModelKind::kMagicFormula: s = mf::Load(doc, m.mf, err); break;
    case ModelKind::kNone: {
      const tir::Entry* e = doc.Find("MODEL", "PROPERTY_FILE_FORMAT");
      err = LoadError{Status::kUnsupported, e != nullptr ? e->line : 0, "PROPERTY_FILE_FORMAT",
                      "cannot tell the tyre model from [MODEL] (FUNCTION_NAME, "
                      "PROPERTY_FILE_FORMAT, FITTYP); choose one with --model"};
      return err.status;
    }
  }
  if (s == Status::kOk) out = m;
  return s;
}

ForceOutput Evaluate(const Model& m, const SlipInput& in) noexcept {
  switch (m.kind) {
    case ModelKind::kHarty: return harty::Evaluate(m.harty, in);
    case ModelKind::kMagicFormula: return mf::Evaluate(m.mf, in);
    case ModelKind::kNone: break;
  }
  ForceOutput out;
  out.health.Raise(Health::kAirborne);
  return out;
}

Real VerticalForce(const Model& m, Real pen_m, Real pen_rate_mps, const SlipInput& in) noexcept {
  (void)in;
  if (!(pen_m > 0)) return Real(0);
  switch (m.kind) {
    case ModelKind::kHarty: return harty::VerticalForce(m.harty, pen_m, pen_rate_mps);
    case ModelKind::kMagicFormula: return mf::VerticalForce(m.mf, pen_m, pen_rate_mps, in);
    case ModelKind::kNone: break;
  }
  return Real(0);
}

ModelGeometry Geometry(const Model& m) noexcept {
  ModelGeometry g;
  switch (m.kind) {
    case ModelKind::kHarty:
      g.R0_m = m.harty.R0_m;
      g.width_m = m.harty.width_m;
      g.Kz_Npm = m.harty.Kz_Npm;
      g.Cz_Nspm = m.harty.Cz_Nspm;
      break;
    case ModelKind::kMagicFormula:
      g.R0_m = m.mf.UNLOADED_RADIUS;
      g.width_m = m.mf.WIDTH;
      g.Kz_Npm = m.mf.VERTICAL_STIFFNESS;
      g.Cz_Nspm = m.mf.VERTICAL_DAMPING;
      g.vx_low_mps = m.mf.VXLOW;
      break;
    case ModelKind::kNone: break;
  }
  return g;
}

bool TakesRunningDirectionKappa(ModelKind k) noexcept {
  return k == ModelKind::kHarty || k == ModelKind::kMagicFormula;
}

}  // namespace rtire
