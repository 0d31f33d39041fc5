/* rtire C ABI: the one table of the fields the shim copies between rtire/rtire.h's structs and
 * the C++ runtime's. Plain C99 preprocessor rows, read by two sides:
 *   port/capi/rtire_c.cpp  the copy functions, one per struct (CopyStepOutput, ...), expand the
 *                          rows into one assignment per field;
 *   tests/capi/capi_host.c the layout test (C99) expands the same rows into offsetof/sizeof and
 *                          checks that they cover every byte of each struct but its padding, so a
 *                          field added to rtire.h but not here fails a test.
 * Each table is a macro of two row macros, in rtire.h's field order:
 *   F(c_struct, c_field, cpp_field)  c_field of the C struct is cpp_field of the C++ struct
 *                                    (the copy's overloads convert arrays, matrices, health);
 *   Z(c_struct, c_field)             a field with no C++ counterpart: written 0, never read.
 * The C++ counterparts: rtire_slip_limits rtire::InputLimits, rtire_wheel_limits
 * rtire::WheelInputLimits, rtire_cams rtire::roads::CamGeometry, rtire_ring_structure
 * rtire::RingStructure, rtire_wheel_input rtire::WheelInput, rtire_slip_level_input
 * rtire::SlipLevelInput, rtire_slip_input rtire::SlipInput, rtire_extras rtire::ModelExtras,
 * rtire_force_output rtire::ForceOutput, rtire_output rtire::StepOutput. When a C++ struct
 * changes, its rows change here, rtire.h (and so the ABI) only when a C field does: a C field
 * whose C++ field is gone becomes a Z row (0), or its copy function fills it from where the
 * value now lives.
 * Not installed: a build and test detail of the shim. */
#ifndef RTIRE_PORT_CAPI_ABI_FIELDS_H
#define RTIRE_PORT_CAPI_ABI_FIELDS_H

#define RTIRE_ABI_SLIP_LIMITS(F, Z)                      \
  F(rtire_slip_limits, Fz_max_N, Fz_max_N)               \
  F(rtire_slip_limits, kappa_max, kappa_max)             \
  F(rtire_slip_limits, alpha_max_rad, alpha_max_rad)     \
  F(rtire_slip_limits, gamma_max_rad, gamma_max_rad)     \
  F(rtire_slip_limits, phit_max_1pm, phit_max_1pm)       \
  F(rtire_slip_limits, vx_max_mps, vx_max_mps)           \
  F(rtire_slip_limits, omega_max_radps, omega_max_radps) \
  F(rtire_slip_limits, p_max_pa, p_max_pa)               \
  F(rtire_slip_limits, mu_road_max, mu_road_max)         \
  F(rtire_slip_limits, pen_rate_max_mps, pen_rate_max_mps)

#define RTIRE_ABI_WHEEL_LIMITS(F, Z)                       \
  F(rtire_wheel_limits, pos_max_m, pos_max_m)               \
  F(rtire_wheel_limits, vel_max_mps, vel_max_mps)           \
  F(rtire_wheel_limits, angvel_max_radps, angvel_max_radps) \
  F(rtire_wheel_limits, omega_max_radps, omega_max_radps)   \
  F(rtire_wheel_limits, spin_axis_tol, spin_axis_tol)       \
  F(rtire_wheel_limits, p_max_pa, p_max_pa)                 \
  F(rtire_wheel_limits, mu_max, mu_max)

/* rtire_cams <-> rtire::roads::CamGeometry (rtire_config.cams <-> TireContact::cams). */
#define RTIRE_ABI_CAMS(F, Z)                          \
  F(rtire_cams, half_length_m, half_length_m)         \
  F(rtire_cams, half_height_m, half_height_m)         \
  F(rtire_cams, exponent, exponent)                   \
  F(rtire_cams, spacing_m, spacing_m)                 \
  F(rtire_cams, width_m, width_m)                     \
  F(rtire_cams, max_step_m, max_step_m)               \
  F(rtire_cams, rows, rows)                           \
  F(rtire_cams, samples, samples)

