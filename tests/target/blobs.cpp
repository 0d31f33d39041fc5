#include "blobs.h"

namespace rtire::target {

const Blob* FindBlob(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kBlobCount; ++i)
    if (name == kBlobs[i].name) return &kBlobs[i];
  return nullptr;
}

const char* BuiltinTyreText(std::string_view name) noexcept {
  char file[64];
  constexpr std::string_view kSuffix = ".tir";
  if (name.size() + kSuffix.size() >= sizeof file) return nullptr;
  name.copy(file, name.size());
  kSuffix.copy(file + name.size(), kSuffix.size());
  const Blob* b = FindBlob(std::string_view(file, name.size() + kSuffix.size()));
  return b != nullptr ? b->data : nullptr;
}

}  // namespace rtire::target
