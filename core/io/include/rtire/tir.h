// rtire: TeimOrbit (.tir) property-file parser. Parses a caller-provided text buffer without
// allocating; the Document keeps string_views into that buffer, so the buffer must outlive it.
// File reading lives in port/ (rtire/port/file.h).
//
// Grammar handled (ecosystem-notes.md §2, magic-formula.md §12):
//   [BLOCK]            opens a block (names case-insensitive)
//   (SUB_BLOCK)        opens a sub-block inside the current block
//   {col col ...}      opens a table (numbers, or quoted strings: one row per line) ended by a blank line, comment,
//                      block, sub-block, another table or EOF; in [SHAPE] the header may be
//                      missing (rows of numbers right after [SHAPE]: an unlabelled table)
//   KEY = value        number, 'single' or "double" quoted string; keys case-insensitive
//   $ ... / ! ...      comments, whole-line or after a value (outside quotes)
//   LF, CRLF, CR line ends; tabs; optional UTF-8 BOM; optional final newline.
// Duplicate keys in one block: the last wins and a warning is recorded.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rtire/status.h"

namespace rtire::tir {

enum class ValueKind : std::uint8_t { kNumber, kString };

/// One `KEY = value` line.
struct Entry {
  std::string_view block;      ///< enclosing [BLOCK] name as written (no brackets); "" before any block
  std::string_view sub_block;  ///< enclosing (SUB_BLOCK) name, "" if none
  std::string_view key;        ///< key as written
  std::string_view text;       ///< value text: unquoted string contents, or the number's text
  ValueKind kind = ValueKind::kNumber;
  std::uint16_t earlier = 0;   ///< 1 + index of the previous entry with this key_hash, 0 if none
  std::uint32_t key_hash = 0;  ///< NameHash(key): lookups compare it before the names
  double number = 0.0;         ///< parsed value when kind == kNumber (raw file units)
  std::int32_t line = 0;       ///< 1-based line number
  std::int32_t column = 0;     ///< 1-based column of the value
};

/// One `{...}` table: rows x cols numbers stored contiguously in Document::table_values(). A table
/// of quoted strings (`{comment_string}` in ADAMS/TYR501 files) has cols == 0: its rows are
/// counted, their text is comment and is not stored (it is in the buffer at lines line + 1 ...).
struct Table {
  std::string_view block;
  std::string_view sub_block;
  std::string_view header;     ///< text between the braces
  std::int32_t line = 0;       ///< line of the header
  std::uint32_t rows = 0;
  std::uint32_t cols = 0;
  std::uint32_t first = 0;     ///< index of the first value in table_values()
};

enum class WarningCode : std::uint8_t {
  kDuplicateKey,     ///< key repeated within a block: last wins
  kUnknownKey,       ///< reported by a model loader: key not used by the model
  kUnknownBlock,     ///< reported by a model loader: block not used by the model
  kSuspiciousValue,  ///< reported by a model loader: accepted but likely wrong (message says why)
  kTableTruncated,   ///< more table values than the fixed capacity (also an error for loaders that need it)
};

struct Warning {
  WarningCode code = WarningCode::kDuplicateKey;
  std::int32_t line = 0;
  std::string_view key;        ///< key or block name the warning is about
  const char* message = "";    ///< static text
};

/// Parse failure: the line, column and (if any) key; message is static text.
struct ParseError {
  Status status = Status::kOk;
  std::int32_t line = 0;
  std::int32_t column = 0;
  std::string_view key;
  const char* message = "";
};

/// Unit factors from [UNITS], each the SI value of one file unit (e.g. 'mm' -> 0.001).
struct UnitFactors {
  double length = 1.0;    ///< m per file length unit
  double force = 1.0;     ///< N per file force unit
  double angle = 1.0;     ///< rad per file angle unit
  double mass = 1.0;      ///< kg per file mass unit
  double time = 1.0;      ///< s per file time unit
  double pressure = 1.0;  ///< Pa per file pressure unit (explicit PRESSURE, else force/length^2)
  bool pressure_given = false;
};

/// Dimension of a parameter as integer exponents of the file's base units. The SI value is
/// raw * length^L * force^F * angle^A * mass^M * time^T * pressure^P. Each model's loader states
/// the dimension of every key it reads (a per-parameter unit table, not a blanket conversion).
struct Dim {
  std::int8_t L = 0, F = 0, A = 0, M = 0, T = 0, P = 0;
};
namespace dim {
inline constexpr Dim kNone{};
inline constexpr Dim kLength{1, 0, 0, 0, 0, 0};
inline constexpr Dim kForce{0, 1, 0, 0, 0, 0};
inline constexpr Dim kAngle{0, 0, 1, 0, 0, 0};
inline constexpr Dim kMass{0, 0, 0, 1, 0, 0};
inline constexpr Dim kTime{0, 0, 0, 0, 1, 0};
inline constexpr Dim kPressure{0, 0, 0, 0, 0, 1};
inline constexpr Dim kSpeed{1, 0, 0, 0, -1, 0};
inline constexpr Dim kForcePerLength{-1, 1, 0, 0, 0, 0};
inline constexpr Dim kForceTimePerLength{-1, 1, 0, 0, 1, 0};
inline constexpr Dim kForcePerAngle{0, 1, -1, 0, 0, 0};
inline constexpr Dim kInertia{2, 0, 0, 1, 0, 0};
}  // namespace dim

/// Converts a raw file value to SI with the given factors; multiplies/divides factor by factor
/// in a fixed order (L, F, A, M, T, P) so results are reproducible.
double ToSi(double raw, Dim d, const UnitFactors& u) noexcept;

/// A 1-based line or column number from a count: counts beyond INT32_MAX (a buffer of more than
/// 2 GiB) saturate at INT32_MAX instead of wrapping.
constexpr std::int32_t SaturatedNumber(std::size_t n) noexcept {
  return n > static_cast<std::size_t>(INT32_MAX) ? INT32_MAX : static_cast<std::int32_t>(n);
}

/// Case-insensitive ASCII comparison of names.
bool NameEquals(std::string_view a, std::string_view b) noexcept;
/// Case-insensitive FNV-1a 32 of a name: names equal under NameEquals have equal hashes.
std::uint32_t NameHash(std::string_view name) noexcept;

/// A parsed property file. Fixed capacity, no heap; ~130 KB, so give it static or host-owned
/// storage on small targets.
class Document {
 public:
  static constexpr std::size_t kMaxEntries = 1024;
  static constexpr std::size_t kMaxTables = 32;
  static constexpr std::size_t kMaxTableValues = 4096;
  static constexpr std::size_t kMaxWarnings = 64;
  static constexpr std::size_t kMaxBlocks = 64;

