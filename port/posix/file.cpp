#include "rtire/port/file.h"

#include <cstdio>

namespace rtire::port {

FileStatus ReadFile(const char* path, char* buf, std::size_t capacity, std::size_t& size) noexcept {
  size = 0;
  std::FILE* f = std::fopen(path, "rb");
  if (f == nullptr) return FileStatus::kNotFound;
  const std::size_t n = std::fread(buf, 1, capacity, f);
  const bool err = std::ferror(f) != 0;
  const bool more = n == capacity && std::fgetc(f) != EOF;
  std::fclose(f);
  if (err) return FileStatus::kReadError;
  if (more) return FileStatus::kTooLarge;
  size = n;
  return FileStatus::kOk;
}

const char* ToString(FileStatus s) noexcept {
  switch (s) {
    case FileStatus::kOk: return "ok";
    case FileStatus::kNotFound: return "cannot open file";
    case FileStatus::kReadError: return "read error";
    case FileStatus::kTooLarge: return "file too large";
  }
  return "unknown";
}

}  // namespace rtire::port
