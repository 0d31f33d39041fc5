// Exact parsing of the replay logs' numbers without strtod (which allocates in newlib): C99
// hex floats as glibc's "%a" writes them ([-]0x1.hhhp±d, [-]0x0p+0, subnormals [-]0x0.hhhp-1022,
// inf, nan) and unsigned decimals. Each returns false on anything else.
#pragma once

#include <cstdint>
#include <string_view>

namespace rtire::replay {

bool ParseHexDouble(std::string_view text, double& value) noexcept;
bool ParseUnsigned(std::string_view text, std::uint64_t& value) noexcept;

}  // namespace rtire::replay
