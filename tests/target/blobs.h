// Files embedded in a target program at build time (golden logs, property files, reference
// rows): tests/target/CMakeLists.txt writes each program's table with `.incbin`, NUL-terminated.
#pragma once

#include <cstddef>
#include <string_view>

namespace rtire::target {

struct Blob {
  const char* name;  ///< e.g. "harty_car.tir", "golden/manoeuvre_harty_car_1khz.log"
  const char* data;  ///< NUL-terminated contents
  std::size_t size;  ///< bytes, without the NUL
};

/// This program's blobs.
extern const Blob kBlobs[];
extern const std::size_t kBlobCount;

/// The blob called `name`, nullptr when the program has none.
const Blob* FindBlob(std::string_view name) noexcept;

/// The built-in tyre NAME, i.e. blob "NAME.tir" (replay.h's TyreTextLookup).
const char* BuiltinTyreText(std::string_view name) noexcept;

}  // namespace rtire::target
