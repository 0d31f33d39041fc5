/* Every struct in rtire/rtire.h and the fields of those the shim fills by hand (rtire_error,
 * rtire_config, rtire_geometry, rtire_grid), for the layout tests (C and C++ alike). The fields of the other
 * structs are the rows of port/capi/abi_fields.h, the tables the shim's copies expand. Update
 * when the header changes; a layout change needs a new RTIRE_ABI_VERSION. */
#include "abi_fields.h"

#define RTIRE_CAPI_STRUCTS(X) \
  X(rtire_error) \
  X(rtire_slip_limits) \
  X(rtire_wheel_limits) \
  X(rtire_cams) \
  X(rtire_ring_structure) \
  X(rtire_config) \
  X(rtire_geometry) \
  X(rtire_grid) \
  X(rtire_wheel_input) \
  X(rtire_slip_level_input) \
  X(rtire_slip_input) \
  X(rtire_extras) \
  X(rtire_force_output) \
  X(rtire_output)

#define RTIRE_CAPI_HAND_FIELDS(X) \
  X(rtire_error, status) \
  X(rtire_error, line) \
  X(rtire_error, column) \
  X(rtire_error, reserved) \
  X(rtire_error, key) \
  X(rtire_error, message) \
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
  X(rtire_config, contact) \
  X(rtire_config, cams_given) \
  X(rtire_config, cams) \
  X(rtire_config, ring) \
  X(rtire_config, ring_structure_given) \
  X(rtire_config, ring_structure) \
  X(rtire_grid, z_m) \
  X(rtire_grid, n_u) \
  X(rtire_grid, n_v) \
  X(rtire_grid, u_first_m) \
  X(rtire_grid, u_inc_m) \
  X(rtire_grid, v_first_m) \
  X(rtire_grid, v_inc_m) \
  X(rtire_grid, x0_m) \
  X(rtire_grid, y0_m) \
  X(rtire_grid, heading_rad) \
  X(rtire_grid, mu_scale) \
  X(rtire_grid, border_u) \
  X(rtire_grid, border_v) \
  X(rtire_geometry, R0_m) \
  X(rtire_geometry, width_m) \
  X(rtire_geometry, Kz_Npm) \
  X(rtire_geometry, Cz_Nspm) \
  X(rtire_geometry, Fz_nominal_N) \
  X(rtire_geometry, side) \
  X(rtire_geometry, reserved)
