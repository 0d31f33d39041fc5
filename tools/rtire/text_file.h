// Whole-file reading for the tools, with one size limit for every file they read (property
// files, `rtire eval` CSV input, replay logs): a larger file, or a device that never ends, is
// refused with a clear error instead of being read into memory.
#pragma once

#include <cstddef>
#include <istream>
#include <string>

namespace rtire::tools {

/// Largest input the tools accept, bytes (64 MiB). The biggest file they are meant for, a replay
/// log of 10^5 steps, is about 40 MiB; a property file is a few KB. Within this limit every line
/// and column number fits the int the messages use.
inline constexpr std::size_t kMaxInputBytes = std::size_t{64} << 20;

/// Reads the file at `path` whole into `out`. False with a one-line "PATH: error: ..." message
/// when it cannot be opened or read, or is larger than `max_bytes`.
bool ReadTextFile(const std::string& path, std::string& out, std::string& error,
                  std::size_t max_bytes = kMaxInputBytes);

/// The same for an open stream (standard input); `name` is used in the message.
bool ReadTextStream(std::istream& in, const std::string& name, std::string& out, std::string& error,
                    std::size_t max_bytes = kMaxInputBytes);

}  // namespace rtire::tools
