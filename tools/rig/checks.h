// A rig scenario's checks and its files (tools/rtire/rig_*.cpp): each check a name, a verdict and
// what was measured, listed in summary.md as "- pass NAME: DETAIL" or "- **FAIL** NAME: DETAIL".
#pragma once

#include <string>
#include <vector>

namespace rtire::rig {

struct Check {
  std::string name;
  bool pass = false;
  std::string detail;  ///< the measured figures beside their bound
};

/// True when every check passed (and for none).
bool AllPass(const std::vector<Check>& checks);

/// The checks as summary.md lists them, one line each.
std::string ChecksMarkdown(const std::vector<Check>& checks);

/// Writes `text` to `path` (binary, replacing it); false when it could not be written.
bool WriteText(const std::string& path, const std::string& text);

}  // namespace rtire::rig
