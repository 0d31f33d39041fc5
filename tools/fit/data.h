// Measured tyre data for `rtire fit` (docs/fit.md): samples in rtire's frame and units (ISO-W at
// the contact point, SI), the file and line each came from, and the tyre's prerequisites
// (nominal load, pressure, radius, width) with where each value came from. Tool code: may
// allocate and throw nothing but std::bad_alloc.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace rtire::fit {

/// The measured channels a sample can carry (bit set in Sample::measured).
enum Channel : std::uint16_t {
  kFx = 1u << 0,  ///< F_x, N
  kFy = 1u << 1,  ///< F_y, N
  kMx = 1u << 2,  ///< M_x, N m
  kMy = 1u << 3,  ///< M_y, N m
  kMz = 1u << 4,  ///< M_z, N m
};
/// "Fx", "Fy", ... for one channel bit.
const char* ChannelName(Channel c);
inline constexpr Channel kOutputChannels[] = {kFx, kFy, kMz, kMx, kMy};

/// One operating point and what was measured there. ISO-W (TYDEX-W) signs, SI units.
struct Sample {
  double t_s = 0;        ///< time since the start of the file's run, s
  double Fz_N = 0;       ///< vertical load, N (> 0)
  double kappa = 0;      ///< longitudinal slip -V_sx/|V_x| (-)
  double alpha_rad = 0;  ///< slip angle, rad (alpha > 0 gives F_y < 0)
  double gamma_rad = 0;  ///< inclination, rad
  double vx_mps = 0;     ///< forward speed, m/s (> 0)
  double p_pa = 0;       ///< inflation pressure, Pa (> 0)
  double Fx_N = 0, Fy_N = 0, Mx_Nm = 0, My_Nm = 0, Mz_Nm = 0;  ///< measured wrench (ISO-W)
  std::uint16_t measured = 0;  ///< Channel bits present
  int file = 0;                ///< index into Dataset::files
  int line = 0;                ///< 1-based line of the file
};

/// The measured value of channel c.
double Measured(const Sample& s, Channel c);

/// A prerequisite of the property file: its value (SI) and where it came from ("" = unknown).
struct Prerequisite {
  double value = 0;
  std::string source;
  bool known() const { return !source.empty(); }
};

/// What the data say about the tyre beside the samples (TYDEX **CONSTANTS).
struct Prerequisites {
  Prerequisite FNOMIN;           ///< nominal load, N
  Prerequisite NOMPRES;          ///< nominal pressure, Pa
  Prerequisite UNLOADED_RADIUS;  ///< m
  Prerequisite WIDTH;            ///< m
  Prerequisite ASPECT_RATIO;     ///< -
  Prerequisite RIM_RADIUS;       ///< m
};

struct Dataset {
  std::vector<std::string> files;
  std::vector<Sample> samples;
  Prerequisites prerequisites;
};

/// A rejected input: "FILE:LINE: error: [CHANNEL: ]message".
struct DataError {
  std::string file;
  int line = 0;
  std::string channel;  ///< the channel or constant concerned ("" if none)
  std::string message;
  std::string Format() const;
};

/// Sanity limits for measured values (absurd values are rejected, never fitted).
bool PlausibleSample(const Sample& s, std::string& channel, std::string& why);

}  // namespace rtire::fit
