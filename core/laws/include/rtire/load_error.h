// rtire: what a force law's Load reports when it rejects a property file, and the parsed .tir
// document it reads (declared only: the runtime headers need neither the parser nor its
// capacities; rtire/tir.h defines it).
#pragma once

#include <cstdint>
#include <string_view>

#include "rtire/status.h"

namespace rtire {

namespace tir {
class Document;
}  // namespace tir

/// Why a property file was rejected: the key and its line (0 if the key is missing).
struct LoadError {
  Status status = Status::kOk;
  std::int32_t line = 0;
  std::string_view key;
  const char* message = "";
};

}  // namespace rtire
