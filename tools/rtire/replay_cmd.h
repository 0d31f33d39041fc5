// `rtire replay record|check`: record a runtime scenario to an exact log, or check a log
// against a fresh run bit for bit. See docs/runtime.md ("Replay log").
#pragma once

namespace rtire::tools {
/// argv[0] is the first argument after "replay" (record | check | list | --help).
int RunReplay(int argc, char** argv);
}  // namespace rtire::tools
