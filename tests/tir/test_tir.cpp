// TeimOrbit parser: lexical rules, units, errors with line and column, no allocation.
#include <cstring>
#include <memory>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "rtire/law_load.h"
#include "rtire/model.h"
#include "rtire/tir.h"
#include "support/alloc_guard.h"
#include "support/csv.h"
#include "support/shared_data.h"

namespace rtire::test {
namespace {

// The document views into its text, so both live together.
struct Parsed {
  std::string text;
  tir::Document doc;
};

std::unique_ptr<Parsed> Parse(std::string text, tir::ParseError& err) {
  auto p = std::make_unique<Parsed>();
  p->text = std::move(text);
  err = p->doc.Parse(p->text);
  return p;
}

TEST(Tir, BlocksKeysCommentsQuotesAndCase) {
  const std::string text =
      "$ header comment\n"
      "! another comment\n"
      "[MDI_HEADER]\n"
      "FILE_TYPE = 'tir'\n"
      "[Model]\n"
      "  Function_Name\t=\t\"Lib::TYR501\"   $ trailing comment\n"
      "label = 'a $ inside quotes' $ real comment\n"
      "[DIMENSION]\n"
      "UNLOADED_RADIUS = 0.3 ! bang comment\n"
      "WIDTH=+2.5E-1\n"
      "rim = 1.0D-1\n";
  tir::ParseError err;
  const auto parsed = Parse(text, err);
  const tir::Document* doc = &parsed->doc;
  ASSERT_EQ(err.status, Status::kOk) << err.message << " line " << err.line;
  const tir::Entry* fn = doc->Find("MODEL", "FUNCTION_NAME");
  ASSERT_NE(fn, nullptr);
  EXPECT_EQ(fn->kind, tir::ValueKind::kString);
  EXPECT_EQ(fn->text, "Lib::TYR501");
  EXPECT_EQ(fn->line, 6);
  const tir::Entry* r = doc->Find("dimension", "unloaded_radius");
  ASSERT_NE(r, nullptr);
  EXPECT_EQ(r->number, 0.3);
  EXPECT_EQ(doc->Find("", "WIDTH")->number, 0.25);
  EXPECT_EQ(doc->Find("", "RIM")->number, 0.1);
  EXPECT_EQ(doc->Find("DIMENSION", "FUNCTION_NAME"), nullptr) << "keys are looked up per block";
  EXPECT_TRUE(doc->HasBlock("mdi_header"));
  EXPECT_EQ(doc->Find("MODEL", "LABEL")->text, "a $ inside quotes");
}

TEST(Tir, LineEndingsLfCrlfCrAndBomGiveTheSameDocument) {
  const std::string lf = "[A]\nX = 1\nY = 'two'\n[B]\nZ = 3";
  std::string crlf, cr;
  for (const char c : lf) {
    if (c == '\n') {
      crlf += "\r\n";
      cr += '\r';
    } else {
      crlf += c;
      cr += c;
    }
  }
  const std::string bom = "\xEF\xBB\xBF" + crlf + "\r\n\r\n";
  for (const std::string& t : {lf, crlf, cr, bom}) {
    tir::ParseError err;
    const auto parsed = Parse(t, err);
  const tir::Document* doc = &parsed->doc;
    ASSERT_EQ(err.status, Status::kOk);
    ASSERT_EQ(doc->entry_count(), 3u);
    EXPECT_EQ(doc->Find("A", "Y")->text, "two");
    EXPECT_EQ(doc->Find("B", "Z")->number, 3.0);
    EXPECT_EQ(doc->Find("B", "Z")->line, 5);
  }
}

TEST(Tir, SubBlocksAndTables) {
  const std::string text =
      "[SHAPE]\n"
      "{radial width}\n"
      " 1.0 0.0\n"
      " 1.0 0.4\n"
      " 0.9 0.9\n"
      "\n"
      "[CURVES]\n"
      "(DEFLECTION_LOAD_CURVE)\n"
      "{pen fz}\n"
      "0 0\n"
      "0.01, 2000\n"
      "$ ends the table\n"
      "K = 4\n";
  tir::ParseError err;
  const auto parsed = Parse(text, err);
  const tir::Document* doc = &parsed->doc;
  ASSERT_EQ(err.status, Status::kOk) << err.message;
  const tir::Table* shape = doc->FindTable("SHAPE");
  ASSERT_NE(shape, nullptr);
  EXPECT_EQ(shape->rows, 3u);
  EXPECT_EQ(shape->cols, 2u);
  EXPECT_EQ(shape->header, "radial width");
  EXPECT_EQ(doc->table_value(*shape, 2, 1), 0.9);
  const tir::Table* curve = doc->FindTable("CURVES", "DEFLECTION_LOAD_CURVE");
  ASSERT_NE(curve, nullptr);
  EXPECT_EQ(curve->rows, 2u);
  EXPECT_EQ(doc->table_value(*curve, 1, 1), 2000.0);
  EXPECT_EQ(doc->Find("CURVES", "K")->sub_block, "DEFLECTION_LOAD_CURVE");
}

TEST(Tir, DuplicateKeyLastWinsWithWarning) {
  tir::ParseError err;
  const auto parsed = Parse("[A]\nX = 1\nX = 2\n", err);
  const tir::Document* doc = &parsed->doc;
  ASSERT_EQ(err.status, Status::kOk);
  EXPECT_EQ(doc->Find("A", "X")->number, 2.0);
  ASSERT_EQ(doc->warning_count(), 1u);
  EXPECT_EQ(doc->warning(0).code, tir::WarningCode::kDuplicateKey);
  EXPECT_EQ(doc->warning(0).line, 3);
}

// K32728 and K261234 have the same NameHash (0x92c402be): the index keeps both, and a lookup
// compares names where hashes agree. Earlier duplicates are found per key and block.
TEST(Tir, KeysWithEqualHashesAndDuplicatesAcrossBlocks) {
  ASSERT_EQ(tir::NameHash("K32728"), tir::NameHash("K261234"));
  EXPECT_EQ(tir::NameHash("abc"), tir::NameHash("ABC"));
  tir::ParseError err;
  const auto parsed =
      Parse("[A]\nK32728 = 1\nK261234 = 2\nX = 3\n[B]\nX = 4\nK261234 = 5\n[A]\nX = 6\n", err);
  const tir::Document* doc = &parsed->doc;
  ASSERT_EQ(err.status, Status::kOk);
  EXPECT_EQ(doc->Find("A", "K32728")->number, 1.0);
  EXPECT_EQ(doc->Find("A", "K261234")->number, 2.0);
  EXPECT_EQ(doc->Find("B", "k261234")->number, 5.0);
  EXPECT_EQ(doc->Find("", "K261234")->number, 5.0);  // the last in any block
  EXPECT_EQ(doc->Find("B", "K32728"), nullptr);
  const tir::Entry* x = doc->Find("A", "X");
  ASSERT_NE(x, nullptr);
  EXPECT_EQ(x->number, 6.0);
  const tir::Entry* earlier = doc->FindEarlier(*x);  // skips [B] X
  ASSERT_NE(earlier, nullptr);
  EXPECT_EQ(earlier->number, 3.0);
  EXPECT_EQ(doc->FindEarlier(*earlier), nullptr);
  EXPECT_EQ(doc->FindEarlier(*doc->Find("B", "X")), nullptr);
}

TEST(Tir, UnitsArePerParameterDimensions) {
  tir::ParseError err;
  const auto parsed = Parse(
      "[UNITS]\nLENGTH = 'mm'\nFORCE = 'kN'\nANGLE = 'deg'\nMASS = 'gram'\nTIME = 'milli'\n", err);
  const tir::Document* doc = &parsed->doc;
  ASSERT_EQ(err.status, Status::kOk) << err.message;
  const tir::UnitFactors& u = doc->units();
  EXPECT_EQ(u.length, 0.001);
  EXPECT_EQ(u.force, 1000.0);
  EXPECT_DOUBLE_EQ(u.angle, 0.017453292519943295);
  EXPECT_DOUBLE_EQ(tir::ToSi(230.0, tir::dim::kForcePerLength, u), 230.0 * 1000.0 / 0.001);
  EXPECT_DOUBLE_EQ(tir::ToSi(2.0, tir::dim::kForceTimePerLength, u), 2.0 * 1000.0 * 0.001 / 0.001);
  EXPECT_DOUBLE_EQ(tir::ToSi(5.0, tir::dim::kNone, u), 5.0);
  EXPECT_DOUBLE_EQ(u.pressure, 1000.0 / 1e-6) << "pressure defaults to force/length^2";
}

struct BadCase {
  const char* text;
  int line;
  int column;
  const char* key;
};

TEST(Tir, ErrorsNameLineColumnAndKey) {
  const BadCase cases[] = {
      {"[A]\nX = 1.2.3\n", 2, 5, "X"},
      {"[A]\nX = 'open\n", 2, 5, "X"},
      {"[A]\nX =\n", 2, 4, "X"},
      {"[A\nX = 1\n", 1, 1, "[A"},
      {"[A]\njust words\n", 2, 1, ""},
      {"[A]\n{a b}\n1 2\n1 x\n", 4, 3, "x"},
      {"[UNITS]\nLENGTH = 'furlong'\n", 2, 10, "LENGTH"},
      {"[A]\nX = 1 2\n", 2, 5, "X"},
  };
  for (const BadCase& c : cases) {
    tir::ParseError err;
    const auto parsed = Parse(c.text, err);
    EXPECT_NE(err.status, Status::kOk) << c.text;
    EXPECT_EQ(err.line, c.line) << c.text;
    EXPECT_EQ(err.column, c.column) << c.text;
    EXPECT_EQ(err.key, c.key) << c.text;
    EXPECT_GT(std::strlen(err.message), 5u);
  }
}

TEST(Tir, HartyReferenceFilesParseAndLoad) {
  RTIRE_REQUIRE_SHARED_DATA();
  for (const char* f : {"harty/harty_tg2_motorcycle.tir", "harty/harty_car_205_60R15.tir"}) {
    const std::string text = ReadText(SharedData(f));
    auto doc = std::make_unique<tir::Document>();
    ASSERT_EQ(doc->Parse(text).status, Status::kOk) << f;
    Model m;
    LoadError le;
    ASSERT_EQ(LoadModel(*doc, m, le), Status::kOk) << f << ": " << le.message;
    EXPECT_EQ(m.kind, KindOf<harty::Params>());
    // The negative SCALE_FACTOR_DIM is loaded as ABS() and reported.
    bool warned = false;
    for (std::size_t i = 0; i < doc->warning_count(); ++i)
      warned = warned || tir::NameEquals(doc->warning(i).key, "SCALE_FACTOR_DIM");
    EXPECT_TRUE(warned) << f;
    EXPECT_GT(m.harty.kB_pN, 0.0);
  }
}

TEST(Tir, ParseAndLoadDoNotAllocate) {
  const std::string text = ReadText(std::string(RTIRE_SOURCE_DIR) + "/data/tyres/harty_tg2.tir");
  ASSERT_FALSE(text.empty());
  static tir::Document doc;  // static storage, as an embedded host would give it
  Model m;
  LoadError le;
  const AllocGuard guard;
  for (int i = 0; i < 50; ++i) {
    ASSERT_EQ(doc.Parse(text).status, Status::kOk);
    ASSERT_EQ(LoadModel(doc, m, le), Status::kOk);
  }
  EXPECT_EQ(guard.allocations(), 0);
}

TEST(TirDocument, SizeIsTheDocumentedOneHundredThirtyKilobytes) {
  // README.md and tir.h: "~130 KB, no heap: give it static or host storage"
  const double kb = static_cast<double>(sizeof(tir::Document)) / 1024.0;
  std::printf("sizeof(tir::Document) = %.1f KB\n", kb);
  EXPECT_GE(kb, 120.0);
  EXPECT_LE(kb, 140.0);
}

}  // namespace
}  // namespace rtire::test

