// The project's own property files (data/tyres/*.tir), compiled in as text so every command,
// the C ABI and the FMU accept `builtin:NAME` without a file system.
#pragma once

#include <cstddef>
#include <string_view>

namespace rtire {

struct BuiltinTyre {
  const char* name;  ///< file stem, e.g. "harty_tg2"
  const char* text;  ///< the whole .tir file (NUL-terminated)
};
extern const BuiltinTyre kBuiltinTyres[];
extern const std::size_t kBuiltinTyreCount;

/// The default tyre of `rtire eval` / `rtire rig` when no --tir is given.
inline constexpr const char* kDefaultTyre = "harty_tg2";

/// The built-in tyre called `name` (without "builtin:"), or nullptr.
inline const BuiltinTyre* FindBuiltinTyre(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kBuiltinTyreCount; ++i) {
    if (name == kBuiltinTyres[i].name) return &kBuiltinTyres[i];
  }
  return nullptr;
}

}  // namespace rtire