  /// Parses text (which must outlive the Document). On failure returns the error and the
  /// Document holds what was read before the failing line.
  ParseError Parse(std::string_view text) noexcept;

  /// Last entry with this key in this block (case-insensitive); block "" matches any block.
  const Entry* Find(std::string_view block, std::string_view key) const noexcept;
  /// The entry before `e` with e's key and block (a superseded duplicate), or nullptr.
  const Entry* FindEarlier(const Entry& e) const noexcept;
  /// First table in this block (and sub-block, if non-empty), or nullptr.
  const Table* FindTable(std::string_view block, std::string_view sub_block = {}) const noexcept;
  /// True if some [BLOCK] of this name appears.
  bool HasBlock(std::string_view block) const noexcept;

  const UnitFactors& units() const noexcept { return units_; }
  std::size_t entry_count() const noexcept { return entry_count_; }
  const Entry& entry(std::size_t i) const noexcept { return entries_[i]; }
  std::size_t table_count() const noexcept { return table_count_; }
  const Table& table(std::size_t i) const noexcept { return tables_[i]; }
  double table_value(const Table& t, std::uint32_t row, std::uint32_t col) const noexcept {
    return table_values_[t.first + row * t.cols + col];
  }
  std::size_t block_count() const noexcept { return block_count_; }
  std::string_view block_name(std::size_t i) const noexcept { return blocks_[i].name; }
  std::int32_t block_line(std::size_t i) const noexcept { return blocks_[i].line; }

  /// Warnings kept (at most kMaxWarnings), in the order raised.
  std::size_t warning_count() const noexcept { return warning_count_; }
  const Warning& warning(std::size_t i) const noexcept { return warnings_[i]; }
  /// Warnings raised after the list was full: counted, not kept (a reader reports "and N more").
  std::size_t dropped_warning_count() const noexcept { return dropped_warning_count_; }
  /// Adds a warning (loaders report unknown keys etc. here); false, and counted as dropped, if
  /// the list is full.
  bool AddWarning(const Warning& w) noexcept;

 private:
  struct BlockInfo {
    std::string_view name;
    std::int32_t line = 0;
  };

  ParseError ParseLine(std::string_view line, std::int32_t line_no) noexcept;
  ParseError ParseStringRow(std::string_view raw, std::string_view line, std::int32_t line_no) noexcept;
  ParseError ParseUnits() noexcept;

  // Key lookups go through an open-addressed index of key hashes: a slot holds 1 + the index of
  // the newest entry of one hash (0: empty), and each entry links to the previous entry of its
  // hash (Entry::earlier). Twice kMaxEntries slots keep probes short and leave an empty slot.
  static constexpr std::size_t kIndexSlots = 2048;
  static_assert(kIndexSlots >= 2 * kMaxEntries && (kIndexSlots & (kIndexSlots - 1)) == 0);
  static_assert(kMaxEntries < 65535, "Entry::earlier holds 1 + an entry index in 16 bits");
  /// The slot of `hash`: the one holding its newest entry, or the empty one where it goes.
  std::size_t SlotOf(std::uint32_t hash) const noexcept;
  /// The newest entry whose key_hash is `hash`, or nullptr.
  const Entry* Newest(std::uint32_t hash) const noexcept;
  /// The previous entry with e's key_hash, or nullptr.
  const Entry* Earlier(const Entry& e) const noexcept {
    return e.earlier == 0 ? nullptr : &entries_[e.earlier - 1u];
  }
  /// Stores `e` (key_hash set) as the next entry and links it into the index.
  void Append(Entry e) noexcept;

  std::array<Entry, kMaxEntries> entries_{};
  std::array<Table, kMaxTables> tables_{};
  std::array<double, kMaxTableValues> table_values_{};
  std::array<BlockInfo, kMaxBlocks> blocks_{};
  std::array<Warning, kMaxWarnings> warnings_{};
  std::array<std::uint16_t, kIndexSlots> index_{};
  std::size_t entry_count_ = 0, table_count_ = 0, table_value_count_ = 0, block_count_ = 0,
              warning_count_ = 0, dropped_warning_count_ = 0;
  std::string_view block_, sub_block_;
  Table* open_table_ = nullptr;
  UnitFactors units_{};
};

}  // namespace rtire::tir
