#include "rig/checks.h"

#include <fstream>

namespace rtire::rig {

bool AllPass(const std::vector<Check>& checks) {
  for (const Check& c : checks)
    if (!c.pass) return false;
  return true;
}

std::string ChecksMarkdown(const std::vector<Check>& checks) {
  std::string m;
  for (const Check& c : checks) m += std::string(c.pass ? "- pass " : "- **FAIL** ") + c.name + ": " + c.detail + "\n";
  return m;
}

bool WriteText(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  return static_cast<bool>(f);
}

}  // namespace rtire::rig
