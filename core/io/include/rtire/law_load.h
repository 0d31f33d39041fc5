// rtire::io: reading property files into laws. Every law's Load (its keys, dimensions and
// defaults; errors with key and line), the detection of the law a file declares, and LoadModel.
// The laws themselves (core/laws) do not depend on the .tir parser; a program that only runs a
// tyre from a model blob (rtire/model_blob.h) or from parameters set in code links no reader.
#pragma once

#include <cstdint>

#include "rtire/load_error.h"
#include "rtire/model.h"
#include "rtire/tir.h"

namespace rtire {

namespace harty {
/// Load options: what the reader should do beyond the original's behaviour.
struct LoadOptions {
  bool signed_kB = false;  ///< use SCALE_FACTOR_DIM with its sign (B falls with load)
};

/// Reads and validates a Harty property file (FUNCTION_NAME containing TYR501, or
/// PROPERTY_FILE_FORMAT 'HARTY'/'USER' with Harty keys). Returns kOk or the first error with key
/// and line; warnings (negative SCALE_FACTOR_DIM, unknown keys) go to the document.
Status Load(tir::Document& doc, Params& out, LoadError& err, LoadOptions opt = {}) noexcept;
}  // namespace harty

namespace mf {
/// Load options: what the reader does beyond reading.
struct LoadOptions {
  /// Mount side. If it differs from the file's TYRESIDE, the asymmetric coefficients are
  /// mirrored (y -> -y; list in docs/magic-formula.md). kAsFile: no mirroring (MFeval).
  Side mount_side = Side::kAsFile;
  Options options{};  ///< stored in Params::options; USE_MODE units digit 5 turns turn_slip on
  /// false: skip Validate, so that a file with invalid values can still be read for
  /// CheckCoefficients (`rtire tir check`). Never evaluate such parameters.
  bool validate = true;
};

/// Version a document declares (FITTYP, else PROPERTY_FILE_FORMAT); false if none is usable.
/// On false, `why` names the problem and `key` the key (FITTYP or PROPERTY_FILE_FORMAT).
bool DetectVersion(const tir::Document& doc, Version& v, std::int32_t& fittyp, const char*& why,
                   const char*& key) noexcept;

/// Reads and validates an MF property file. Returns kOk or the first error with key and line
/// (unsupported FITTYP / USE_MODE: kUnsupported). Warnings go to the document.
Status Load(tir::Document& doc, Params& out, LoadError& err, LoadOptions opt = {}) noexcept;
}  // namespace mf

namespace linear {
/// Reads and validates a linear property file; kOk or the first error with key and line.
Status Load(tir::Document& doc, Params& out, LoadError& err) noexcept;
}  // namespace linear

namespace hsri {
/// Reads and validates an HSRI property file; kOk or the first error with key and line.
Status Load(tir::Document& doc, Params& out, LoadError& err) noexcept;
}  // namespace hsri

namespace fiala {
/// Reads and validates a Fiala property file; kOk or the first error with key and line.
Status Load(tir::Document& doc, Params& out, LoadError& err) noexcept;
}  // namespace fiala

namespace foundation {
/// Reads and validates an elastic-foundation property file; kOk or the first error with key and line.
Status Load(tir::Document& doc, Params& out, LoadError& err) noexcept;
}  // namespace foundation

namespace brush {
/// Reads and validates a brush property file; kOk or the first error with key and line.
Status Load(tir::Document& doc, Params& out, LoadError& err) noexcept;
}  // namespace brush

/// Every law's Declares(doc): true when the file's [MODEL] keys (FUNCTION_NAME,
/// PROPERTY_FILE_FORMAT, FITTYP) say it is this law's. DetectModel asks in the list's order.
#define RTIRE_LAW_DECLARES(Kind, ns) \
  namespace ns {                     \
  bool Declares(const tir::Document& doc) noexcept; \
  }
RTIRE_LAW_LIST(RTIRE_LAW_DECLARES)
#undef RTIRE_LAW_DECLARES

/// Reads the model the file declares (or `force_kind` if not kNone). Errors name key and line.
Status LoadModel(tir::Document& doc, Model& out, LoadError& err,
                 ModelKind force_kind = ModelKind::kNone) noexcept;

/// Detects the law from [MODEL] keys (FUNCTION_NAME, PROPERTY_FILE_FORMAT, FITTYP).
ModelKind DetectModel(const tir::Document& doc) noexcept;

}  // namespace rtire
