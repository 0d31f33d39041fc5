// rtire fit: tyre property files from measured data (TYDEX 1.3, TTC-style or rtire CSV), staged
// least-squares fits with Ceres. docs/fit.md. Built where Ceres is found (tools/CMakeLists.txt).
#pragma once

namespace rtire::tools {
/// argv: the arguments after "fit". Exit status 0 written, 1 no convergence, 2 bad use or data.
int RunFit(int argc, char** argv);
}  // namespace rtire::tools
