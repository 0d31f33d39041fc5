// rtire: FNV-1a 64, the checksum of rtire's binary blobs (the C ABI's and the FMU's state blobs,
// the model blob of rtire/model_blob.h). It detects accidental corruption: every single-byte
// change alters it. It is not a defence against deliberate tampering.
#pragma once

#include <cstddef>
#include <cstdint>

namespace rtire {

inline constexpr std::uint64_t kFnv1a64Offset = 0xcbf29ce484222325ull;
inline constexpr std::uint64_t kFnv1a64Prime = 0x100000001b3ull;

/// FNV-1a 64 of n bytes at data, continuing from h (kFnv1a64Offset to start).
inline std::uint64_t Fnv1a64(const void* data, std::size_t n,
                             std::uint64_t h = kFnv1a64Offset) noexcept {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= kFnv1a64Prime;
  }
  return h;
}

}  // namespace rtire
