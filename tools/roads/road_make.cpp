#include "roads/road_make.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "rtire/rmath.h"

namespace rtire::tools {
namespace {

constexpr double kPi = 3.14159265358979323846;

// splitmix64: a small, exact, portable PRNG (integer arithmetic only).
struct SplitMix64 {
  std::uint64_t state;
  std::uint64_t Next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1): the top 53 bits, exactly.
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
};

double SinDet(double x) { return rmath::Sin(x); }

// The cleat's height at distance s from its start (0 <= s <= length).
double CleatProfile(const RoadMakeSpec& p, double s) {
  const double L = p.obstacle_length_m, h = p.height_m;
  if (s < 0 || s > L) return 0;
  if (p.shape == "trapezoid") {
    const double ramp = L / 4;  // 45 % of the base each side at most: a quarter of the length
    if (s < ramp) return h * s / ramp;
    if (s > L - ramp) return h * (L - s) / ramp;
    return h;
  }
  if (p.shape == "halfround") {
    const double r = L / 2, d = s - r;
    return h * std::sqrt(std::max(0.0, 1 - d * d / (r * r)));
  }
  return h;
}

bool InLateral(const RoadMakeSpec& p, double v) {
  return p.obstacle_width_m <= 0 || std::abs(v) <= p.obstacle_width_m / 2;
}

}  // namespace

double Iso8608Gd0(char c) {
  if (c < 'A' || c > 'H') return 0;
  return 16e-6 * std::ldexp(1.0, 2 * (c - 'A'));
}

Iso8608Sines MakeIso8608Sines(char iso_class, std::uint64_t seed) {
  Iso8608Sines s;
  const double gd0 = Iso8608Gd0(iso_class), n0 = 0.1;
  const double n_lo = 1.0 / 20, n_hi = 1.0 / 0.3;
  const int count = 400;
  const double dn = (n_hi - n_lo) / count;
  SplitMix64 rng{seed};
  for (int i = 0; i < count; ++i) {
    const double n = n_lo + (i + 0.5) * dn;
    const double ratio = n0 / n;
    s.n_cpm.push_back(n);
    s.amplitude_m.push_back(std::sqrt(2 * gd0 * ratio * ratio * dn));
    s.phase_rad.push_back(2 * kPi * rng.Uniform());
  }
  return s;
}

