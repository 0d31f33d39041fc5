/* Every field of every struct in rtire/rtire.h, for the layout tests (C and C++ alike).
 * Regenerate when the header changes; a layout change needs a new RTIRE_ABI_VERSION. */
#define RTIRE_CAPI_STRUCTS(X) \
  X(rtire_error) \
  X(rtire_slip_limits) \
  X(rtire_wheel_limits) \
  X(rtire_config) \
  X(rtire_geometry) \
  X(rtire_wheel_input) \
  X(rtire_slip_level_input) \
  X(rtire_slip_input) \
  X(rtire_extras) \
  X(rtire_force_output) \
  X(rtire_output)

#define RTIRE_CAPI_FIELDS(X) \
  X(rtire_error, status) \
  X(rtire_error, line) \
  X(rtire_error, column) \
  X(rtire_error, reserved) \
  X(rtire_error, key) \
  X(rtire_error, message) \
  X(rtire_slip_limits, Fz_max_N) \
  X(rtire_slip_limits, kappa_max) \
  X(rtire_slip_limits, alpha_max_rad) \
  X(rtire_slip_limits, gamma_max_rad) \
  X(rtire_slip_limits, phit_max_1pm) \
  X(rtire_slip_limits, vx_max_mps) \
  X(rtire_slip_limits, omega_max_radps) \
  X(rtire_slip_limits, p_max_pa) \
  X(rtire_slip_limits, mu_road_max) \
  X(rtire_slip_limits, pen_rate_max_mps) \
  X(rtire_wheel_limits, pos_max_m) \
  X(rtire_wheel_limits, vel_max_mps) \
  X(rtire_wheel_limits, angvel_max_radps) \
  X(rtire_wheel_limits, omega_max_radps) \
  X(rtire_wheel_limits, spin_axis_tol) \
  X(rtire_wheel_limits, p_max_pa) \
  X(rtire_wheel_limits, mu_max) \
  X(rtire_config, shape) \
  X(rtire_config, transient) \
  X(rtire_config, continuous_touchdown) \
  X(rtire_config, linearise_spin) \
  X(rtire_config, law_extras) \
  X(rtire_config, crown_radius_m) \
  X(rtire_config, v_low_mps) \
  X(rtire_config, lowspeed_zeta) \
  X(rtire_config, lowspeed_damping_Nspm) \
  X(rtire_config, v_eps_mps) \
  X(rtire_config, gravity_mps2) \
  X(rtire_config, road_height_m) \
  X(rtire_config, road_grade_rad) \
  X(rtire_config, road_heading_rad) \
  X(rtire_config, road_mu_scale) \
  X(rtire_config, slip_limits) \
  X(rtire_config, wheel_limits) \
  X(rtire_config, side) \
  X(rtire_config, reserved) \
  X(rtire_geometry, R0_m) \
  X(rtire_geometry, width_m) \
  X(rtire_geometry, Kz_Npm) \
  X(rtire_geometry, Cz_Nspm) \
  X(rtire_geometry, Fz_nominal_N) \
  X(rtire_geometry, side) \
  X(rtire_geometry, reserved) \
  X(rtire_wheel_input, centre_pos_E_m) \
  X(rtire_wheel_input, centre_vel_E_mps) \
  X(rtire_wheel_input, R_EC) \
  X(rtire_wheel_input, carrier_angvel_E_radps) \
  X(rtire_wheel_input, omega_radps) \
  X(rtire_wheel_input, p_pa) \
  X(rtire_wheel_input, road_given) \
  X(rtire_wheel_input, road_point_E_m) \
  X(rtire_wheel_input, road_normal_E) \
  X(rtire_wheel_input, road_velocity_E_mps) \
  X(rtire_wheel_input, road_mu_scale) \
  X(rtire_slip_level_input, use_penetration) \
  X(rtire_slip_level_input, slip_velocity_given) \
  X(rtire_slip_level_input, Fz_N) \
  X(rtire_slip_level_input, pen_m) \
  X(rtire_slip_level_input, pen_rate_mps) \
  X(rtire_slip_level_input, kappa) \
  X(rtire_slip_level_input, alpha_rad) \
  X(rtire_slip_level_input, gamma_rad) \
  X(rtire_slip_level_input, phit_1pm) \
  X(rtire_slip_level_input, vx_mps) \
  X(rtire_slip_level_input, omega_radps) \
  X(rtire_slip_level_input, p_pa) \
  X(rtire_slip_level_input, mu_road) \
  X(rtire_slip_level_input, vsx_mps) \
  X(rtire_slip_level_input, vsy_mps) \
  X(rtire_slip_input, Fz_N) \
  X(rtire_slip_input, kappa) \
  X(rtire_slip_input, alpha_rad) \
  X(rtire_slip_input, gamma_rad) \
  X(rtire_slip_input, phit_1pm) \
  X(rtire_slip_input, vx_mps) \
  X(rtire_slip_input, omega_radps) \
  X(rtire_slip_input, p_pa) \
  X(rtire_slip_input, mu_road) \
  X(rtire_slip_input, pen_rate_mps) \
  X(rtire_slip_input, omega_given) \
  X(rtire_extras, Re_m) \
  X(rtire_extras, Rl_m) \
  X(rtire_extras, rho_m) \
  X(rtire_extras, contact_length_m) \
  X(rtire_extras, contact_width_m) \
  X(rtire_extras, trail_m) \
  X(rtire_extras, Mzr_Nm) \
  X(rtire_extras, mu_x) \
  X(rtire_extras, mu_y) \
  X(rtire_extras, Cx_Npm) \
  X(rtire_extras, Cy_Npm) \
  X(rtire_extras, Cz_Npm) \
  X(rtire_extras, Kxk_N) \
  X(rtire_extras, Kya_Nprad) \
  X(rtire_extras, sigma_x_m) \
  X(rtire_extras, sigma_y_m) \
  X(rtire_extras, kappa_sat) \
  X(rtire_extras, alpha_sat_rad) \
  X(rtire_force_output, Fx_N) \
  X(rtire_force_output, Fy_N) \
  X(rtire_force_output, Fz_N) \
  X(rtire_force_output, Mx_Nm) \
  X(rtire_force_output, My_Nm) \
  X(rtire_force_output, Mz_Nm) \
  X(rtire_force_output, extras) \
  X(rtire_force_output, health) \
  X(rtire_force_output, reserved) \
  X(rtire_output, contact) \
  X(rtire_output, F_E_N) \
  X(rtire_output, M_E_Nm) \
  X(rtire_output, P_E_m) \
  X(rtire_output, R_EW) \
  X(rtire_output, rho_m) \
  X(rtire_output, rho_dot_mps) \
  X(rtire_output, Rl_m) \
  X(rtire_output, Re_m) \
  X(rtire_output, gamma_rad) \
  X(rtire_output, vx_mps) \
  X(rtire_output, vy_mps) \
  X(rtire_output, vsx_mps) \
  X(rtire_output, vsy_mps) \
  X(rtire_output, kappa) \
  X(rtire_output, alpha_rad) \
  X(rtire_output, phit_1pm) \
  X(rtire_output, kappa_t) \
  X(rtire_output, alpha_t_rad) \
  X(rtire_output, low_speed_weight) \
  X(rtire_output, k_low_Nspm) \
  X(rtire_output, dFx_domega_Nsprad) \
  X(rtire_output, health) \
  X(rtire_output, reserved)
