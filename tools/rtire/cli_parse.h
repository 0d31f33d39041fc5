// The one way a command parses its arguments with CLI11 (the help and the error text alike).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace rtire::tools {

/// Parses a command's own arguments (argv without the command's name) with `app`. Returns -1
/// to go on; 0 after printing the help (--help); 2 after printing "<command>: <error> (see
/// <command> --help)" to stderr.
int ParseCommandLine(CLI::App& app, const std::string& command, int argc, char** argv);

}  // namespace rtire::tools
