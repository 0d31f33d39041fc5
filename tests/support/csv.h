// Test-side CSV reading (may allocate).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace rtire::test {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  int Col(const std::string& name) const;  ///< column index or -1
  double Num(std::size_t row, const std::string& name) const;  ///< "nan" -> NaN
  const std::string& Str(std::size_t row, const std::string& name) const;
};

/// Reads a comma-separated file with a header line. Returns false if it cannot be read.
bool ReadCsv(const std::string& path, CsvTable& out);

/// Whole file as a string ("" if unreadable).
std::string ReadText(const std::string& path);

}  // namespace rtire::test
