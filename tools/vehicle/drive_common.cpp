#include "vehicle/drive_common.h"

#include <cstdarg>
#include <cstdio>

namespace rtire::vehicle {

std::string Fmt(const char* f, ...) {
  char b[320];
  va_list args;
  va_start(args, f);
  std::vsnprintf(b, sizeof b, f, args);
  va_end(args);
  return b;
}

}  // namespace rtire::vehicle