/* rtire_ring_structure <-> rtire::RingStructure (rtire_config.ring_structure <-> TireConfig::ring_structure). */
#define RTIRE_ABI_RING_STRUCTURE(F, Z)                                          \
  F(rtire_ring_structure, belt_mass_kg, belt_mass_kg)                           \
  F(rtire_ring_structure, belt_Ixx_kgm2, belt_Ixx_kgm2)                         \
  F(rtire_ring_structure, belt_Iyy_kgm2, belt_Iyy_kgm2)                         \
  F(rtire_ring_structure, freq_long_Hz, freq_long_Hz)                           \
  F(rtire_ring_structure, freq_lat_Hz, freq_lat_Hz)                             \
  F(rtire_ring_structure, freq_yaw_Hz, freq_yaw_Hz)                             \
  F(rtire_ring_structure, freq_windup_Hz, freq_windup_Hz)                       \
  F(rtire_ring_structure, damp_long, damp_long)                                 \
  F(rtire_ring_structure, damp_lat, damp_lat)                                   \
  F(rtire_ring_structure, damp_yaw, damp_yaw)                                   \
  F(rtire_ring_structure, damp_windup, damp_windup)                             \
  F(rtire_ring_structure, damp_residual_s, damp_residual_s)                     \
  F(rtire_ring_structure, damp_vlow_s, damp_vlow_s)                             \
  F(rtire_ring_structure, long_stiffness_Npm, long_stiffness_Npm)               \
  F(rtire_ring_structure, lat_stiffness_Npm, lat_stiffness_Npm)                 \
  F(rtire_ring_structure, yaw_stiffness_Nmprad, yaw_stiffness_Nmprad)

#define RTIRE_ABI_WHEEL_INPUT(F, Z)                                                 \
  F(rtire_wheel_input, centre_pos_E_m, carrier.centre_pos_E_m)                     \
  F(rtire_wheel_input, centre_vel_E_mps, carrier.centre_vel_E_mps)                 \
  F(rtire_wheel_input, R_EC, carrier.R_EC)                                         \
  F(rtire_wheel_input, carrier_angvel_E_radps, carrier.carrier_angvel_E_radps)     \
  F(rtire_wheel_input, omega_radps, omega_radps)                                   \
  F(rtire_wheel_input, p_pa, p_pa)                                                 \
  F(rtire_wheel_input, road_given, road_given)                                     \
  F(rtire_wheel_input, road_point_E_m, road.point_E_m)                             \
  F(rtire_wheel_input, road_normal_E, road.normal_E)                               \
  F(rtire_wheel_input, road_velocity_E_mps, road.velocity_E_mps)                   \
  F(rtire_wheel_input, road_mu_scale, road.mu_scale)

#define RTIRE_ABI_SLIP_LEVEL_INPUT(F, Z)                                \
  F(rtire_slip_level_input, use_penetration, use_penetration)           \
  F(rtire_slip_level_input, Fz_N, Fz_N)                                 \
  F(rtire_slip_level_input, pen_m, pen_m)                               \
  F(rtire_slip_level_input, pen_rate_mps, pen_rate_mps)                 \
  F(rtire_slip_level_input, kappa, kappa)                               \
  F(rtire_slip_level_input, alpha_rad, alpha_rad)                       \
  F(rtire_slip_level_input, gamma_rad, gamma_rad)                       \
  F(rtire_slip_level_input, phit_1pm, phit_1pm)                         \
  F(rtire_slip_level_input, vx_mps, vx_mps)                             \
  F(rtire_slip_level_input, omega_radps, omega_radps)                   \
  F(rtire_slip_level_input, p_pa, p_pa)                                 \
  F(rtire_slip_level_input, mu_road, mu_road)                           \
  F(rtire_slip_level_input, slip_velocity_given, slip_velocity_given)   \
  F(rtire_slip_level_input, vsx_mps, vsx_mps)                           \
  F(rtire_slip_level_input, vsy_mps, vsy_mps)

/* rtire::SlipInput's transient slips (kappa_t, alpha_t_rad) have no C field: rtire_evaluate
 * is steady state (rtire::MakeSteadyState). */
#define RTIRE_ABI_SLIP_INPUT(F, Z)                      \
  F(rtire_slip_input, Fz_N, Fz_N)                       \
  F(rtire_slip_input, kappa, kappa)                     \
  F(rtire_slip_input, alpha_rad, alpha_rad)             \
  F(rtire_slip_input, gamma_rad, gamma_rad)             \
  F(rtire_slip_input, phit_1pm, phit_1pm)               \
  F(rtire_slip_input, vx_mps, vx_mps)                   \
  F(rtire_slip_input, omega_radps, omega_radps)         \
  F(rtire_slip_input, p_pa, p_pa)                       \
  F(rtire_slip_input, mu_road, mu_road)                 \
  F(rtire_slip_input, pen_rate_mps, pen_rate_mps)       \
  F(rtire_slip_input, omega_given, omega_given)

