// rtire: every force law behind one value type. `Model` is a tagged union of the laws'
// trivially copyable parameter structs (no heap, no virtual calls), so the runtime, the rig and
// `rtire eval` work with any law. Each law is a module (rtire/models/NAME.h and
// core/src/models/NAME.cpp); core/src/models.cpp is the registry, the one place that dispatches
// on the kind. How to add a law: docs/conventions.md, "Adding a law".
#pragma once

#include <cstdint>
#include <string_view>
#include <type_traits>

#include "rtire/load_error.h"
#include "rtire/model.h"
#include "rtire/models/harty.h"
#include "rtire/models/mf.h"
#include "rtire/models/brush.h"
#include "rtire/models/fiala.h"
#include "rtire/models/foundation.h"
#include "rtire/models/hsri.h"
#include "rtire/models/linear.h"

namespace rtire {

enum class ModelKind : std::uint8_t {
  kNone = 0,
  kHarty,
  kMagicFormula,  ///< MF 5.2 / 6.1 / 6.2; the version is mf::Params::version
  kLinear,
  kHsri,
  kFiala,
  kFoundation,
  kBrush,
};

/// Name used on the command line and in files ("harty", ...); "none" for kNone.
const char* ModelName(ModelKind k) noexcept;
/// Parses a model name (case-insensitive); kNone if unknown.
ModelKind ModelFromName(std::string_view name) noexcept;

struct Model {
  ModelKind kind = ModelKind::kNone;
  union {
    harty::Params harty;
    mf::Params mf;
    linear::Params linear;
    hsri::Params hsri;
    fiala::Params fiala;
    foundation::Params foundation;
    brush::Params brush;
  };
  Model() noexcept : harty() {}
};
static_assert(std::is_trivially_copyable_v<Model>, "snapshot/replay copy models by value");

/// Reads the model the file declares (or `force_kind` if not kNone). Errors name key and line.
Status LoadModel(tir::Document& doc, Model& out, LoadError& err,
                 ModelKind force_kind = ModelKind::kNone) noexcept;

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

/// Detects the law from [MODEL] keys (FUNCTION_NAME, PROPERTY_FILE_FORMAT, FITTYP).
ModelKind DetectModel(const tir::Document& doc) noexcept;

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

/// The law's geometry and vertical properties (model.h ModelGeometry).
ModelGeometry Geometry(const Model& m) noexcept;

}  // namespace rtire
