// rtire port: reading whole files into caller-provided storage (declarations only; the core
// never includes this). Backends: port/posix/file.cpp.
#pragma once

#include <cstddef>
#include <string_view>

namespace rtire::port {

enum class FileStatus { kOk, kNotFound, kReadError, kTooLarge };

/// Reads the file at `path` into buf (capacity bytes). On kOk, `size` holds the byte count.
FileStatus ReadFile(const char* path, char* buf, std::size_t capacity, std::size_t& size) noexcept;

const char* ToString(FileStatus s) noexcept;

}  // namespace rtire::port
