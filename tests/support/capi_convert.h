// C++ runtime inputs and configuration as their C ABI structs (rtire/rtire.h), field by field:
// what a C host would write. Shared by tests/capi (C against C++, bit for bit) and
// bench/count_driver (the C step's instruction count on the benchmark's inputs). Written
// per field, not as a byte copy, so that the comparison does not lean on the layouts being the same.
#pragma once

#include "rtire/rtire.h"
#include "rtire/tire.h"

namespace rtire::test_support {

inline rtire_config ToC(const TireConfig& t) {
  rtire_config c = rtire_config_default();
  c.shape = t.shape == ContactShape::kDisc ? RTIRE_SHAPE_DISC : RTIRE_SHAPE_TOROIDAL;
  c.transient = t.transient;
  c.continuous_touchdown = t.continuous_touchdown;
  c.linearise_spin = (t.diagnostics & kDiagSpinLinearisation) != 0;
  c.law_extras = (t.diagnostics & kDiagLawExtras) != 0;
  c.crown_radius_m = t.crown_radius_m;
  c.v_low_mps = t.v_low_mps;
  c.lowspeed_zeta = t.lowspeed_zeta;
  c.lowspeed_damping_Nspm = t.lowspeed_damping_Nspm;
  c.v_eps_mps = t.v_eps_mps;
  c.gravity_mps2 = t.gravity_mps2;
  c.road_height_m = t.road.height_m;
  c.road_grade_rad = t.road.grade_rad;
  c.road_heading_rad = t.road.heading_rad;
  c.road_mu_scale = t.road.mu_scale;
  c.ring = t.ring == RingMode::kOff ? RTIRE_RING_OFF : t.ring == RingMode::kOn ? RTIRE_RING_ON : RTIRE_RING_AS_MODEL;
  // A C++ tyre always has a structure for a law whose file has none (TireConfig::ring_structure).
  c.ring_structure_given = true;
  const RingStructure& r = t.ring_structure;
  c.ring_structure = rtire_ring_structure{r.belt_mass_kg,   r.belt_Ixx_kgm2,      r.belt_Iyy_kgm2,     r.freq_long_Hz,
                                          r.freq_lat_Hz,    r.freq_yaw_Hz,        r.freq_windup_Hz,    r.damp_long,
                                          r.damp_lat,       r.damp_yaw,           r.damp_windup,       r.damp_residual_s,
                                          r.damp_vlow_s,    r.long_stiffness_Npm, r.lat_stiffness_Npm, r.yaw_stiffness_Nmprad};
  return c;
}

inline rtire_wheel_input ToC(const WheelInput& w) {
  rtire_wheel_input c{};
  for (int i = 0; i < 3; ++i) {
    c.centre_pos_E_m[i] = w.carrier.centre_pos_E_m[i];
    c.centre_vel_E_mps[i] = w.carrier.centre_vel_E_mps[i];
    c.carrier_angvel_E_radps[i] = w.carrier.carrier_angvel_E_radps[i];
    c.road_point_E_m[i] = w.road.point_E_m[i];
    c.road_normal_E[i] = w.road.normal_E[i];
    c.road_velocity_E_mps[i] = w.road.velocity_E_mps[i];
    for (int j = 0; j < 3; ++j) c.R_EC[3 * i + j] = w.carrier.R_EC(i, j);  // row-major
  }
  c.omega_radps = w.omega_radps;
  c.p_pa = w.p_pa;
  c.road_given = w.road_given;
  c.road_mu_scale = w.road.mu_scale;
  return c;
}

inline rtire_slip_level_input ToC(const SlipLevelInput& s) {
  rtire_slip_level_input c{};
  c.use_penetration = s.use_penetration;
  c.Fz_N = s.Fz_N;
  c.pen_m = s.pen_m;
  c.pen_rate_mps = s.pen_rate_mps;
  c.kappa = s.kappa;
  c.alpha_rad = s.alpha_rad;
  c.gamma_rad = s.gamma_rad;
  c.phit_1pm = s.phit_1pm;
  c.vx_mps = s.vx_mps;
  c.omega_radps = s.omega_radps;
  c.p_pa = s.p_pa;
  c.mu_road = s.mu_road;
  c.slip_velocity_given = s.slip_velocity_given;
  c.vsx_mps = s.vsx_mps;
  c.vsy_mps = s.vsy_mps;
  return c;
}

}  // namespace rtire::test_support
