// `rtire eval`: steady-state batch evaluation of a force law, in the spirit of MFeval/dteval.
#pragma once

namespace rtire::tools {
int RunEval(int argc, char** argv);
}
