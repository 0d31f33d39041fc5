// The project's own property files (data/tyres/*.tir), compiled into the tool.
#pragma once

#include <cstddef>

namespace rtire::tools {

struct BuiltinTyre {
  const char* name;  ///< file stem, e.g. "harty_tg2"
  const char* text;  ///< the whole .tir file
};
extern const BuiltinTyre kBuiltinTyres[];
extern const std::size_t kBuiltinTyreCount;

/// The default tyre of `rtire eval` / `rtire rig` when no --tir is given.
inline constexpr const char* kDefaultTyre = "harty_tg2";

}  // namespace rtire::tools
