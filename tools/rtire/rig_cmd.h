// `rtire rig`: the virtual tyre test rig (the verification matrix, forward and reverse).
#pragma once

namespace rtire::tools {
int RunRig(int argc, char** argv);
}
