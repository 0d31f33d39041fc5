// rtire C++ host: the C host's loop (a car's four tyres at 1 kHz, prescribed motion) with the
// C++ API: rtire::Tire over a Model loaded from a property file, each wheel's copy mounted on its
// side (rtire::MountOnSide), the wheel centres at the loaded radius of the file's nominal load
// (Geometry(model).Fz_rated_N; 4000 N for a law without one): the model's vertical law solved for
// that load, as the C host's rtire_tyre_loaded_radius does.
//
// Usage: cpp_host [PROPERTY_FILE | builtin:NAME]   (default builtin:mf61_car)
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <rtire/builtin_tyres.h>
#include <rtire/model.h>
#include <rtire/port/file.h>
#include <rtire/tir.h>
#include <rtire/tire.h>
#include "rtire/law_load.h"

namespace {

constexpr int kWheels = 4;
constexpr std::array<const char*, kWheels> kNames = {"FL", "FR", "RL", "RR"};
constexpr std::array<double, kWheels> kBodyX_m = {1.3, 1.3, -1.4, -1.4};  // body x forward
constexpr std::array<double, kWheels> kBodyY_m = {0.8, -0.8, 0.8, -0.8};  // body y left
constexpr std::array<rtire::mf::Side, kWheels> kSide = {rtire::mf::Side::kLeft, rtire::mf::Side::kRight,
                                                        rtire::mf::Side::kLeft, rtire::mf::Side::kRight};

/// The loaded radius at which the vertical law carries Fz_N at rest (the runtime's vertical load:
/// no spin, camber or rate), by bisection on the penetration; 0 if the law does not reach Fz_N.
double LoadedRadius(const rtire::Model& m, double Fz_N) {
  const double R0 = rtire::Geometry(m).R0_m;
  const rtire::SlipInput rest{};
  auto load = [&](double pen_m) { return static_cast<double>(rtire::VerticalForce(m, pen_m, 0, rest)); };
  if (!(load(R0) >= Fz_N)) return 0;
  double lo = 0, hi = R0;
  while (hi - lo > 1e-12) {
    const double mid = 0.5 * (lo + hi);
    (load(mid) < Fz_N ? lo : hi) = mid;
  }
  return R0 - 0.5 * (lo + hi);
}

/// The property text of a path or builtin:NAME; empty on failure.
std::string ReadTyre(const std::string& spec) {
  constexpr std::string_view kBuiltin = "builtin:";
  if (spec.rfind(kBuiltin, 0) == 0) {
    const rtire::BuiltinTyre* b = rtire::FindBuiltinTyre(std::string_view(spec).substr(kBuiltin.size()));
    return b != nullptr ? b->text : "";
  }
  std::vector<char> buf(std::size_t{1} << 22);
  std::size_t size = 0;
  if (rtire::port::ReadFile(spec.c_str(), buf.data(), buf.size(), size) != rtire::port::FileStatus::kOk) return "";
  return std::string(buf.data(), size);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string spec = argc > 1 ? argv[1] : "builtin:mf61_car";
  const double speed_mps = 20.0, radius_m = 50.0;
  const rtire::Dt dt{1'000'000};  // 1 ms

  // Outside the loop: parse, load, configure.
  const std::string text = ReadTyre(spec);
  auto doc = std::make_unique<rtire::tir::Document>();  // ~130 KB: heap in a host, static on a target
  rtire::Model model;
  rtire::LoadError err;
  const rtire::tir::ParseError pe = doc->Parse(text);
  if (text.empty() || pe.status != rtire::Status::kOk) {
    std::fprintf(stderr, "cpp_host: %s:%d:%d: cannot read or parse: %s\n", spec.c_str(), pe.line, pe.column, pe.message);
    return 2;
  }
  if (rtire::LoadModel(*doc, model, err) != rtire::Status::kOk) {
    std::fprintf(stderr, "cpp_host: %s:%d: %s: %s\n", spec.c_str(), err.line, std::string(err.key).c_str(), err.message);
    return 2;
  }
  std::array<rtire::Tire, kWheels> tyres;
  std::array<rtire::Model, kWheels> mounted;
  for (std::size_t k = 0; k < kWheels; ++k) {
    mounted[k] = model;
    (void)rtire::MountOnSide(mounted[k], kSide[k]);  // a law without sidedness stays as it is
    if (tyres[k].Configure(mounted[k], rtire::TireConfig{}, dt) != rtire::Status::kOk) return 2;
  }
  // At the file's nominal load: the loaded radius (the wheel-centre height) and R_e (free rolling).
  const double rated_N = rtire::Geometry(model).Fz_rated_N;
  rtire::SlipInput probe;
  probe.Fz_N = rated_N > 0 ? rated_N : 4000.0;
  probe.vx_mps = speed_mps;
  const double rolling_radius_m =
      rtire::Evaluate(mounted[0], rtire::MakeSteadyState(probe), rtire::Outputs::kWrench).extras.Re_m;
  const double centre_height_m = LoadedRadius(mounted[0], probe.Fz_N);
  if (!(centre_height_m > 0)) return 2;
  std::printf("rtire C++ API, %s law, dt %.4f s, R_e %.4f m\n", rtire::ModelName(model.kind), dt.s(), rolling_radius_m);
  std::printf("wheel centres at R_l %.4f m, the loaded radius at the nominal load F_z %.1f N\n", centre_height_m,
              probe.Fz_N);
  std::printf("%6s %5s %9s %9s %9s\n", "t_s", "wheel", "Fz_N", "Fx_N", "Fy_N");

  // Inside the loop: one step per tyre per tick, no allocation.
  double x_m = 0, y_m = 0, yaw_rad = 0;
  rtire::StepOutput out;
  for (int i = 0; i < 3000; ++i) {
    const double t_s = i * 1e-3;
    const double yaw_rate_radps = t_s < 1.0 ? 0.0 : speed_mps / radius_m;
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    for (int w = 0; w < kWheels; ++w) {
      const std::size_t k = static_cast<std::size_t>(w);
      rtire::WheelInput in;
      in.carrier.centre_pos_E_m = {x_m + c * kBodyX_m[k] - s * kBodyY_m[k], y_m + s * kBodyX_m[k] + c * kBodyY_m[k],
                                   centre_height_m};
      in.carrier.centre_vel_E_mps = {speed_mps * c - yaw_rate_radps * (s * kBodyX_m[k] + c * kBodyY_m[k]),
                                     speed_mps * s + yaw_rate_radps * (c * kBodyX_m[k] - s * kBodyY_m[k]), 0.0};
      in.carrier.R_EC << c, -s, 0, s, c, 0, 0, 0, 1;
      in.carrier.carrier_angvel_E_radps = {0.0, 0.0, yaw_rate_radps};
      in.omega_radps = (c * in.carrier.centre_vel_E_mps.x() + s * in.carrier.centre_vel_E_mps.y()) / rolling_radius_m;
      if (tyres[k].Step(in, out) != rtire::StepStatus::kAccepted) {
        std::fprintf(stderr, "cpp_host: step rejected at t = %.3f s\n", t_s);
        return 1;
      }
      if (i % 500 == 499) {
        std::printf("%6.3f %5s %9.1f %9.1f %9.1f\n", t_s + 1e-3, kNames[k], out.contact.Fz_N, out.contact.Fx_N,
                    out.contact.Fy_N);
      }
    }
    x_m += speed_mps * c * 1e-3;
    y_m += speed_mps * s * 1e-3;
    yaw_rad += yaw_rate_radps * 1e-3;
  }
  return 0;
}
