// Allocation-free replay of the committed golden logs, read by the one log reader
// (tools/replay/log_format.h, docs/runtime.md "Replay log"): the header configures a fresh Tire
// on a built-in tyre, every row's inputs are stepped, and every output is compared with the
// log's to the last bit. Runs on the bare-metal targets and, in the host float build, writes
// and checks the float goldens.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "replay/log_format.h"
#include "rtire/law_load.h"
#include "rtire/model.h"
#include "rtire/tir.h"
#include "rtire/tire.h"

namespace rtire::target {

inline constexpr std::size_t kLogInputs = replay::kInputs;    ///< input columns of a row
inline constexpr std::size_t kLogOutputs = replay::kOutputs;  ///< output and state columns of a row

/// The property-file text of built-in tyre `name` ("harty_car"), nullptr when unknown.
using TyreTextLookup = const char* (*)(std::string_view name);

/// Storage for one replay (about 130 KiB, mostly the tir::Document): static on the target.
struct ReplayWorkspace {
  tir::Document doc;
  Model model;
  /// true: replay with `model` as it is (loaded from a model blob, say) instead of loading the
  /// log's tyre; the log's tyre name is then not looked up.
  bool model_given = false;
  Tire tire;
  StepOutput out;
  StepDiagnostics diag;  ///< the contact and slip groups (the log's columns), and the header's
};

struct ReplayResult {
  std::uint32_t rows = 0;        ///< rows stepped
  std::uint32_t mismatches = 0;  ///< rows with any output differing in any bit
  std::uint32_t first_row = 0;   ///< 1-based row of the first mismatch
  std::size_t first_column = 0;  ///< output column (0-based, after the inputs) of the first mismatch
  std::uint64_t first_log_bits = 0, first_run_bits = 0;
  const char* error = nullptr;   ///< malformed log or unloadable tyre (static text), else nullptr
  std::uint32_t error_line = 0;
};

/// Called after each row's step: the row's input text (verbatim) and the run's results.
using RowCallback = void (*)(void* context, std::string_view inputs_text, const StepOutput& out,
                             const StepDiagnostics& diag, const TireState& state);

/// Replays `log`; false (with result.error) on a malformed log or a tyre that does not load.
/// With `compare` false the outputs are not compared (writing a golden for another build).
bool Replay(std::string_view log, TyreTextLookup tyres, ReplayWorkspace& ws, ReplayResult& result,
            bool compare = true, RowCallback callback = nullptr, void* context = nullptr) noexcept;

/// The header of a log: the Tire's configuration and step.
struct LogSetup {
  TireConfig config{};
  Dt dt{};
};

/// Configures ws.tire from the log's header (also returned in `setup`) and parses up to
/// `capacity` rows' inputs (for timing the steps alone); false with `error` on a malformed log.
bool LoadInputs(std::string_view log, TyreTextLookup tyres, ReplayWorkspace& ws,
                WheelInput* inputs, std::size_t capacity, std::size_t& count,
                const char*& error, LogSetup* setup = nullptr) noexcept;

/// The output columns of a step in log order as doubles (integers exactly).
using replay::OutputValues;

/// Loads a property-file text into ws.model (tir parse + LoadModel); false with `error`.
bool LoadTyreText(const char* text, ReplayWorkspace& ws, const char*& error) noexcept;

}  // namespace rtire::target
