// Loading a tyre for the tools: a property file path or "builtin:NAME", parsed and loaded into
// a Model, with one-line error messages naming file, line, column and key.
#pragma once

#include <memory>
#include <string>

#include "rtire/model.h"
#include "rtire/tir.h"

namespace rtire::tools {

struct LoadedTyre {
  std::string name;                    ///< as given (path or builtin:NAME)
  std::string text;                    ///< file contents (the Document views into it)
  std::unique_ptr<tir::Document> doc;  ///< ~130 KB: on the heap in the tool
  Model model{};
};

/// Loads `spec` (path, or builtin:NAME); on failure returns false and sets `error` to a
/// one-line "FILE:LINE:COL: error: ..." message.
bool LoadTyre(const std::string& spec, ModelKind kind, LoadedTyre& out, std::string& error);

/// What `rtire eval` and `rtire rig` do with --tir/--model: resolve the model name ("" = detect
/// from the file), load the tyre, print errors (prefixed by `command`) or the file's warnings to
/// stderr. False on any error (the caller exits with status 2).
bool LoadCommandTyre(const char* command, const std::string& spec, const std::string& model_name,
                     LoadedTyre& out);

/// Warning lines ("FILE:LINE: warning: KEY: message") of a loaded document.
std::string FormatWarnings(const LoadedTyre& t);

/// "builtin:harty_tg2, builtin:harty_car, ..." for help texts.
std::string BuiltinList();

}  // namespace rtire::tools
