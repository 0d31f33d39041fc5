#include "rtire/port/file.h"

#include <cstdio>
#include <cstdlib>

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
    case FileStatus::kOutOfMemory: return "out of memory reading the file";
  }
  return "unknown";
}

FileBuffer::~FileBuffer() { Release(); }

void FileBuffer::Release() noexcept {
  std::free(data_);
  data_ = nullptr;
  size_ = 0;
}

FileStatus FileBuffer::Read(const char* path, std::size_t max_bytes) noexcept {
  constexpr std::size_t kFirstCapacity = std::size_t{1} << 16;
  FileStatus fs = FileStatus::kTooLarge;
  // Grows until the file fits: a property file of any size is read without a stat call.
  for (std::size_t cap = kFirstCapacity; fs == FileStatus::kTooLarge && cap <= max_bytes; cap <<= 2) {
    Release();
    data_ = static_cast<char*>(std::malloc(cap));
    if (data_ == nullptr) return FileStatus::kOutOfMemory;
    fs = ReadFile(path, data_, cap, size_);
  }
  if (fs != FileStatus::kOk) Release();
  return fs;
}

}  // namespace rtire::port
