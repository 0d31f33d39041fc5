// CSV reading and exact number writing for the tools (may allocate; not real-time code).
#pragma once

#include <istream>
#include <string>
#include <vector>

namespace rtire::tools {

struct CsvCell {
  std::string text;
  int column = 1;  ///< 1-based character column where the cell starts
};

struct CsvRow {
  std::vector<CsvCell> cells;
  int line = 0;  ///< 1-based line number
};

/// Splits one line at commas (no quoting: numeric files); strips CR and surrounding blanks.
CsvRow SplitCsvLine(const std::string& line, int line_no);

/// Parses a whole cell as a finite-or-not double ("nan", "inf" allowed); false if malformed.
bool ParseCsvNumber(const std::string& text, double& out);

/// Shortest text that reads back to exactly the same double (%.17g), "nan"/"inf"/"-inf".
std::string FormatExact(double v);

}  // namespace rtire::tools
