#include "replay/hex_float.h"

#include <cstring>

namespace rtire::replay {
namespace {

int HexDigit(char c) noexcept {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

double FromBits(std::uint64_t bits) noexcept {
  double v = 0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

constexpr std::uint64_t kSignBit = 1ull << 63;
constexpr int kFractionBits = 52;
constexpr int kExponentBias = 1023;

}  // namespace

bool ParseUnsigned(std::string_view text, std::uint64_t& value) noexcept {
  if (text.empty() || text.size() > 19) return false;
  std::uint64_t v = 0;
  for (const char c : text) {
    if (c < '0' || c > '9') return false;
    v = v * 10 + static_cast<std::uint64_t>(c - '0');
  }
  value = v;
  return true;
}

bool ParseHexDouble(std::string_view text, double& value) noexcept {
  std::uint64_t sign = 0;
  if (!text.empty() && text[0] == '-') {
    sign = kSignBit;
    text.remove_prefix(1);
  }
  if (text == "inf") {
    value = FromBits(sign | 0x7FF0000000000000ull);
    return true;
  }
  if (text == "nan") {
    value = FromBits(sign | 0x7FF8000000000000ull);
    return true;
  }
  if (text.size() < 6 || text[0] != '0' || text[1] != 'x') return false;
  const int lead = HexDigit(text[2]);
  if (lead != 0 && lead != 1) return false;
  std::size_t i = 3;
  std::uint64_t fraction = 0;
  int fraction_digits = 0;
  if (text[i] == '.') {
    for (++i; i < text.size() && HexDigit(text[i]) >= 0; ++i) {
      if (++fraction_digits > kFractionBits / 4) return false;
      fraction = fraction << 4 | static_cast<std::uint64_t>(HexDigit(text[i]));
    }
    if (fraction_digits == 0) return false;
  }
  fraction <<= 4 * (kFractionBits / 4 - fraction_digits);
  if (i + 2 >= text.size() || text[i] != 'p') return false;
  ++i;
  const bool negative_exponent = text[i] == '-';
  if (text[i] != '-' && text[i] != '+') return false;
  std::uint64_t magnitude = 0;
  if (!ParseUnsigned(text.substr(i + 1), magnitude) || magnitude > 1100) return false;
  const std::int64_t exponent = negative_exponent ? -static_cast<std::int64_t>(magnitude)
                                                  : static_cast<std::int64_t>(magnitude);
  std::uint64_t bits = 0;
  if (lead == 1) {
    const std::int64_t biased = exponent + kExponentBias;
    if (biased <= 0 || biased >= 2047) return false;  // "%a" writes these as 0x0.hhh / inf
    bits = static_cast<std::uint64_t>(biased) << kFractionBits | fraction;
  } else if (fraction == 0) {
    if (exponent != 0) return false;
    bits = 0;
  } else {
    if (exponent != 1 - kExponentBias) return false;  // subnormal: 0x0.hhhp-1022
    bits = fraction;
  }
  value = FromBits(sign | bits);
  return true;
}

}  // namespace rtire::replay
