// rtire report: a tyre's characteristics (tables and plots) from any property file. docs/report.md.
#pragma once

namespace rtire::tools {
/// argv: the arguments after "report". Exit status 0 written, 2 bad usage, input or output.
int RunReport(int argc, char** argv);
}  // namespace rtire::tools
