#include "rtire/text_file.h"

#include <fstream>

namespace rtire::tools {

bool ReadTextStream(std::istream& in, const std::string& name, std::string& out, std::string& error,
                    std::size_t max_bytes) {
  out.clear();
  char chunk[1 << 16];
  while (in) {
    in.read(chunk, sizeof chunk);
    const std::size_t n = static_cast<std::size_t>(in.gcount());
    if (n > max_bytes - out.size()) {
      out.clear();
      error = name + ": error: larger than " + std::to_string(max_bytes) +
              " bytes, the tools' input limit";
      return false;
    }
    out.append(chunk, n);
  }
  if (in.bad()) {
    out.clear();
    error = name + ": error: read error";
    return false;
  }
  return true;
}

bool ReadTextFile(const std::string& path, std::string& out, std::string& error,
                  std::size_t max_bytes) {
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    out.clear();
    error = path + ": error: cannot open file";
    return false;
  }
  return ReadTextStream(f, path, out, error, max_bytes);
}

}  // namespace rtire::tools
