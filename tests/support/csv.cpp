#include "csv.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rtire::test {
namespace {
std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (const char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}
}  // namespace

int CsvTable::Col(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  return -1;
}

double CsvTable::Num(std::size_t row, const std::string& name) const {
  const int c = Col(name);
  if (c < 0) throw std::runtime_error("no column " + name);
  const std::string& s = rows.at(row).at(static_cast<std::size_t>(c));
  if (s == "nan" || s == "NaN") return std::nan("");
  return std::strtod(s.c_str(), nullptr);
}

const std::string& CsvTable::Str(std::size_t row, const std::string& name) const {
  const int c = Col(name);
  if (c < 0) throw std::runtime_error("no column " + name);
  return rows.at(row).at(static_cast<std::size_t>(c));
}

bool ReadCsv(const std::string& path, CsvTable& out) {
  std::ifstream f(path);
  if (!f) return false;
  std::string line;
  if (!std::getline(f, line)) return false;
  out.header = Split(line);
  out.rows.clear();
  while (std::getline(f, line)) {
    if (line.empty() || line == "\r") continue;
    out.rows.push_back(Split(line));
  }
  return true;
}

std::string ReadText(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return {};
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace rtire::test
