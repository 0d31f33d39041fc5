#include "rtire/param_reader.h"

#include "rtire/model.h"  // ParamMagnitudeSane

namespace rtire {

const tir::Entry* ParamReader::Lookup(std::string_view block, std::string_view key) noexcept {
  const tir::Entry* e = doc_.Find(block, key);
  if (e != nullptr) used_[static_cast<std::size_t>(e - &doc_.entry(0))] = true;
  // Earlier duplicates of the same key are superseded, not unknown.
  if (e != nullptr)
    for (const tir::Entry* d = doc_.FindEarlier(*e); d != nullptr; d = doc_.FindEarlier(*d))
      used_[static_cast<std::size_t>(d - &doc_.entry(0))] = true;
  return e;
}

bool ParamReader::Required(std::string_view block, std::string_view key, tir::Dim d,
                           double& out) noexcept {
  const tir::Entry* e = Lookup(block, key);
  if (e == nullptr) {
    Fail(Status::kMissingKey, 0, key, "mandatory key is missing");
    return false;
  }
  if (e->kind != tir::ValueKind::kNumber) {
    Fail(Status::kParseError, e->line, e->key, "expected a number, found a string");
    return false;
  }
  return Number(*e, d, out);
}

bool ParamReader::Optional(std::string_view block, std::string_view key, tir::Dim d, double& out,
                           double fallback) noexcept {
  const tir::Entry* e = Lookup(block, key);
  if (e == nullptr) {
    out = fallback;
    return true;
  }
  if (e->kind != tir::ValueKind::kNumber) {
    Fail(Status::kParseError, e->line, e->key, "expected a number, found a string");
    return false;
  }
  return Number(*e, d, out);
}

bool ParamReader::String(std::string_view block, std::string_view key, std::string_view& out,
                         std::string_view fallback) noexcept {
  const tir::Entry* e = Lookup(block, key);
  if (e == nullptr) {
    out = fallback;
    return true;
  }
  if (e->kind != tir::ValueKind::kString) {
    Fail(Status::kParseError, e->line, e->key, "expected a quoted string, found a number");
    return false;
  }
  out = e->text;
  return true;
}

bool ParamReader::Number(const tir::Entry& e, tir::Dim d, double& out) noexcept {
  out = tir::ToSi(e.number, d, doc_.units());
  if (ParamMagnitudeSane(out)) return true;
  Fail(Status::kInvalidParameter, e.line, e.key,
       "magnitude outside 1e-20 to 1e20 (SI, 0 allowed): not a tyre parameter");
  return false;
}

void ParamReader::Fail(Status s, std::int32_t line, std::string_view key,
                       const char* message) noexcept {
  if (error_.status != Status::kOk) return;
  error_.status = s;
  error_.line = line;
  error_.key = key;
  error_.message = message;
}

void ParamReader::Invalid(std::string_view block, std::string_view key,
                          const char* message) noexcept {
  const tir::Entry* e = doc_.Find(block, key);
  Fail(Status::kInvalidParameter, e != nullptr ? e->line : 0, e != nullptr ? e->key : key, message);
}

void ParamReader::Warn(std::string_view block, std::string_view key, const char* message) noexcept {
  const tir::Entry* e = doc_.Find(block, key);
  (void)doc_.AddWarning(tir::Warning{tir::WarningCode::kSuspiciousValue, e != nullptr ? e->line : 0,
                                     e != nullptr ? e->key : key, message});
}

void ParamReader::MarkBlockUsed(std::string_view block) noexcept {
  for (std::size_t i = 0; i < doc_.entry_count(); ++i)
    if (tir::NameEquals(doc_.entry(i).block, block)) used_[i] = true;
}

void ParamReader::ReportUnused() noexcept {
  for (std::size_t b = 0; b < doc_.block_count(); ++b) {
    const std::string_view name = doc_.block_name(b);
    bool any_entry = false, any_used = false;
    for (std::size_t i = 0; i < doc_.entry_count(); ++i) {
      if (!tir::NameEquals(doc_.entry(i).block, name)) continue;
      any_entry = true;
      any_used = any_used || used_[i];
    }
    if ((any_entry && !any_used) || (!any_entry && doc_.FindTable(name) != nullptr)) {
      (void)doc_.AddWarning(tir::Warning{tir::WarningCode::kUnknownBlock, doc_.block_line(b), name,
                                         "block not used by this model"});
      for (std::size_t i = 0; i < doc_.entry_count(); ++i)
        if (tir::NameEquals(doc_.entry(i).block, name)) used_[i] = true;
    }
  }
  for (std::size_t i = 0; i < doc_.entry_count(); ++i) {
    if (used_[i]) continue;
    const tir::Entry& e = doc_.entry(i);
    (void)doc_.AddWarning(tir::Warning{tir::WarningCode::kUnknownKey, e.line, e.key,
                                       "key not used by this model"});
  }
}

}  // namespace rtire
