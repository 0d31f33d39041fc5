#include "fit/data.h"

#include <cmath>

namespace rtire::fit {

const char* ChannelName(Channel c) {
  switch (c) {
    case kFx: return "Fx";
    case kFy: return "Fy";
    case kMx: return "Mx";
    case kMy: return "My";
    case kMz: return "Mz";
  }
  return "?";
}

double Measured(const Sample& s, Channel c) {
  switch (c) {
    case kFx: return s.Fx_N;
    case kFy: return s.Fy_N;
    case kMx: return s.Mx_Nm;
    case kMy: return s.My_Nm;
    case kMz: return s.Mz_Nm;
  }
  return 0;
}

std::string DataError::Format() const {
  std::string o = file;
  if (line > 0) o += ":" + std::to_string(line);
  o += ": error: ";
  if (!channel.empty()) o += channel + ": ";
  return o + message;
}

bool PlausibleSample(const Sample& s, std::string& channel, std::string& why) {
  struct Limit {
    const char* channel;
    double value, lo, hi;
    const char* what;
  };
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const Limit limits[] = {
      {"FZW", s.Fz_N, 0.0, 1e5, "vertical load outside 0..100 kN (a negative load: SAE signs? see --csv sae)"},
      {"LONGSLIP", s.kappa, -2.0, 2.0, "longitudinal slip outside -2..2 (a percentage read as a fraction?)"},
      {"SLIPANGL", s.alpha_rad, -90 * kDeg, 90 * kDeg, "slip angle outside +-90 deg"},
      {"INCLANGL", s.gamma_rad, -45 * kDeg, 45 * kDeg, "inclination outside +-45 deg"},
      {"LONGVEL", s.vx_mps, 0.1, 150.0, "speed outside 0.1..150 m/s (the fit takes forward running only)"},
      {"INFLPRES", s.p_pa, 0.0, 2e6, "pressure outside 0..2 MPa"},
      {"FX", s.Fx_N, -1e5, 1e5, "force beyond 100 kN"},
      {"FYW", s.Fy_N, -1e5, 1e5, "force beyond 100 kN"},
      {"MXW", s.Mx_Nm, -1e4, 1e4, "moment beyond 10 kN m"},
      {"MYW", s.My_Nm, -1e4, 1e4, "moment beyond 10 kN m"},
      {"MZW", s.Mz_Nm, -1e4, 1e4, "moment beyond 10 kN m"},
  };
  for (const Limit& l : limits)
    if (!std::isfinite(l.value) || l.value < l.lo || l.value > l.hi) {
      channel = l.channel;
      why = std::isfinite(l.value) ? l.what : "not a finite number";
      return false;
    }
  return true;
}

}  // namespace rtire::fit
