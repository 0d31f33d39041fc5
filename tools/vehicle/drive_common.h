// What the parts of `rtire drive` share: the constants, the manoeuvres' default settings and the
// text formatting of titles, checks and notes.
#pragma once

#include <string>

namespace rtire::vehicle {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kG = 9.80665;  ///< standard gravity, m/s^2

/// A manoeuvre's defaults: what DriveOptions left < 0 becomes.
struct Defaults {
  double speed_mps, steer_rad, step_time_s, duration_s;
};
/// `v`, or `fallback` when v < 0 (an option left unset).
inline double Or(double v, double fallback) { return v < 0 ? fallback : v; }

/// printf into a string; the format attribute makes the compiler check every call's arguments.
__attribute__((format(printf, 1, 2))) std::string Fmt(const char* f, ...);

}  // namespace rtire::vehicle
