// Fuzz target: the `rtire eval` CSV reader (tools/rtire/eval_cmd.h EvalCsv) on any text, with a
// built-in tyre, --extras and --kappa running chosen by the first byte. Contract: no crash, no sanitizer finding; on success
// one output row per input row, every number in it finite (a bad operating point gives flags,
// never NaN); on failure a "NAME:LINE:COL: error: " message.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_common.h"
#include "rtire/csv_io.h"
#include "rtire/eval_cmd.h"

namespace rtire::fuzz {
namespace {

// Input rows: lines that are not blank, less the header.
std::size_t DataRows(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") != std::string::npos) ++n;
  }
  return n == 0 ? 0 : n - 1;
}

void CheckOutput(const std::string& result, bool extras, std::size_t rows) {
  std::istringstream in(result);
  std::string line;
  std::size_t n = 0;
  const std::size_t numbers = extras ? 22 : 6;  // the flags cell is the 7th
  while (std::getline(in, line)) {
    if (n++ == 0) continue;  // header
    const tools::CsvRow row = tools::SplitCsvLine(line, 1);
    Check(row.cells.size() == numbers + 1, "an output row has the wrong cell count");
    for (std::size_t i = 0; i < row.cells.size(); ++i) {
      if (i == 6) continue;
      double v = 0;
      Check(tools::ParseCsvNumber(row.cells[i].text, v), "an output cell is not a number");
      Check(std::isfinite(v), "an output number is not finite");
    }
  }
  Check(n == rows + 1, "not one output row per input row");
}

}  // namespace
}  // namespace rtire::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rtire;
  if (size == 0) return 0;
  const std::size_t tyre = data[0] % fuzz::BuiltinCount();
  const bool extras = (data[0] & 0x80) != 0;
  const bool running_kappa = (data[0] & 0x40) != 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  std::string result, error;
  if (tools::EvalCsv(fuzz::Builtin(tyre), text, "fuzz.csv", extras, running_kappa, result, error)) {
    fuzz::CheckOutput(result, extras, fuzz::DataRows(text));
  } else {
    fuzz::Check(error.rfind("fuzz.csv:", 0) == 0 && error.find(": error: ") != std::string::npos,
                "an EvalCsv error is not a NAME:LINE:COL: error: message");
  }
  return 0;
}
