/* The C ABI side of the independent importer's comparison (tests/fmu/test_fmu_importer.py):
 * steps a tyre through rtire.h as rtire_tyre.fmu does with its default parameters (transient,
 * disc, side as the file, the flat road z_E = 0 with friction 1) and writes what the FMU's
 * outputs would be.
 *   capi_driver --list                       the built-in tyre names, one a line
 *   capi_driver SPEC DT_S STEPS_PER_CALL [RING]   RING: as_model (default), off or on, as the
 *       FMU's rigid_ring parameter (rtire_config.ring); reads records of 19 doubles (the FMU's inputs pos,
 *       vel, R_EC, angvel, omega, native byte order) from stdin; per record takes STEPS_PER_CALL
 *       fixed steps of DT_S with the inputs held and writes 17 doubles (F, M, Fx, Fy, Fz, Mx, My,
 *       Mz, kappa, alpha, gamma, Rl, Re) and two int32 (health of the steps ORed, rejected).
 * Exit status: 0 done, 1 the tyre could not be built (message on stderr), 2 bad command line. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rtire/rtire.h"

enum { kInputs = 19, kReals = 17 };

static int Run(const char* spec, double dt_s, long steps_per_call, int32_t ring) {
  rtire_config config = rtire_config_default();
  config.ring = ring;
  config.transient = 1;
  config.shape = RTIRE_SHAPE_DISC;
  config.side = RTIRE_SIDE_AS_FILE;
  config.road_mu_scale = 1.0;
  rtire_tyre* tyre = NULL;
  rtire_error err;
  memset(&err, 0, sizeof err);
  if (rtire_tyre_create(spec, &config, dt_s, &tyre, &err) != RTIRE_OK) {
    fprintf(stderr, "capi_driver: %s: %s\n", spec, err.message);
    return 1;
  }
  double k[kInputs];
  while (fread(k, sizeof k, 1, stdin) == 1) {
    rtire_wheel_input in;
    memset(&in, 0, sizeof in);
    memcpy(in.centre_pos_E_m, k, sizeof in.centre_pos_E_m);
    memcpy(in.centre_vel_E_mps, k + 3, sizeof in.centre_vel_E_mps);
    memcpy(in.R_EC, k + 6, sizeof in.R_EC);
    memcpy(in.carrier_angvel_E_radps, k + 15, sizeof in.carrier_angvel_E_radps);
    in.omega_radps = k[18];
    in.road_given = 0;
    in.road_point_E_m[0] = k[0];
    in.road_point_E_m[1] = k[1];
    in.road_normal_E[2] = 1.0;
    in.road_mu_scale = 1.0;
    rtire_output o;
    uint32_t health = 0;
    rtire_step_result r = RTIRE_STEP_ACCEPTED;
    for (long i = 0; i < steps_per_call; ++i) {
      r = rtire_tyre_step(tyre, &in, &o);
      health |= o.health;
    }
    const double real[kReals] = {o.F_E_N[0], o.F_E_N[1], o.F_E_N[2], o.M_E_Nm[0], o.M_E_Nm[1],
                                 o.M_E_Nm[2], o.contact.Fx_N, o.contact.Fy_N, o.contact.Fz_N,
                                 o.contact.Mx_Nm, o.contact.My_Nm, o.contact.Mz_Nm, o.kappa,
                                 o.alpha_rad, o.gamma_rad, o.Rl_m, o.Re_m};
    const int32_t flags[2] = {(int32_t)health, r == RTIRE_STEP_REJECTED_HELD ? 1 : 0};
    fwrite(real, sizeof real, 1, stdout);
    fwrite(flags, sizeof flags, 1, stdout);
  }
  rtire_tyre_destroy(tyre);
  return 0;
}

int main(int argc, char** argv) {
  if (argc == 2 && strcmp(argv[1], "--list") == 0) {
    for (size_t i = 0; i < rtire_builtin_count(); ++i) printf("%s\n", rtire_builtin_name(i));
    return 0;
  }
  if (argc != 4 && argc != 5) {
    fprintf(stderr, "usage: capi_driver --list | capi_driver SPEC DT_S STEPS_PER_CALL [as_model|off|on]\n");
    return 2;
  }
  int32_t ring = RTIRE_RING_AS_MODEL;
  if (argc == 5) {
    if (strcmp(argv[4], "off") == 0) {
      ring = RTIRE_RING_OFF;
    } else if (strcmp(argv[4], "on") == 0) {
      ring = RTIRE_RING_ON;
    } else if (strcmp(argv[4], "as_model") != 0) {
      fprintf(stderr, "capi_driver: RING '%s' is not as_model, off or on\n", argv[4]);
      return 2;
    }
  }
  char* end = NULL;
  const double dt_s = strtod(argv[2], &end);
  if (end == argv[2] || *end != '\0' || !(dt_s > 0.0)) {
    fprintf(stderr, "capi_driver: DT_S '%s' is not a positive number\n", argv[2]);
    return 2;
  }
  const long steps = strtol(argv[3], &end, 10);
  if (end == argv[3] || *end != '\0' || steps < 1) {
    fprintf(stderr, "capi_driver: STEPS_PER_CALL '%s' is not a positive integer\n", argv[3]);
    return 2;
  }
  return Run(argv[1], dt_s, steps, ring);
}
