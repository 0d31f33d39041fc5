// TYDEX 1.3 measurement files (van Oosten et al. 1999): the **HEADER, **COMMENTS, **CONSTANTS,
// **MEASURCHANNELS, **MEASURDATA and **END blocks, '!' comment lines. Constants and channels are
// fixed-width lines: name in columns 1-10, description 11-40, unit 41-50, then the value
// (constants) or the factor, measurement offset and physical offset (channels). A channel's
// value in its unit is factor * (raw - measurement offset) + physical offset. docs/fit.md.
#pragma once

#include <string>
#include <vector>

#include "fit/data.h"

namespace rtire::fit {

struct TydexItem {           ///< a header entry, a constant or a channel
  std::string name;          ///< columns 1-10, e.g. "FZW"
  std::string description;   ///< columns 11-40
  std::string unit;          ///< columns 41-50, e.g. "N"
  std::string value;         ///< constants and header: the text after column 50
  double factor = 1;         ///< channels: conversion factor
  double meas_offset = 0;    ///< channels: measurement offset (in raw units)
  double phys_offset = 0;    ///< channels: physical offset (in the channel's unit)
  int line = 0;
};

struct TydexFile {
  std::vector<TydexItem> header;
  std::vector<std::string> comments;
  std::vector<TydexItem> constants;
  std::vector<TydexItem> channels;
  std::vector<std::vector<double>> rows;  ///< raw values, one per channel
  std::vector<int> row_lines;             ///< 1-based line of each row
};

/// Parses `text` (CRLF or LF). False with `err` (file, line, channel) on a malformed file: a
/// missing or misplaced block, a truncated line, a number that is not one or not finite.
bool ParseTydex(const std::string& text, const std::string& file, TydexFile& out, DataError& err);

/// The file as text, every number written so that it reads back exactly.
std::string WriteTydex(const TydexFile& f);

/// Appends the file's samples to `data` (converted to SI with the unit table; ISO-W = TYDEX-W
/// signs) and fills the prerequisites the constants give where `data` has none yet. False with
/// `err` on a missing channel, an unknown unit or an absurd value.
bool AppendTydexSamples(const TydexFile& f, const std::string& file, Dataset& data, DataError& err);

}  // namespace rtire::fit
