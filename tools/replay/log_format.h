// The one reader of replay logs (docs/runtime.md "Replay log"), shared by `rtire replay check`
// (replay/replay_log.h) and the target tests (tests/target/replay.h). Allocation-free and
// noexcept, so it runs on the bare-metal targets; numbers are read exactly without strtod
// (replay/hex_float.h). The format, line by line:
//   rtire-replay 1
//   tyre <spec>                path or builtin:NAME
//   scenario <name>
//   dt_ns <integer>
//   config <key> <value> ...   every TireConfig field the runtime reads (hex floats, 0/1 flags)
//   columns <name> ...         the names of a row's fields after the leading "r"
//   r <field> ...              one per step: inputs | outputs | state, space separated
//   end <rows>
// Lines starting with '#' and lines of blanks only are skipped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "rtire/tire.h"

namespace rtire::replay {

inline constexpr int kFormatVersion = 1;
inline constexpr std::size_t kInputs = 31;   ///< input columns of a row
inline constexpr std::size_t kOutputs = 37;  ///< output and state columns of a row
extern const char* const kInputColumns[kInputs];
extern const char* const kOutputColumns[kOutputs];

/// What is wrong with a log: `text`, then `subject` (the offending word, may be empty), then
/// `suffix`, at 1-based `line` (0: the log ended early). The texts are static; `subject`
/// points into the log.
struct LogError {
  const char* text = "";
  std::string_view subject;
  const char* suffix = "";
  std::uint32_t line = 0;
};

/// Words of a line, split on blanks (space, tab, CR).
class Words {
 public:
  explicit Words(std::string_view line) noexcept : rest_(line) {}
  bool Next(std::string_view& word) noexcept;
  /// What is left of the line after the words read so far.
  std::string_view rest() const noexcept { return rest_; }

 private:
  std::string_view rest_;
};

/// Lines of a text ('\n' ends one), with their 1-based numbers.
class Lines {
 public:
  explicit Lines(std::string_view text) noexcept : rest_(text) {}
  bool Next(std::string_view& line) noexcept;
  std::uint32_t number() const noexcept { return number_; }

 private:
  std::string_view rest_;
  std::uint32_t number_ = 0;
};

/// A log's header: what rebuilds its Tire. `tyre` and `scenario` point into the log.
struct Header {
  std::string_view tyre;
  std::string_view scenario;
  Dt dt{};
  TireConfig config{};
};

/// Reads the header lines up to and including "columns"; false with `error`.
bool ReadHeader(Lines& lines, Header& header, LogError& error) noexcept;

/// A row's body, after ReadHeader: for every "r" line, `on_row(inputs, inputs_text, words)`
/// with the row's inputs parsed, the inputs' text verbatim and `words` at its first output
/// field; on_row returns false (having set error.text) to stop. Returns true at an "end" line
/// whose count matches the rows; false with `error` on anything else. `rows` counts the rows.
template <typename OnRow>
bool ReadRows(Lines& lines, OnRow&& on_row, std::uint32_t& rows, LogError& error) noexcept;

/// Parses a row's 31 input fields from `words` (as the host writes them: double, then Real).
bool ParseInputs(Words& words, WheelInput& in, LogError& error) noexcept;
/// Parses a row's 37 output fields (integers for health, tick and in_contact); false with
/// `error` on a malformed field, a missing one or one too many.
bool ParseOutputs(Words& words, double (&values)[kOutputs], LogError& error) noexcept;
/// true for the output columns written as decimal integers (health, state.tick, in_contact).
bool IsIntegerColumn(std::size_t column) noexcept;
/// The output columns of a step in log order as doubles (integers exactly).
void OutputValues(const StepOutput& out, const StepDiagnostics& diag, const TireState& state,
                  double (&values)[kOutputs]) noexcept;

// ---- implementation of ReadRows --------------------------------------------------------------

namespace detail {
enum class BodyLine : std::uint8_t { kSkip, kRow, kEnd, kError };
/// Classifies a body line; for a row, parses its inputs (`inputs_text` their text).
BodyLine ReadBodyLine(std::string_view line, Words& words, WheelInput& in, std::string_view& inputs_text,
                      std::uint32_t rows, LogError& error) noexcept;
}  // namespace detail

template <typename OnRow>
bool ReadRows(Lines& lines, OnRow&& on_row, std::uint32_t& rows, LogError& error) noexcept {
  rows = 0;
  std::string_view line, inputs_text;
  WheelInput in;
  while (lines.Next(line)) {
    Words words(line);
    const detail::BodyLine kind = detail::ReadBodyLine(line, words, in, inputs_text, rows, error);
    if (kind == detail::BodyLine::kSkip) continue;
    if (kind == detail::BodyLine::kRow) {
      ++rows;
      if (on_row(in, inputs_text, words)) continue;
    }
    if (kind == detail::BodyLine::kEnd) return true;
    error.line = lines.number();
    return false;
  }
  error = LogError{"log has no end line (truncated?)", {}, "", 0};
  return false;
}

}  // namespace rtire::replay