bool MakeRoad(const RoadMakeSpec& p, crg::CrgData& d, std::string& error) {
  const bool ok_grid = p.length_m > 0 && p.width_m > 0 && p.du_m > 0 && p.dv_m > 0 &&
                       p.length_m / p.du_m <= 2e6 && p.width_m / p.dv_m <= 1000;
  if (!ok_grid) {
    error = "length, width, du, dv must be > 0 (at most 2e6 rows, 1000 long sections)";
    return false;
  }
  const double nu_f = std::round(p.length_m / p.du_m), nv_f = std::round(p.width_m / p.dv_m);
  if (std::abs(nu_f * p.du_m - p.length_m) > 1e-9 * p.length_m || std::abs(nv_f * p.dv_m - p.width_m) > 1e-9 * p.width_m) {
    error = "length / du and width / dv must be whole numbers";
    return false;
  }
  const char* kinds[] = {"cleat", "step", "pothole", "kerb", "ramp", "sine", "plank", "iso8608", "pave"};
  bool known = false;
  for (const char* k : kinds) known = known || p.kind == k;
  if (!known) {
    error = "unknown road kind '" + p.kind + "'";
    return false;
  }
  if (p.kind == "cleat" && p.shape != "rect" && p.shape != "trapezoid" && p.shape != "halfround") {
    error = "cleat shape must be rect, trapezoid or halfround";
    return false;
  }
  if (p.kind == "iso8608" && Iso8608Gd0(p.iso_class) == 0) {
    error = "ISO 8608 class must be A .. H";
    return false;
  }
  if (!(p.height_m >= 0) || !(p.obstacle_length_m > 0) || !(p.wavelength_m > 0) || !std::isfinite(p.amplitude_m)) {
    error = "height >= 0, obstacle length > 0, wavelength > 0";
    return false;
  }
  d = crg::CrgData{};
  d.format = crg::DataFormat::kKDBI;
  d.comments.push_back("rtire road make " + p.kind);
  d.u_start = {0, true};
  d.u_end = {p.length_m, true};
  d.u_inc = {p.du_m, true};
  d.x_start = {0, true};
  d.y_start = {0, true};
  d.phi_start = {0, true};
  d.v_right = {-p.width_m / 2, true};
  d.v_left = {p.width_m / 2, true};
  d.v_inc = {p.dv_m, true};
  d.n_u = static_cast<std::int32_t>(nu_f) + 1;
  d.n_v = static_cast<std::int32_t>(nv_f) + 1;
  for (int j = 0; j < d.n_v; ++j) d.v_m.push_back(-p.width_m / 2 + j * p.dv_m);
  d.z_m.assign(static_cast<std::size_t>(d.n_u) * static_cast<std::size_t>(d.n_v), 0.0);
  Iso8608Sines left, right;
  if (p.kind == "iso8608") {
    left = MakeIso8608Sines(p.iso_class, p.seed);
    right = p.correlated ? left : MakeIso8608Sines(p.iso_class, p.seed ^ 0x5bd1e995ull);
  }
  // Pave: 0.16 m stones on a 0.17 m pitch, each its own height (+-6 mm), 1 cm joints 8 mm deep.
  const double pitch = 0.17, joint = 0.01;
  for (int i = 0; i < d.n_u; ++i) {
    const double x = i * p.du_m;
    for (int j = 0; j < d.n_v; ++j) {
      const double v = d.v_m[static_cast<std::size_t>(j)];
      double z = 0;
      const double s = x - p.position_m;
      if (p.kind == "cleat") z = InLateral(p, v) ? CleatProfile(p, s) : 0;
      else if (p.kind == "step") z = s >= 0 ? p.height_m : 0;
      else if (p.kind == "kerb") z = s <= 0 ? 0 : (s >= p.obstacle_length_m ? p.height_m : p.height_m * s / p.obstacle_length_m);
      else if (p.kind == "ramp") z = s <= 0 ? 0 : (s >= p.obstacle_length_m ? p.height_m : p.height_m * s / p.obstacle_length_m);
      else if (p.kind == "pothole") z = (s >= 0 && s <= p.obstacle_length_m && InLateral(p, v)) ? -p.height_m : 0;
      else if (p.kind == "sine") z = s >= 0 ? p.amplitude_m * SinDet(2 * kPi * s / p.wavelength_m) : 0;
      else if (p.kind == "iso8608") {
        const Iso8608Sines& t = v < 0 ? right : left;
        for (std::size_t k = 0; k < t.n_cpm.size(); ++k)
          z += t.amplitude_m[k] * SinDet(2 * kPi * t.n_cpm[k] * x + t.phase_rad[k]);
      } else if (p.kind == "pave") {
        const double cx = std::floor(x / pitch), cy = std::floor((v + 10 * pitch) / pitch);
        const double fx = x - cx * pitch, fy = (v + 10 * pitch) - cy * pitch;
        if (fx < joint || fy < joint) z = -0.008;
        else {
          SplitMix64 cell{p.seed * 0x100000001b3ull ^ (static_cast<std::uint64_t>(cx) * 73856093ull) ^
                          (static_cast<std::uint64_t>(cy) * 19349663ull)};
          z = (cell.Uniform() - 0.5) * 0.012;
        }
      }
      d.z_m[static_cast<std::size_t>(i) * static_cast<std::size_t>(d.n_v) + static_cast<std::size_t>(j)] = z;
    }
  }
  return true;
}

const char* BuiltinRoadNames() { return "cleat_10x50, step_20, pothole_50, kerb_100, iso8608_C, pave"; }

bool BuiltinRoad(const std::string& name, crg::CrgData& out) {
  RoadMakeSpec p;
  p.width_m = 3;
  p.dv_m = 0.1;
  if (name == "cleat_10x50") {
    p.kind = "cleat";
    p.length_m = 10;
    p.du_m = 0.005;
    p.height_m = 0.01;
    p.obstacle_length_m = 0.05;
  } else if (name == "step_20") {
    p.kind = "step";
    p.length_m = 10;
    p.du_m = 0.005;
    p.height_m = 0.02;
  } else if (name == "pothole_50") {
    p.kind = "pothole";
    p.length_m = 10;
    p.du_m = 0.01;
    p.height_m = 0.05;
    p.obstacle_length_m = 0.5;
    p.obstacle_width_m = 1;
  } else if (name == "kerb_100") {
    p.kind = "kerb";
    p.length_m = 10;
    p.du_m = 0.01;
    p.height_m = 0.1;
    p.obstacle_length_m = 0.02;
  } else if (name == "iso8608_C") {
    p.kind = "iso8608";
    p.length_m = 200;
    p.du_m = 0.05;
    p.width_m = 3;
    p.dv_m = 0.5;
    p.iso_class = 'C';
    p.seed = 8608;
    p.correlated = false;
  } else if (name == "pave") {
    p.kind = "pave";
    p.length_m = 20;
    p.du_m = 0.01;
    p.dv_m = 0.01;
    p.seed = 1;
  } else {
    return false;
  }
  std::string unused;
  return MakeRoad(p, out, unused);
}

bool LoadRoadSource(const std::string& source, crg::CrgData& out, std::string& error) {
  if (source.rfind("builtin:", 0) == 0) {
    if (BuiltinRoad(source.substr(8), out)) return true;
    error = "unknown built-in road '" + source.substr(8) + "' (built in: " + BuiltinRoadNames() + ")";
    return false;
  }
  crg::CrgError err;
  if (crg::ReadCrgFile(source, out, err)) return true;
  error = source + ": " + err.Format();
  return false;
}

}  // namespace rtire::tools
