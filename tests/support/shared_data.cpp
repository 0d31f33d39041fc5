#include "shared_data.h"

#include <cstdlib>
#include <sys/stat.h>

namespace rtire::test {

std::string SharedDataDir() {
  const char* env = std::getenv("RTIRE_SHARED_DATA");
  const std::string dir = (env != nullptr && *env != '\0') ? std::string(env) : std::string(RTIRE_SHARED_DATA_DEFAULT);
  struct stat st {};
  if (stat((dir + "/harty").c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) return {};
  return dir;
}

}  // namespace rtire::test