#define RTIRE_ABI_EXTRAS(F, Z)                          \
  F(rtire_extras, Re_m, Re_m)                           \
  F(rtire_extras, Rl_m, Rl_m)                           \
  F(rtire_extras, rho_m, rho_m)                         \
  F(rtire_extras, contact_length_m, contact_length_m)   \
  F(rtire_extras, contact_width_m, contact_width_m)     \
  F(rtire_extras, trail_m, trail_m)                     \
  F(rtire_extras, Mzr_Nm, Mzr_Nm)                       \
  F(rtire_extras, mu_x, mu_x)                           \
  F(rtire_extras, mu_y, mu_y)                           \
  F(rtire_extras, Cx_Npm, Cx_Npm)                       \
  F(rtire_extras, Cy_Npm, Cy_Npm)                       \
  F(rtire_extras, Cz_Npm, Cz_Npm)                       \
  F(rtire_extras, Kxk_N, Kxk_N)                         \
  F(rtire_extras, Kya_Nprad, Kya_Nprad)                 \
  F(rtire_extras, sigma_x_m, sigma_x_m)                 \
  F(rtire_extras, sigma_y_m, sigma_y_m)                 \
  F(rtire_extras, kappa_sat, kappa_sat)                 \
  F(rtire_extras, alpha_sat_rad, alpha_sat_rad)

#define RTIRE_ABI_FORCE_OUTPUT(F, Z)       \
  F(rtire_force_output, Fx_N, Fx_N)        \
  F(rtire_force_output, Fy_N, Fy_N)        \
  F(rtire_force_output, Fz_N, Fz_N)        \
  F(rtire_force_output, Mx_Nm, Mx_Nm)      \
  F(rtire_force_output, My_Nm, My_Nm)      \
  F(rtire_force_output, Mz_Nm, Mz_Nm)      \
  F(rtire_force_output, extras, extras)    \
  F(rtire_force_output, health, health)    \
  Z(rtire_force_output, reserved)

/* rtire_output from the step's result (the shim's StepResult): `out` is the C++ StepOutput (what
   a host integrates), `diag` its StepDiagnostics (the groups a C tyre always asks for), `contact`
   the contact wrench with the law's extras and the step's health. */
#define RTIRE_ABI_OUTPUT(F, Z)\
  F(rtire_output, contact, contact())                         \
  F(rtire_output, F_E_N, out.centre.F_E_N)                    \
  F(rtire_output, M_E_Nm, out.centre.M_E_Nm)                  \
  F(rtire_output, P_E_m, diag.P_E_m)                          \
  F(rtire_output, R_EW, diag.R_EW)                            \
  F(rtire_output, rho_m, diag.rho_m)                          \
  F(rtire_output, rho_dot_mps, diag.rho_dot_mps)              \
  F(rtire_output, Rl_m, out.Rl_m)                             \
  F(rtire_output, Re_m, out.Re_m)                             \
  F(rtire_output, gamma_rad, diag.gamma_rad)                  \
  F(rtire_output, vx_mps, diag.vx_mps)                        \
  F(rtire_output, vy_mps, diag.vy_mps)                        \
  F(rtire_output, vsx_mps, diag.vsx_mps)                      \
  F(rtire_output, vsy_mps, diag.vsy_mps)                      \
  F(rtire_output, kappa, diag.kappa)                          \
  F(rtire_output, alpha_rad, diag.alpha_rad)                  \
  F(rtire_output, phit_1pm, diag.phit_1pm)                    \
  F(rtire_output, kappa_t, diag.kappa_t)                      \
  F(rtire_output, alpha_t_rad, diag.alpha_t_rad)              \
  F(rtire_output, low_speed_weight, diag.low_speed_weight)    \
  F(rtire_output, k_low_Nspm, diag.k_low_Nspm)                \
  F(rtire_output, dFx_domega_Nsprad, diag.dFx_domega_Nsprad)  \
  F(rtire_output, health, out.health)                         \
  Z(rtire_output, reserved)

/* Every table, for the layout test: T(table macro, c_struct). */
#define RTIRE_ABI_TABLES(T)                          \
  T(RTIRE_ABI_SLIP_LIMITS, rtire_slip_limits)        \
  T(RTIRE_ABI_WHEEL_LIMITS, rtire_wheel_limits)      \
  T(RTIRE_ABI_CAMS, rtire_cams)                      \
  T(RTIRE_ABI_RING_STRUCTURE, rtire_ring_structure)  \
  T(RTIRE_ABI_WHEEL_INPUT, rtire_wheel_input)        \
  T(RTIRE_ABI_SLIP_LEVEL_INPUT, rtire_slip_level_input) \
  T(RTIRE_ABI_SLIP_INPUT, rtire_slip_input)          \
  T(RTIRE_ABI_EXTRAS, rtire_extras)                  \
  T(RTIRE_ABI_FORCE_OUTPUT, rtire_force_output)      \
  T(RTIRE_ABI_OUTPUT, rtire_output)

#endif /* RTIRE_PORT_CAPI_ABI_FIELDS_H */
