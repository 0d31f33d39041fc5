#include "fit/csv_data.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "rtire/csv_io.h"

namespace rtire::fit {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

struct Column {
  const char* name;
  double Sample::*field;  ///< nullptr: read and checked, not used (N, RL, RE, SR)
  double factor;          ///< to ISO-W SI, sign included
  std::uint16_t bit;
  bool required;
};

const Column kSae[] = {
    {"ET", &Sample::t_s, 1.0, 0, false},        {"V", &Sample::vx_mps, 1.0 / 3.6, 0, true},
    {"N", nullptr, 1.0, 0, false},              {"SA", &Sample::alpha_rad, -kDeg, 0, true},
    {"IA", &Sample::gamma_rad, kDeg, 0, false}, {"RL", nullptr, 1.0, 0, false},
    {"RE", nullptr, 1.0, 0, false},             {"P", &Sample::p_pa, 1e3, 0, false},
    {"FX", &Sample::Fx_N, 1.0, kFx, false},     {"FY", &Sample::Fy_N, -1.0, kFy, false},
    {"FZ", &Sample::Fz_N, -1.0, 0, true},       {"MX", &Sample::Mx_Nm, 1.0, kMx, false},
    {"MZ", &Sample::Mz_Nm, -1.0, kMz, false},   {"SL", &Sample::kappa, 1.0, 0, true},
    {"SR", nullptr, 1.0, 0, false},
};
const Column kIso[] = {
    {"t_s", &Sample::t_s, 1.0, 0, false},          {"fz_n", &Sample::Fz_N, 1.0, 0, true},
    {"kappa", &Sample::kappa, 1.0, 0, true},       {"alpha_rad", &Sample::alpha_rad, 1.0, 0, true},
    {"gamma_rad", &Sample::gamma_rad, 1.0, 0, false}, {"vx_mps", &Sample::vx_mps, 1.0, 0, true},
    {"p_pa", &Sample::p_pa, 1.0, 0, false},        {"fx_n", &Sample::Fx_N, 1.0, kFx, false},
    {"fy_n", &Sample::Fy_N, 1.0, kFy, false},      {"mx_nm", &Sample::Mx_Nm, 1.0, kMx, false},
    {"my_nm", &Sample::My_Nm, 1.0, kMy, false},    {"mz_nm", &Sample::Mz_Nm, 1.0, kMz, false},
};

bool Fail(DataError& err, const std::string& file, int line, const std::string& channel, const std::string& msg) {
  err = DataError{file, line, channel, msg};
  return false;
}

}  // namespace

bool AppendCsvSamples(const std::string& text, const std::string& file, CsvConvention conv, Dataset& data,
                      DataError& err) {
  const Column* table = conv == CsvConvention::kSae ? kSae : kIso;
  const std::size_t table_n = conv == CsvConvention::kSae ? std::size(kSae) : std::size(kIso);
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  std::vector<const Column*> columns;
  std::uint16_t outputs = 0;
  const int file_index = static_cast<int>(data.files.size());
  bool first_row = true;
  double t0 = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const tools::CsvRow row = tools::SplitCsvLine(line, line_no);
    if (columns.empty()) {  // the header
      for (const tools::CsvCell& c : row.cells) {
        const Column* col = nullptr;
        for (std::size_t i = 0; i < table_n; ++i)
          if (c.text == table[i].name) col = &table[i];
        if (!col) return Fail(err, file, line_no, c.text, "unknown column for this --csv convention");
        if (std::find(columns.begin(), columns.end(), col) != columns.end())
          return Fail(err, file, line_no, c.text, "repeated column");
        columns.push_back(col);
        outputs = static_cast<std::uint16_t>(outputs | col->bit);
      }
      for (std::size_t i = 0; i < table_n; ++i)
        if (table[i].required && std::find(columns.begin(), columns.end(), &table[i]) == columns.end())
          return Fail(err, file, line_no, table[i].name, "missing column");
      if (outputs == 0) return Fail(err, file, line_no, "", "no force or moment column");
      data.files.push_back(file);
      continue;
    }
    if (row.cells.size() != columns.size())
      return Fail(err, file, line_no, row.cells.size() < columns.size() ? columns[row.cells.size()]->name : "",
                  "truncated or overlong row: " + std::to_string(row.cells.size()) + " cells for " +
                      std::to_string(columns.size()) + " columns");
    Sample s;
    s.measured = outputs;
    s.file = file_index;
    s.line = line_no;
    for (std::size_t i = 0; i < columns.size(); ++i) {
      double v = 0;
      if (!tools::ParseCsvNumber(row.cells[i].text, v) || !std::isfinite(v))
        return Fail(err, file, line_no, columns[i]->name, "'" + row.cells[i].text + "' is not a finite number");
      if (columns[i]->field) s.*(columns[i]->field) = v * columns[i]->factor;
    }
    if (first_row) t0 = s.t_s;
    first_row = false;
    s.t_s -= t0;
    std::string channel, why;
    if (!PlausibleSample(s, channel, why)) return Fail(err, file, line_no, channel, why);
    data.samples.push_back(s);
  }
  if (columns.empty()) return Fail(err, file, line_no, "", "empty file: no header row");
  if (first_row) return Fail(err, file, line_no, "", "no data rows");
  return true;
}

}  // namespace rtire::fit
