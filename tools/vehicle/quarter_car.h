// rtire vehicle host: the quarter car (docs/vehicle.md §quarter car; seed 004 §3).
//
// Body (sprung mass m_s) and upright (unsprung m_u) on a vertical line; between them a spring k
// and a damper c; under the upright the tyre's vertical law from the rtire runtime
// (Tire::StepSlip with the penetration), over a road height z_r(t). Displacements z_s, z_u are
// from the static equilibrium, > 0 up:
//   m_s z_s'' = k (z_u - z_s) + c (z_u' - z_s')
//   m_u z_u'' = -k (z_u - z_s) - c (z_u' - z_s') + F_z - F_z,static
// F_z = the runtime's vertical load at the penetration rho_0 + z_r - z_u and its rate z_r' - z_u'
// (rho_0: the static penetration under (m_s + m_u) g, solved at Configure). Semi-implicit Euler;
// Step() does not allocate. The tyre is mounted as a left corner's (kSide; corner_tyres.h): the
// vertical law has no side, so a right mounting gives the same run.
#pragma once

#include <complex>
#include <cstdint>
#include <type_traits>

#include "rtire/model.h"
#include "rtire/tire.h"
#include "vehicle/vehicle.h"
#include "vehicle/vehicle_output.h"

namespace rtire::vehicle {

struct QuarterCarState {
  std::int64_t tick = 0;
  double zs_m = 0, vs_mps = 0;  ///< body displacement from static and velocity, m, m/s (> 0 up)
  double zu_m = 0, vu_mps = 0;  ///< upright displacement from static and velocity
  TireState tyre{};
};
static_assert(std::is_trivially_copyable_v<QuarterCarState>, "replay copies the state");

class QuarterCar {
 public:
  /// The side the quarter car mounts its tyre on (the front-left corner's).
  static constexpr mf::Side kSide = mf::Side::kLeft;
  /// Needs p.has_suspension; kInvalidArgument otherwise or when no static penetration exists.
  Status Configure(const VehicleParams& p, const Model& tyre, Dt dt, double gravity_mps2 = 9.80665) noexcept;
  void Reset() noexcept;
  /// One step with the road height under the tyre and its rate. RT-safe, no allocation.
  const VehicleOutput& Step(double road_z_m, double road_vz_mps) noexcept;

  const QuarterCarState& state() const noexcept { return s_; }
  const VehicleOutput& output() const noexcept { return out_; }
  double time_s() const noexcept { return static_cast<double>(s_.tick) * dt_s_; }
  double static_load_N() const noexcept { return Fz_static_N_; }
  /// The tyre's vertical stiffness dF_z/drho at the static penetration (central difference) and
  /// its damping dF_z/drho' (the model's), for the analytic transfer functions.
  double tyre_stiffness_Npm() const noexcept { return kt_Npm_; }
  double tyre_damping_Nspm() const noexcept { return ct_Nspm_; }

 private:
  VehicleParams p_{};
  double dt_s_ = 0;
  double Fz_static_N_ = 0, pen0_m_ = 0, kt_Npm_ = 0, ct_Nspm_ = 0;
  Tire tyre_{};
  QuarterCarState s_{};
  VehicleOutput out_{};
};

/// Analytic 2-DoF transfer functions from the road height to the body and upright
/// displacement at angular frequency omega (rad/s).
struct QuarterCarResponse {
  std::complex<double> body, upright;
};
QuarterCarResponse QuarterCarTransfer(double ms, double mu, double k, double c, double kt, double ct, double omega);

}  // namespace rtire::vehicle
