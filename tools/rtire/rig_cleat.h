// `rtire rig --scenario cleat`: the cleat test, point and envelope contact side by side.
#pragma once

namespace rtire::tools {
/// argv as RunRig gets it (after "rig"). Exit 0 every check passed, 1 a check failed, 2 bad usage.
int RunRigCleat(int argc, char** argv);
}
