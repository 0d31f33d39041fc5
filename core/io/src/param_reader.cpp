#include "rtire/param_reader.h"

#include <cstdint>

#include "rtire/law.h"  // ParamMagnitudeSane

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

namespace {

// The index of each entry's [BLOCK] in the document's block list (kNoBlock before any block).
// The entries of one [BLOCK] section are consecutive and view the same header text, so the name
// lookup runs once per section, not once per entry and block.
class EntryBlocks {
 public:
  static constexpr std::size_t kNoBlock = tir::Document::kMaxBlocks;
  explicit EntryBlocks(const tir::Document& doc) noexcept : doc_(doc) {}

  std::size_t Of(const tir::Entry& e) noexcept {
    if (e.block.data() == last_.data() && e.block.size() == last_.size()) return last_index_;
    last_ = e.block;
    last_index_ = kNoBlock;
    for (std::size_t b = 0; b < doc_.block_count(); ++b) {
      if (tir::NameEquals(doc_.block_name(b), e.block)) {  // block names are unique (Parse)
        last_index_ = b;
        break;
      }
    }
    return last_index_;
  }

 private:
  const tir::Document& doc_;
  std::string_view last_{};
  std::size_t last_index_ = kNoBlock;
};

}  // namespace

void ParamReader::ReportUnused() noexcept {
  // One bit per block: which have entries, which have a read entry, which are reported unused.
  static_assert(tir::Document::kMaxBlocks <= 64, "a block's flags are one bit of a uint64_t");
  std::uint64_t has_entry = 0, has_read = 0, unused = 0;
  EntryBlocks blocks(doc_);
  for (std::size_t i = 0; i < doc_.entry_count(); ++i) {
    const std::size_t b = blocks.Of(doc_.entry(i));
    if (b == EntryBlocks::kNoBlock) continue;
    has_entry |= std::uint64_t{1} << b;
    if (used_[i]) has_read |= std::uint64_t{1} << b;
  }
  for (std::size_t b = 0; b < doc_.block_count(); ++b) {
    const std::uint64_t bit = std::uint64_t{1} << b;
    const std::string_view name = doc_.block_name(b);
    if ((has_entry & bit) != 0 ? (has_read & bit) == 0 : doc_.FindTable(name) != nullptr) {
      (void)doc_.AddWarning(tir::Warning{tir::WarningCode::kUnknownBlock, doc_.block_line(b), name,
                                         "block not used by this model"});
      unused |= bit;
    }
  }
  for (std::size_t i = 0; i < doc_.entry_count(); ++i) {
    const std::size_t b = blocks.Of(doc_.entry(i));
    if (b != EntryBlocks::kNoBlock && ((unused >> b) & 1u) != 0) used_[i] = true;
  }
  for (std::size_t i = 0; i < doc_.entry_count(); ++i) {
    if (used_[i]) continue;
    const tir::Entry& e = doc_.entry(i);
    (void)doc_.AddWarning(tir::Warning{tir::WarningCode::kUnknownKey, e.line, e.key,
                                       "key not used by this model"});
  }
}

}  // namespace rtire