namespace rtire::tir {
namespace {

// ADAMS/TYR501 files carry comments as a table of quoted strings: read, counted, not stored.
TEST(TirStringTables, CommentStringTablesAreReadAsComments) {
  static Document doc;
  const char* text =
      "[MDI_HEADER]\nFILE_TYPE = 'tir'\n(COMMENTS)\n{comment_string}\n'Tyre - X'\n"
      "'Pressure = 2 bar $ not a comment'  \"second\"\n\t'tabbed'\n[UNITS]\nLENGTH = 'mm'\n";
  const ParseError e = doc.Parse(text);
  ASSERT_EQ(e.status, Status::kOk) << e.message << " at line " << e.line;
  const Table* t = doc.FindTable("MDI_HEADER", "COMMENTS");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->rows, 3u);
  EXPECT_EQ(t->cols, 0u);
  EXPECT_EQ(t->header, "comment_string");
  EXPECT_DOUBLE_EQ(doc.units().length, 0.001);
  ASSERT_NE(doc.Find("MDI_HEADER", "FILE_TYPE"), nullptr);
}

TEST(TirStringTables, QuotedLinesRightAfterACommentsSubBlockNeedNoHeader) {
  static Document doc;
  const ParseError e = doc.Parse("[MDI_HEADER]\n(COMMENTS)\n'one'\n'two'\n[UNITS]\nLENGTH = 'meter'\n");
  ASSERT_EQ(e.status, Status::kOk) << e.message;
  const Table* t = doc.FindTable("MDI_HEADER", "COMMENTS");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->rows, 2u);
}

TEST(TirStringTables, MalformedStringRowsAreErrorsWithTheLine) {
  static Document doc;
  struct Case {
    const char* text;
    std::int32_t line;
    const char* message;
  };
  const Case cases[] = {
      {"[A]\n{comment_string}\n'unclosed\n", 3, "string without closing quote"},
      {"[A]\n{comment_string}\n'ok' bare\n", 3, "a table of quoted strings has a value that is not quoted"},
      {"[A]\n{comment_string}\n'ok'\n1 2\n", 4, "a table of quoted strings has a row that is not a quoted string"},
      {"[A]\n{x y}\n1 2\n'text'\n", 4, "table value is not a number"},
      {"[A]\n'stray'\n", 2, "a quoted string outside a {table} (a comment table needs a header such as {comment_string})"},
  };
  for (const Case& c : cases) {
    const ParseError e = doc.Parse(c.text);
    EXPECT_EQ(e.status, Status::kParseError) << c.text;
    EXPECT_EQ(e.line, c.line) << c.text;
    EXPECT_STREQ(e.message, c.message) << c.text;
  }
}

}  // namespace
}  // namespace rtire::tir
