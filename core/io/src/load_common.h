// Private helpers of the laws' readers (core/io/src/load_*.cpp): a table-driven key reader, the
// header blocks every law accepts, and the common tail of a Load. Not a public header.
#pragma once

#include <cstddef>
#include <string_view>

#include "law_common.h"  // Reject
#include "rtire/param_reader.h"
#include "rtire/tir.h"

namespace rtire::laws {

/// One numeric key of a law's property file: where it lives, its dimension, whether it is
/// mandatory, and its default (SI) when optional.
template <typename P>
struct KeySpec {
  const char* block;
  const char* key;
  tir::Dim dim;
  Real P::*field;
  bool required;
  double fallback;
};

/// Reads every key of the table into p; stops at the first error (kept in r).
template <typename P, std::size_t N>
bool ReadKeys(ParamReader& r, const KeySpec<P> (&specs)[N], P& p) noexcept {
  for (const KeySpec<P>& s : specs) {
    double v = 0.0;
    const bool ok = s.required ? r.Required(s.block, s.key, s.dim, v)
                               : r.Optional(s.block, s.key, s.dim, v, s.fallback);
    if (!ok) return false;
    p.*s.field = static_cast<Real>(v);
  }
  return true;
}

/// Marks the header blocks and [MODEL] identification keys every rtire law accepts.
inline void MarkCommonUsed(ParamReader& r) noexcept {
  r.MarkBlockUsed("MDI_HEADER");
  r.MarkBlockUsed("UNITS");
  r.MarkBlockUsed("SHAPE");
  (void)r.Lookup("MODEL", "PROPERTY_FILE_FORMAT");
  (void)r.Lookup("MODEL", "FUNCTION_NAME");
  (void)r.Lookup("MODEL", "TYRESIDE");
}

/// True when `needle` occurs in `hay`, ignoring ASCII case.
inline bool ContainsCi(std::string_view hay, std::string_view needle) noexcept {
  if (needle.size() > hay.size()) return false;
  for (std::size_t i = 0; i + needle.size() <= hay.size(); ++i)
    if (tir::NameEquals(hay.substr(i, needle.size()), needle)) return true;
  return false;
}

/// The string value of [MODEL] `key`, empty if absent or not a string.
inline std::string_view ModelString(const tir::Document& doc, std::string_view key) noexcept {
  const tir::Entry* e = doc.Find("MODEL", key);
  return (e != nullptr && e->kind == tir::ValueKind::kString) ? e->text : std::string_view{};
}

/// Common tail of a law's Load: reader errors, unused-key warnings, validation with the key's
/// line looked up in the document.
template <typename P, typename ValidateFn>
Status FinishLoad(tir::Document& doc, ParamReader& r, const P& p, P& out, LoadError& err,
                  ValidateFn validate) noexcept {
  if (!r.ok()) {
    err = r.error();
    return err.status;
  }
  MarkCommonUsed(r);
  r.ReportUnused();
  if (validate(p, err) != Status::kOk) {
    const tir::Entry* e = doc.Find("", err.key);
    if (e != nullptr) {
      err.line = e->line;
      err.key = e->key;
    }
    return err.status;
  }
  out = p;
  err = LoadError{};
  return Status::kOk;
}

}  // namespace rtire::laws
