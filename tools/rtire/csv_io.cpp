#include "rtire/csv_io.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rtire::tools {

CsvRow SplitCsvLine(const std::string& line, int line_no) {
  CsvRow row;
  row.line = line_no;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string::npos ? line.size() : comma;
    std::size_t a = start, b = end;
    while (a < b && (line[a] == ' ' || line[a] == '\t')) ++a;
    while (b > a && (line[b - 1] == ' ' || line[b - 1] == '\t' || line[b - 1] == '\r')) --b;
    row.cells.push_back(CsvCell{line.substr(a, b - a), static_cast<int>(a) + 1});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return row;
}

bool ParseCsvNumber(const std::string& text, double& out) {
  if (text.empty()) return false;
  const char* b = text.c_str();
  const char* e = b + text.size();
  if (*b == '+') ++b;
  const std::from_chars_result r = std::from_chars(b, e, out);
  return r.ec == std::errc() && r.ptr == e;
}

std::string FormatExact(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  // Shortest of %.15g/%.16g/%.17g that reads back exactly.
  char buf[40];
  for (const int prec : {15, 16, 17}) {
    std::snprintf(buf, sizeof buf, "%.*g", prec, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace rtire::tools
