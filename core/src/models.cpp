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
  Model m;
  m.kind = kind;
  Status s = Status::kUnsupported;
  switch (kind) {
    case ModelKind::kHarty: s = harty::Load(doc, m.harty, err); break;
    case ModelKind::kMagicFormula: s = mf::Load(doc, m.mf, err); break;
    case ModelKind::kLinear: m.linear = linear::Params{}; s = linear::Load(doc, m.linear, err); break;
    case ModelKind::kHsri: m.hsri = hsri::Params{}; s = hsri::Load(doc, m.hsri, err); break;
    case ModelKind::kFiala: m.fiala = fiala::Params{}; s = fiala::Load(doc, m.fiala, err); break;
    case ModelKind::kFoundation: m.foundation = foundation::Params{}; s = foundation::Load(doc, m.foundation, err); break;
    case ModelKind::kBrush: m.brush = brush::Params{}; s = brush::Load(doc, m.brush, err); break;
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

ForceOutput Evaluate(const Model& m, const SlipInput& in, Outputs outputs) noexcept {
  switch (m.kind) {
    case ModelKind::kHarty: return harty::Evaluate(m.harty, in, outputs);
    case ModelKind::kMagicFormula: return mf::Evaluate(m.mf, in, m.mf.options, outputs);
    case ModelKind::kLinear: return linear::Evaluate(m.linear, in);
    case ModelKind::kHsri: return hsri::Evaluate(m.hsri, in);
    case ModelKind::kFiala: return fiala::Evaluate(m.fiala, in);
    case ModelKind::kFoundation: return foundation::Evaluate(m.foundation, in);
    case ModelKind::kBrush: return brush::Evaluate(m.brush, in);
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
    case ModelKind::kLinear: return linear::VerticalForce(m.linear, pen_m, pen_rate_mps);
    case ModelKind::kHsri: return hsri::VerticalForce(m.hsri, pen_m, pen_rate_mps);
    case ModelKind::kFiala: return fiala::VerticalForce(m.fiala, pen_m, pen_rate_mps);
    case ModelKind::kFoundation: return foundation::VerticalForce(m.foundation, pen_m, pen_rate_mps);
    case ModelKind::kBrush: return brush::VerticalForce(m.brush, pen_m, pen_rate_mps);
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
    case ModelKind::kLinear:
      g.R0_m = m.linear.R0_m;
      g.width_m = m.linear.width_m;
      g.Kz_Npm = m.linear.Kz_Npm;
      g.Cz_Nspm = m.linear.Cz_Nspm;
      break;
    case ModelKind::kHsri:
      g.R0_m = m.hsri.R0_m;
      g.width_m = m.hsri.width_m;
      g.Kz_Npm = m.hsri.c1_Npm;
      g.Cz_Nspm = m.hsri.Cz_Nspm;
      break;
    case ModelKind::kFiala:
      g.R0_m = m.fiala.R0_m;
      g.width_m = m.fiala.width_m;
      g.Kz_Npm = m.fiala.Kz_Npm;
      g.Cz_Nspm = m.fiala.Cz_Nspm;
      break;
    case ModelKind::kFoundation:
      g.R0_m = m.foundation.R0_m;
      g.width_m = m.foundation.width_m;
      g.Kz_Npm = m.foundation.Kz_Npm;
      g.Cz_Nspm = m.foundation.Cz_Nspm;
      break;
    case ModelKind::kBrush:
      g.R0_m = m.brush.R0_m;
      g.width_m = m.brush.width_m;
      g.Kz_Npm = m.brush.Kz_Npm;
      g.Cz_Nspm = m.brush.Cz_Nspm;
      break;
    case ModelKind::kNone: break;
  }
  return g;
}

}  // namespace rtire
