// Generated roads: obstacles, profiles and ISO 8608 random roads as OpenCRG data (straight
// reference line along +x from the origin), and the built-in roads `builtin:NAME`. Deterministic:
// the random road uses its own PRNG (splitmix64) and rmath's sine, so the same arguments give the
// same bits on every platform.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rtire/crg_file.h"

namespace rtire::tools {

struct RoadMakeSpec {
  std::string kind = "plank";   ///< cleat step pothole kerb ramp sine plank iso8608 pave
  std::string shape = "rect";   ///< cleat: rect | trapezoid | halfround
  double length_m = 20;         ///< road length along x, m
  double width_m = 3;           ///< road width (v from -width/2 to +width/2), m
  double du_m = 0.01;           ///< row spacing, m
  double dv_m = 0.1;            ///< long-section spacing, m
  double position_m = 5;        ///< obstacle start along x, m
  double height_m = 0.01;       ///< cleat / step / kerb / ramp height; pothole depth (> 0), m
  double obstacle_length_m = 0.05;  ///< cleat / pothole / ramp / kerb bevel length along x, m
  double obstacle_width_m = 0;  ///< cleat / pothole lateral extent about v = 0, m (0: the whole width)
  double amplitude_m = 0.01;    ///< sine amplitude, m
  double wavelength_m = 1;      ///< sine wavelength, m
  char iso_class = 'C';         ///< ISO 8608 class A..H
  std::uint64_t seed = 1;       ///< ISO 8608 / pave PRNG seed
  bool correlated = true;       ///< ISO 8608: one profile for every v (else left and right independent)
};

/// The ISO 8608 class mean G_d(n0) at n0 = 0.1 cycles/m, m^3 (A 16e-6 ... H 262144e-6); 0 if unknown.
double Iso8608Gd0(char iso_class);

/// The ISO 8608 road's sines: wavelengths 0.3 .. 20 m, n_i evenly spaced in n, amplitude
/// sqrt(2 G_d(n_i) dn), phases from the seed. Exposed for the PSD test.
struct Iso8608Sines {
  std::vector<double> n_cpm, amplitude_m, phase_rad;
};
Iso8608Sines MakeIso8608Sines(char iso_class, std::uint64_t seed);

/// Build the road. false with a message for bad arguments.
bool MakeRoad(const RoadMakeSpec& spec, crg::CrgData& out, std::string& error);

/// builtin:NAME (cleat_10x50 step_20 pothole_50 kerb_100 iso8608_C pave); false if unknown.
bool BuiltinRoad(const std::string& name, crg::CrgData& out);
/// The names, comma-separated.
const char* BuiltinRoadNames();

/// FILE.crg or builtin:NAME.
bool LoadRoadSource(const std::string& source, crg::CrgData& out, std::string& error);

}  // namespace rtire::tools
