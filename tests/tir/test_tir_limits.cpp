// TeimOrbit parser capacities: each fixed capacity at its boundary and one beyond (a clean
// kCapacityExceeded with line and key, never a crash or a silent drop), 1 MiB lines, warnings
// past the capacity counted, and the line/column numbers saturating instead of wrapping.
#include <cstdint>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "rtire/tir.h"

namespace rtire::test {
namespace {

using tir::Document;

struct Parsed {
  std::string text;
  Document doc;
  tir::ParseError err;
};

std::unique_ptr<Parsed> Parse(std::string text) {
  auto p = std::make_unique<Parsed>();
  p->text = std::move(text);
  p->err = p->doc.Parse(p->text);
  return p;
}

// n entries K0..K(n-1) in one block.
std::string Entries(std::size_t n) {
  std::string s = "[B]\n";
  for (std::size_t i = 0; i < n; ++i) s += "K" + std::to_string(i) + " = " + std::to_string(i) + "\n";
  return s;
}

TEST(TirLimits, EntriesAtCapacityAndOneBeyond) {
  const auto full = Parse(Entries(Document::kMaxEntries));
  ASSERT_EQ(full->err.status, Status::kOk);
  EXPECT_EQ(full->doc.entry_count(), Document::kMaxEntries);
  // The key index finds every entry of a full document, and none that is not there.
  for (std::size_t i = 0; i < Document::kMaxEntries; ++i) {
    const tir::Entry* e = full->doc.Find("B", "k" + std::to_string(i));
    ASSERT_NE(e, nullptr) << i;
    EXPECT_EQ(e->number, static_cast<double>(i));
  }
  EXPECT_EQ(full->doc.Find("B", "K1024"), nullptr);
  EXPECT_EQ(full->doc.Find("C", "K0"), nullptr);
  const auto over = Parse(Entries(Document::kMaxEntries + 1));
  EXPECT_EQ(over->err.status, Status::kCapacityExceeded);
  EXPECT_EQ(over->err.line, static_cast<std::int32_t>(Document::kMaxEntries) + 2);  // [B] is line 1
  EXPECT_EQ(over->err.key, "K1024");
  EXPECT_STREQ(over->err.message, "too many entries");
  EXPECT_EQ(over->doc.entry_count(), Document::kMaxEntries);
}

std::string Blocks(std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n; ++i) s += "[B" + std::to_string(i) + "]\nK = 1\n";
  return s;
}

TEST(TirLimits, BlocksAtCapacityAndOneBeyond) {
  const auto full = Parse(Blocks(Document::kMaxBlocks));
  ASSERT_EQ(full->err.status, Status::kOk);
  EXPECT_EQ(full->doc.block_count(), Document::kMaxBlocks);
  EXPECT_TRUE(full->doc.HasBlock("B63"));
  const auto over = Parse(Blocks(Document::kMaxBlocks + 1));
  EXPECT_EQ(over->err.status, Status::kCapacityExceeded);
  EXPECT_EQ(over->err.line, 2 * static_cast<std::int32_t>(Document::kMaxBlocks) + 1);
  EXPECT_EQ(over->err.key, "B64");
  EXPECT_STREQ(over->err.message, "too many blocks");
}

// n one-value tables, each ended by a blank line.
std::string Tables(std::size_t n) {
  std::string s = "[T]\n";
  for (std::size_t i = 0; i < n; ++i) s += "{x}\n" + std::to_string(i) + "\n\n";
  return s;
}

TEST(TirLimits, TablesAtCapacityAndOneBeyond) {
  const auto full = Parse(Tables(Document::kMaxTables));
  ASSERT_EQ(full->err.status, Status::kOk);
  ASSERT_EQ(full->doc.table_count(), Document::kMaxTables);
  const tir::Table& last = full->doc.table(Document::kMaxTables - 1);
  EXPECT_EQ(full->doc.table_value(last, 0, 0), 31.0);
  const auto over = Parse(Tables(Document::kMaxTables + 1));
  EXPECT_EQ(over->err.status, Status::kCapacityExceeded);
  EXPECT_EQ(over->err.line, 3 * static_cast<std::int32_t>(Document::kMaxTables) + 2);
  EXPECT_STREQ(over->err.message, "too many tables");
}

// One table of n values, 8 per row (n a multiple of 8), plus `extra` values in a second table.
std::string TableValues(std::size_t n, std::size_t extra) {
  std::string s = "[T]\n{a b c d e f g h}\n";
  for (std::size_t r = 0; r < n / 8; ++r) s += "1 2 3 4 5 6 7 8\n";
  s += "\n{x}\n";
  for (std::size_t i = 0; i < extra; ++i) s += std::to_string(i) + "\n";
  return s;
}

TEST(TirLimits, TableValuesAtCapacityAndOneBeyond) {
  const auto full = Parse(TableValues(Document::kMaxTableValues, 0));
  ASSERT_EQ(full->err.status, Status::kOk);
  EXPECT_EQ(full->doc.table(0).rows * full->doc.table(0).cols, Document::kMaxTableValues);
  EXPECT_EQ(full->doc.table_value(full->doc.table(0), 511, 7), 8.0);
  const auto over = Parse(TableValues(Document::kMaxTableValues, 1));
  EXPECT_EQ(over->err.status, Status::kCapacityExceeded);
  EXPECT_EQ(over->err.line, static_cast<std::int32_t>(Document::kMaxTableValues / 8) + 5);
  EXPECT_EQ(over->err.column, 1);
  EXPECT_STREQ(over->err.message, "table too large");
}

TEST(TirLimits, WarningsPastTheCapacityAreCounted) {
  // Each repeat of K is a duplicate-key warning.
  std::string s = "[B]\n";
  const std::size_t n = Document::kMaxWarnings + 10;
  for (std::size_t i = 0; i <= n; ++i) s += "K = " + std::to_string(i) + "\n";
  const auto p = Parse(s);
  ASSERT_EQ(p->err.status, Status::kOk);
  EXPECT_EQ(p->doc.warning_count(), Document::kMaxWarnings);
  EXPECT_EQ(p->doc.dropped_warning_count(), 10u);
  EXPECT_EQ(p->doc.Find("B", "K")->number, static_cast<double>(n)) << "the last value still wins";
  // A loader's warning beyond the capacity is counted too.
  tir::Warning w;
  EXPECT_FALSE(p->doc.AddWarning(w));
  EXPECT_EQ(p->doc.dropped_warning_count(), 11u);
  // At the capacity exactly, nothing is dropped.
  std::string at = "[B]\n";
  for (std::size_t i = 0; i <= Document::kMaxWarnings; ++i) at += "K = 1\n";
  const auto q = Parse(at);
  EXPECT_EQ(q->doc.warning_count(), Document::kMaxWarnings);
  EXPECT_EQ(q->doc.dropped_warning_count(), 0u);
}

constexpr std::size_t kMiB = std::size_t{1} << 20;

TEST(TirLimits, OneMebibyteLines) {
  // A comment line, a quoted string value and a line of blanks, each 1 MiB, then a key whose
  // value sits 1 MiB into its line.
  const std::string pad(kMiB, ' ');
  const std::string text = "[B]\n$" + std::string(kMiB, 'c') + "\n" + "S = '" + std::string(kMiB, 's') +
                           "'\n" + pad + "\n" + "K =" + pad + "7\n";
  const auto p = Parse(text);
  ASSERT_EQ(p->err.status, Status::kOk) << p->err.message;
  ASSERT_NE(p->doc.Find("B", "S"), nullptr);
  EXPECT_EQ(p->doc.Find("B", "S")->text.size(), kMiB);
  const tir::Entry* k = p->doc.Find("B", "K");
  ASSERT_NE(k, nullptr);
  EXPECT_EQ(k->number, 7.0);
  EXPECT_EQ(k->line, 5);
  EXPECT_EQ(k->column, static_cast<std::int32_t>(kMiB) + 4);
  // A 1 MiB number is refused cleanly, at its column.
  const auto bad = Parse("[B]\nK = " + std::string(kMiB, '1') + "\n");
  EXPECT_EQ(bad->err.status, Status::kParseError);
  EXPECT_EQ(bad->err.line, 2);
  EXPECT_EQ(bad->err.column, 5);
  EXPECT_STREQ(bad->err.message, "value is not a number");
  // A 1 MiB table row: 2^19 values of "1 " overflow the value capacity cleanly.
  std::string row;
  for (std::size_t i = 0; i < kMiB / 2; ++i) row += "1 ";
  const auto wide = Parse("[T]\n{x}\n" + row + "\n");
  EXPECT_EQ(wide->err.status, Status::kCapacityExceeded);
  EXPECT_EQ(wide->err.column, 2 * static_cast<std::int32_t>(Document::kMaxTableValues) + 1);
}

TEST(TirLimits, LineAndColumnNumbersSaturate) {
  EXPECT_EQ(tir::SaturatedNumber(1), 1);
  EXPECT_EQ(tir::SaturatedNumber(static_cast<std::size_t>(INT32_MAX) - 1), INT32_MAX - 1);
  EXPECT_EQ(tir::SaturatedNumber(static_cast<std::size_t>(INT32_MAX)), INT32_MAX);
  EXPECT_EQ(tir::SaturatedNumber(static_cast<std::size_t>(INT32_MAX) + 1), INT32_MAX);
  EXPECT_EQ(tir::SaturatedNumber(SIZE_MAX), INT32_MAX);
}

}  // namespace
}  // namespace rtire::test
