// rtire port: reading whole files (declarations only; the core never includes this). Backends:
// port/posix/file.cpp.
#pragma once

#include <cstddef>
#include <string_view>

namespace rtire::port {

enum class FileStatus { kOk, kNotFound, kReadError, kTooLarge, kOutOfMemory };

/// Reads the file at `path` into buf (capacity bytes). On kOk, `size` holds the byte count.
FileStatus ReadFile(const char* path, char* buf, std::size_t capacity, std::size_t& size) noexcept;

const char* ToString(FileStatus s) noexcept;

/// The largest file a FileBuffer reads by default, bytes: far beyond any property file.
inline constexpr std::size_t kMaxFileBufferBytes = std::size_t{64} << 20;

/// A whole file in one heap buffer, for set-up code that reads a property file once (the C ABI's
/// rtire_tyre_create, the STI's INIT): never for a real-time loop. The buffer starts at 64 KiB
/// and grows fourfold until the file fits or max_bytes is passed; the destructor frees it.
class FileBuffer {
 public:
  FileBuffer() = default;
  FileBuffer(const FileBuffer&) = delete;
  FileBuffer& operator=(const FileBuffer&) = delete;
  ~FileBuffer();

  /// Reads `path` whole; earlier content is dropped. kTooLarge beyond max_bytes, kOutOfMemory
  /// when the buffer cannot be allocated. text() is empty unless kOk.
  FileStatus Read(const char* path, std::size_t max_bytes = kMaxFileBufferBytes) noexcept;

  /// The bytes read by the last successful Read (not NUL-terminated).
  std::string_view text() const noexcept { return {data_, size_}; }

 private:
  void Release() noexcept;

  char* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace rtire::port
