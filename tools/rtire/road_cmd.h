// `rtire road check|eval|envelope|make`: OpenCRG roads and generated roads, their evaluation and
// the enveloping contact's effective road (docs/roads.md).
#pragma once

namespace rtire::tools {
int RunRoad(int argc, char** argv);
}
