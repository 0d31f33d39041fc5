/* rtire C host: a car's four tyres in a fixed-rate 1 kHz loop, through the C ABI only.
 *
 * The car's motion is prescribed (this is an embedding example, not a vehicle model: see
 * `rtire drive`): 20 m/s straight for 1 s, then a steady left turn of 50 m radius. Every step
 * gives each wheel centre's position, velocity and orientation in the world frame E, and the
 * spin rate of a free-rolling wheel; the tyres return the wheel loads and forces. Each tyre is
 * mounted on its own side (left wheels RTIRE_SIDE_LEFT, right RTIRE_SIDE_RIGHT), and the wheel
 * centres ride at the loaded radius of the file's own nominal load (rtire_tyre_geometry, then
 * rtire_tyre_loaded_radius: the runtime's vertical law solved for that load), so any property
 * file carries its nominal load; a law without one gets 4000 N.
 *
 * Usage: c_host [PROPERTY_FILE | builtin:NAME]   (default builtin:mf61_car) */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <rtire/rtire.h>

enum { kWheels = 4 };
static const char* const kNames[kWheels] = {"FL", "FR", "RL", "RR"};
/* Wheel-centre positions in the body frame (x forward, y left), m. */
static const double kBodyX[kWheels] = {1.3, 1.3, -1.4, -1.4};
static const double kBodyY[kWheels] = {0.8, -0.8, 0.8, -0.8};
static const int32_t kSide[kWheels] = {RTIRE_SIDE_LEFT, RTIRE_SIDE_RIGHT, RTIRE_SIDE_LEFT, RTIRE_SIDE_RIGHT};

int main(int argc, char** argv) {
  const char* spec = argc > 1 ? argv[1] : "builtin:mf61_car";
  const double dt_s = 1e-3, speed_mps = 20.0, radius_m = 50.0;
  double centre_height_m = 0, nominal_load_N = 0;
  rtire_tyre* tyres[kWheels] = {NULL, NULL, NULL, NULL};
  rtire_error err;
  double x_m = 0, y_m = 0, yaw_rad = 0, rolling_radius_m = 0;
  int w, i;

  if (rtire_abi_version() != RTIRE_ABI_VERSION) {
    fprintf(stderr, "c_host: librtire ABI %d, header %d\n", (int)rtire_abi_version(), RTIRE_ABI_VERSION);
    return 1;
  }
  /* Outside the loop: parse, validate, configure (the only allocation). */
  for (w = 0; w < kWheels; ++w) {
    rtire_config config = rtire_config_default();
    config.side = kSide[w];
    if (rtire_tyre_create(spec, &config, dt_s, &tyres[w], &err) != RTIRE_OK) {
      fprintf(stderr, "c_host: %s:%d:%d: %s: %s (%s)\n", spec, (int)err.line, (int)err.column,
              rtire_status_name(err.status), err.message, err.key);
      return 2;
    }
  }
  { /* The file's nominal load; at it the loaded radius (the wheel-centre height) and the
       effective rolling radius (for the free-rolling spin rate below). */
    rtire_geometry geometry;
    rtire_slip_input probe;
    rtire_force_output law;
    if (rtire_tyre_geometry(tyres[0], &geometry) != RTIRE_OK) return 1;
    nominal_load_N = geometry.Fz_nominal_N > 0 ? geometry.Fz_nominal_N : 4000.0;
    memset(&probe, 0, sizeof probe);
    probe.Fz_N = nominal_load_N;
    probe.vx_mps = speed_mps;
    probe.mu_road = 1;
    if (rtire_evaluate(tyres[0], &probe, &law) != RTIRE_OK || !(law.extras.Re_m > 0)) return 1;
    rolling_radius_m = law.extras.Re_m;
    if (rtire_tyre_loaded_radius(tyres[0], nominal_load_N, &centre_height_m) != RTIRE_OK) return 1;
  }
  printf("rtire %s, %s law, dt %.4f s, R_e %.4f m\n", rtire_version(), rtire_tyre_model_name(tyres[0]),
         dt_s, rolling_radius_m);
  printf("wheel centres at R_l %.4f m, the loaded radius at the nominal load F_z %.1f N\n", centre_height_m,
         nominal_load_N);
  printf("%6s %5s %9s %9s %9s\n", "t_s", "wheel", "Fz_N", "Fx_N", "Fy_N");

  /* Inside the loop: one step per tyre per tick, no allocation. */
  for (i = 0; i < 3000; ++i) {
    const double t_s = i * dt_s;
    const double yaw_rate_radps = t_s < 1.0 ? 0.0 : speed_mps / radius_m;
    const double c = cos(yaw_rad), s = sin(yaw_rad);
    for (w = 0; w < kWheels; ++w) {
      rtire_wheel_input in;
      rtire_output out;
      memset(&in, 0, sizeof in);
      /* Position and velocity of the wheel centre in E (rigid body: v = V + r x p). */
      in.centre_pos_E_m[0] = x_m + c * kBodyX[w] - s * kBodyY[w];
      in.centre_pos_E_m[1] = y_m + s * kBodyX[w] + c * kBodyY[w];
      in.centre_pos_E_m[2] = centre_height_m;
      in.centre_vel_E_mps[0] = speed_mps * c - yaw_rate_radps * (s * kBodyX[w] + c * kBodyY[w]);
      in.centre_vel_E_mps[1] = speed_mps * s + yaw_rate_radps * (c * kBodyX[w] - s * kBodyY[w]);
      /* Carrier axes x_C, y_C, z_C as columns, row-major: the body's heading, no steer. */
      in.R_EC[0] = c;  in.R_EC[1] = -s; in.R_EC[2] = 0;
      in.R_EC[3] = s;  in.R_EC[4] = c;  in.R_EC[5] = 0;
      in.R_EC[6] = 0;  in.R_EC[7] = 0;  in.R_EC[8] = 1;
      in.carrier_angvel_E_radps[2] = yaw_rate_radps;
      /* Free rolling: the wheel's speed along its heading over R_e. */
      in.omega_radps = (c * in.centre_vel_E_mps[0] + s * in.centre_vel_E_mps[1]) / rolling_radius_m;
      in.road_mu_scale = 1;
      if (rtire_tyre_step(tyres[w], &in, &out) != RTIRE_STEP_ACCEPTED) {
        fprintf(stderr, "c_host: step rejected at t = %.3f s (health 0x%x)\n", t_s, (unsigned)out.health);
        return 1;
      }
      if (i % 500 == 499) {
        printf("%6.3f %5s %9.1f %9.1f %9.1f\n", t_s + dt_s, kNames[w], out.contact.Fz_N,
               out.contact.Fx_N, out.contact.Fy_N);
      }
    }
    x_m += speed_mps * c * dt_s;
    y_m += speed_mps * s * dt_s;
    yaw_rad += yaw_rate_radps * dt_s;
  }
  for (w = 0; w < kWheels; ++w) rtire_tyre_destroy(tyres[w]);
  return 0;
}
