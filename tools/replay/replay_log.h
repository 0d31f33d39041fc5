// Replay logs of the tyre runtime (docs/runtime.md "Replay log"): one text row per step with
// every input and output of Tire::Step, doubles in C99 hex-float (%a) so they round-trip exactly.
// Recording runs a named scenario; checking re-runs the logged inputs through a fresh Tire and
// compares every output bit for bit, the log read by the one reader replay/log_format.h (which
// the target tests use too). Tool-side code: it allocates and does I/O (core does none).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "rtire/tire.h"

namespace rtire::tools {

inline constexpr int kReplayFormatVersion = 1;

/// Everything needed to rebuild the Tire of a log.
struct ReplayHeader {
  std::string tyre = "builtin:harty_car";  ///< property file path or builtin:NAME
  std::string scenario;                     ///< scenario that produced the log (informative)
  Dt dt{};
  TireConfig config{};
};

/// A scenario: a header and the per-step wheel inputs it produced (closed-loop scenarios record
/// what the tyre was actually given).
struct ReplayRecording {
  ReplayHeader header;
  std::vector<WheelInput> inputs;
};

/// Names of the built-in scenarios ("manoeuvre", "drop_stop").
std::vector<std::string> ReplayScenarioNames();

/// Runs scenario `name` on `tyre` at dt; false with `error` if the name or tyre is unknown.
bool RecordScenario(const std::string& name, const std::string& tyre, Dt dt, ReplayRecording& out,
                    std::string& error);

/// The full log text of a recording: header lines, the column line, one row per step
/// (inputs, then the fresh Tire's outputs and state after the step), an end line.
bool FormatLog(const ReplayRecording& rec, std::string& text, std::string& error);

/// Result of checking a log against a fresh run.
struct ReplayCheck {
  std::size_t rows = 0;        ///< rows compared
  std::size_t mismatches = 0;  ///< rows whose outputs differ in any bit
  std::string first;           ///< description of the first mismatch ("row N column NAME: log X, run Y")
};

/// Parses a log and re-runs it; false with `error` on a malformed log or unloadable tyre.
bool CheckLog(const std::string& text, ReplayCheck& result, std::string& error);

/// Gives the model a log's `tyre` line names (a path or builtin:NAME), or nullptr with `error`.
/// The model must outlive the check.
using TyreResolver = std::function<const Model*(const std::string& spec, std::string& error)>;

/// CheckLog with the caller's resolver in place of LoadTyre (e.g. one that refuses files).
bool CheckLog(const std::string& text, const TyreResolver& resolve, ReplayCheck& result,
              std::string& error);

/// "%a" text of a double (what the log writes).
std::string HexDouble(double v);

}  // namespace rtire::tools
