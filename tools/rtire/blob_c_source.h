// The C/C++ source form of a model blob (`rtire tir export-model --format c`).
#pragma once

#include <cstddef>
#include <string>

namespace rtire::tools {

/// The C/C++ source of `--format c`: `const unsigned char SYMBOL[N]` (8-byte aligned, external
/// linkage, C linkage in C++) and `const size_t SYMBOL_size = N`; `source` names the input in
/// the leading comment.
std::string FormatBlobAsC(const unsigned char* blob, std::size_t size, const std::string& symbol,
                          const std::string& source);

}  // namespace rtire::tools
