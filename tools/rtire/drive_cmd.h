// rtire drive: a vehicle on rtire's tyres through the manoeuvres of docs/vehicle.md.
#pragma once

#include <string>

#include "vehicle/drive.h"

namespace rtire::tools {

/// The tyres of a vehicle as one line: "FILE" when every corner has the same spec, else
/// "fl A, fr B, rl C, rr D" (the plot and summary of `rtire drive` and rtire.drive).
std::string CornerTyreNames(const std::string (&tyre)[vehicle::kWheels]);

/// Writes OUT_DIR/MANOEUVRE.csv (every step; ride: the Bode table), MANOEUVRE.svg and summary.md
/// of a run, as `rtire drive` does (the Python module's rtire.drive(out=...) too). `vehicle_spec`
/// and `tyres` (the tyre specs as one line) name them in the plot and the summary. False with a
/// one-line `error`.
bool WriteDriveFiles(const vehicle::DriveResult& r, const std::string& vehicle_spec, const vehicle::DriveOptions& o,
                     const std::string& tyres, const std::string& out_dir, std::string& error);

/// Runs `rtire drive` with argv after the command name. Exit status: 0 every check passed,
/// 1 a check failed (or a replay check differed), 2 bad usage or input.
int RunDrive(int argc, char** argv);

}  // namespace rtire::tools
