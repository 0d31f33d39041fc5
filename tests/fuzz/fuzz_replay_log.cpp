// Fuzz target: the replay-log reader (tools/rtire/replay_log.h CheckLog) on any text. Contract:
// no crash, no sanitizer finding; on success the rows compared are counted and the mismatches
// are at most the rows; on failure an error message. A log names its tyre; the target only
// lets built-in tyres through ("tyre builtin:NAME"), so it never opens a file.
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "fuzz_common.h"
#include "rtire/replay_log.h"

namespace {

// True if every "tyre X" line (split as CheckLog splits: getline, then whitespace) names a
// built-in tyre.
bool OnlyBuiltinTyres(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string first, second;
    if (words >> first && first == "tyre" && words >> second && second.rfind("builtin:", 0) != 0)
      return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rtire;
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (!OnlyBuiltinTyres(text)) return 0;
  tools::ReplayCheck r;
  std::string error;
  if (tools::CheckLog(text, r, error)) {
    fuzz::Check(r.mismatches <= r.rows, "more mismatches than rows");
    fuzz::Check((r.mismatches == 0) == r.first.empty(), "a mismatch without its description");
  } else {
    fuzz::Check(!error.empty(), "CheckLog failed without a message");
  }
  return 0;
}
