// rtire: reading model parameters from a parsed .tir Document, with unit conversion by a
// per-key dimension, the first error kept with its key and line, and every entry the model did
// not read reported as a warning. Used by each force law's Load function. No heap.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rtire/load_error.h"
#include "rtire/status.h"
#include "rtire/tir.h"

namespace rtire {

class ParamReader {
 public:
  explicit ParamReader(tir::Document& doc) noexcept : doc_(doc) {}

  /// The entry for block/key (block "" = any block), marked as used; nullptr if absent.
  const tir::Entry* Lookup(std::string_view block, std::string_view key) noexcept;

  /// Mandatory number converted to SI with dimension d. Records kMissingKey / kParseError, and
  /// kInvalidParameter for a magnitude outside model.h's ParamMagnitudeSane.
  bool Required(std::string_view block, std::string_view key, tir::Dim d, double& out) noexcept;
  /// Optional number converted to SI (checked as Required's); `fallback` (already SI) when absent.
  bool Optional(std::string_view block, std::string_view key, tir::Dim d, double& out,
                double fallback) noexcept;
  /// Optional string value (unquoted); `fallback` when absent. A number where a string is
  /// expected is an error.
  bool String(std::string_view block, std::string_view key, std::string_view& out,
              std::string_view fallback) noexcept;

  /// Records an invalid-parameter error for block/key (the first error wins).
  void Invalid(std::string_view block, std::string_view key, const char* message) noexcept;
  /// Records any error (first wins).
  void Fail(Status s, std::int32_t line, std::string_view key, const char* message) noexcept;
  /// Adds a kSuspiciousValue warning for block/key.
  void Warn(std::string_view block, std::string_view key, const char* message) noexcept;

  /// Marks a whole block as read (e.g. [MDI_HEADER]), so its keys are not reported as unknown.
  void MarkBlockUsed(std::string_view block) noexcept;
  /// Adds a warning for every entry not read (and every block none of whose entries was read).
  void ReportUnused() noexcept;

  bool ok() const noexcept { return error_.status == Status::kOk; }
  const LoadError& error() const noexcept { return error_; }
  const tir::Document& doc() const noexcept { return doc_; }

 private:
  /// e's number in SI; false, with the error recorded, for an absurd magnitude.
  bool Number(const tir::Entry& e, tir::Dim d, double& out) noexcept;

  tir::Document& doc_;
  std::array<bool, tir::Document::kMaxEntries> used_{};
  LoadError error_{};
};

}  // namespace rtire
