// rtire drive: a vehicle on rtire's tyres through the manoeuvres of docs/vehicle.md.
#pragma once

namespace rtire::tools {

/// Runs `rtire drive` with argv after the command name. Exit status: 0 every check passed,
/// 1 a check failed (or a replay check differed), 2 bad usage or input.
int RunDrive(int argc, char** argv);

}  // namespace rtire::tools
