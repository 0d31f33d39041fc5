// `rtire tir export-model FILE -o OUT [--format bin|c] [--name SYMBOL] [--model NAME]`: parses
// and loads a property file on the host and writes its model blob (rtire/model_blob.h), as raw
// bytes or as a C/C++ source holding the bytes, so that a target need not parse the file.
#pragma once

#include <string>

namespace rtire::tools {

/// Runs the subcommand (argv after "export-model"). 0 written, 2 bad use, load or I/O error.
int RunExportModel(int argc, char** argv);

/// True if `s` is a C identifier (letters, digits, '_', not starting with a digit).
bool IsCIdentifier(const std::string& s);

/// The default symbol for an input: "rtire_model_" and the file's stem (builtin:NAME: NAME), with
/// every character that cannot be in a C identifier replaced by '_'.
std::string DefaultBlobSymbol(const std::string& input);

}  // namespace rtire::tools
