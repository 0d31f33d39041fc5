/* rtire: the C ABI. Plain C99 data and functions over the tyre runtime, for hosts in C, C#,
 * Python, MATLAB, Unreal, Unity or an FMU. No C++ or Eigen type crosses this header.
 *
 * Lifecycle (docs/embedding.md):
 *   outside the loop  rtire_tyre_init (caller memory, no heap) or rtire_tyre_create (one
 *                     allocation), which parse, validate and configure once;
 *   inside the loop   rtire_tyre_step / rtire_tyre_step_slip: no allocation, no system call,
 *                     O(1), never a non-finite output;
 *   snapshot/restore  rtire_tyre_get_state / rtire_tyre_set_state into caller buffers.
 * Threads: one tyre is single-threaded (no call on a tyre may overlap another on the same
 * tyre); distinct tyres share nothing and may run on any threads at once.
 * Errors: every function that can fail returns an rtire_status and, where it takes one, fills
 * an rtire_error. NULL or undersized arguments give a status, never a crash.
 *
 * Units: SI. Frames: E the world frame (z up), C the wheel carrier (y_C the spin axis), W the
 * ISO 8855 / TYDEX-W contact frame (x forward, y left, z up along the road normal). Moments are
 * right-handed about the axes named. Every field below states its unit and, where it has one,
 * its sign.
 * Longitudinal slip is the ISO slip kappa = -V_sx/|V_x| for every law (> 0 driving). */
#ifndef RTIRE_RTIRE_H
#define RTIRE_RTIRE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#if defined(_WIN32)
#define RTIRE_API __declspec(dllexport)
#elif defined(__GNUC__)
#define RTIRE_API __attribute__((visibility("default")))
#else
#define RTIRE_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/** The ABI version: changes whenever a struct layout or a function's meaning changes. The structs
    below are the ABI's own layout, not the C++ runtime's: the library copies between them. */
#define RTIRE_ABI_VERSION 6

/* ---- status -------------------------------------------------------------------------------- */

typedef int32_t rtire_status;
enum {
  RTIRE_OK = 0,
  RTIRE_INVALID_ARGUMENT = 1,   /**< an argument out of its domain (dt, a config value) */
  RTIRE_PARSE_ERROR = 2,        /**< malformed property-file text (line, column) */
  RTIRE_MISSING_KEY = 3,        /**< a mandatory property-file key is absent (key) */
  RTIRE_INVALID_PARAMETER = 4,  /**< a parameter violates the law's validity rules (key, line) */
  RTIRE_UNSUPPORTED = 5,        /**< a law / use mode / file format rtire does not implement */
  RTIRE_CAPACITY_EXCEEDED = 6,  /**< a fixed-capacity store is full */
  RTIRE_NON_FINITE = 7,         /**< a non-finite number where a finite one is required */
  RTIRE_NULL_ARGUMENT = 16,     /**< a required pointer is NULL */
  RTIRE_BUFFER_TOO_SMALL = 17,  /**< a caller buffer is smaller than the size function says */
  RTIRE_MISALIGNED = 18,        /**< caller storage not aligned to rtire_tyre_storage_align() */
  RTIRE_FILE_ERROR = 19,        /**< a property file could not be read (not found, too large) */
  RTIRE_OUT_OF_MEMORY = 20,     /**< rtire_tyre_create's one allocation failed */
  RTIRE_STATE_VERSION = 21,     /**< a state blob of another format version */
  RTIRE_STATE_MODEL = 22,       /**< a state blob of another tyre (property text, law or dt) */
  RTIRE_STATE_CORRUPT = 23,     /**< a state blob whose size or checksum is wrong */
  RTIRE_NOT_CONFIGURED = 24     /**< the tyre was never initialised successfully */
};

/** Result of one step. */
typedef int32_t rtire_step_result;
enum {
  RTIRE_STEP_ACCEPTED = 0,        /**< the input was used; the state advanced */
  RTIRE_STEP_REJECTED_HELD = 1,   /**< non-finite or absurd input: outputs repeat the last
                                       accepted step, the state is untouched (health says why) */
  RTIRE_STEP_NOT_CONFIGURED = 2,  /**< the tyre is not configured: zero outputs */
  RTIRE_STEP_BAD_ARGUMENT = 3     /**< a NULL pointer: nothing was done */
};

/** Health bits of a step or an evaluation (rtire_output.health): data, not failure. */
enum {
  RTIRE_HEALTH_NONFINITE_INPUT = 1u << 0,     /**< an input was NaN/Inf */
  RTIRE_HEALTH_INPUT_CLAMPED = 1u << 1,       /**< an input outside its valid range was clamped and used */
  RTIRE_HEALTH_AIRBORNE = 1u << 2,            /**< no contact: forces zero */
  RTIRE_HEALTH_LOW_SPEED = 1u << 3,           /**< low-speed regularisation active */
  RTIRE_HEALTH_SATURATED = 1u << 4,           /**< friction limit reached */
  RTIRE_HEALTH_FRICTION_FLOORED = 1u << 5,    /**< model friction floored at zero */
  RTIRE_HEALTH_DEGENERATE_GEOMETRY = 1u << 6, /**< spin axis nearly along the road normal */
  RTIRE_HEALTH_UNSTABLE = 1u << 7,            /**< a host-level divergence was detected */
  RTIRE_HEALTH_REJECTED = 1u << 8             /**< the input was rejected: outputs held, state untouched */
};

/** Filled on every failure (and cleared on success) by the functions that take one. */
typedef struct rtire_error {
  rtire_status status;  /**< the returned status */
  int32_t line;         /**< 1-based property-file line, 0 if none */
  int32_t column;       /**< 1-based column, 0 if none */
  int32_t reserved;     /**< 0 */
  char key[64];         /**< the property-file key concerned, "" if none (NUL-terminated) */
  char message[192];    /**< one line of text (NUL-terminated) */
} rtire_error;

/* ---- configuration ------------------------------------------------------------------------- */

/** Contact shape (rtire_config.shape). */
enum { RTIRE_SHAPE_DISC = 0, RTIRE_SHAPE_TOROIDAL = 1 };

/** Mounting side (rtire_config.side): the vehicle side the tyre is mounted on. A Magic Formula
    file whose TYRESIDE is the other side is mirrored (y -> -y: ply steer, conicity and every
    asymmetric coefficient change sign), as ADAMS does; laws without sidedness, and MF files with
    TYRESIDE 'UNKNOWN', are unchanged. RTIRE_SIDE_AS_FILE: the file as written. */
enum { RTIRE_SIDE_AS_FILE = 0, RTIRE_SIDE_LEFT = 1, RTIRE_SIDE_RIGHT = 2 };

/** Contact with a road attached by rtire_tyre_attach_road (rtire_config.contact; docs/roads.md). */
enum {
  RTIRE_CONTACT_POINT = 0,    /**< the road's tangent plane under the wheel centre */
  RTIRE_CONTACT_ENVELOPE = 1  /**< the tandem elliptical cams' contact plane (enveloping) */
};

/** The enveloping contact's cams (rtire_config.cams), along the wheel's heading. */
typedef struct rtire_cams {
  double half_length_m;   /**< a: a cam's half-length, m (> 0) */
  double half_height_m;   /**< b: a cam's half-height, m (> 0) */
  double exponent;        /**< c: the super-ellipse's exponent (-), 1 .. 100 (2: an ellipse) */
  double spacing_m;       /**< l_s: front-to-rear cam spacing, m (> 0) */
  double width_m;         /**< W: the rows' total lateral span, m (>= 0) */
  double max_step_m;      /**< the obstacle height the cams cover, m (> 0) */
  int32_t rows;           /**< tandems side by side across W, 1 .. 16 */
  int32_t samples;        /**< coarse offsets per cam of the point search, 3 .. 128 */
} rtire_cams;

/** The tyre's dynamics at wheel level (rtire_config.ring; docs/comfort.md). rtire_tyre_step_slip
    keeps the relaxation whatever the mode. */
enum {
  RTIRE_RING_AS_MODEL = 0,  /**< the rigid ring where the property file asks for it (Magic Formula
                                 USE_MODE tens digit 3, MF-Swift's), else the relaxation */
  RTIRE_RING_OFF = 1,       /**< the relaxation (contact deflections) whatever the file says */
  RTIRE_RING_ON = 2         /**< the rigid ring for any law: a Magic Formula file's [STRUCTURAL] and
                                 [INERTIA] keys, for every other law rtire_config.ring_structure
                                 (ring_structure_given true, else RTIRE_INVALID_PARAMETER) */
};

/** The rigid ring's structure for a law whose file has none (rtire_config.ring_structure): the
    MF-Swift keys in SI (docs/comfort.md, "Parameters"). rtire_config_default() gives MFeval's
    placeholders. Every field finite, else RTIRE_INVALID_ARGUMENT (key "ring_structure"); out of
    its domain, or a sidewall not stiffer than its total, RTIRE_INVALID_PARAMETER; a loaded mode at
    or above the Nyquist frequency 1/(2 dt) RTIRE_INVALID_ARGUMENT. */
typedef struct rtire_ring_structure {
  double belt_mass_kg;          /**< BELT_MASS: the belt's mass, kg (> 0) */
  double belt_Ixx_kgm2;         /**< BELT_IXX: its inertia about a diameter (yaw, camber), kg m^2 (> 0) */
  double belt_Iyy_kgm2;         /**< BELT_IYY: its polar inertia (wind-up), kg m^2 (> 0) */
  double freq_long_Hz;          /**< FREQ_LONG: fore-aft and vertical mode of the free ring, Hz (> 0) */
  double freq_lat_Hz;           /**< FREQ_LAT: lateral mode of the free ring, Hz (> 0) */
  double freq_yaw_Hz;           /**< FREQ_YAW: yaw and camber mode of the free ring, Hz (> 0) */
  double freq_windup_Hz;        /**< FREQ_WINDUP: wind-up mode of the free ring, Hz (> 0) */
  double damp_long;             /**< DAMP_LONG: damping ratio of the fore-aft and vertical sidewall (-), 0 .. 1 */
  double damp_lat;              /**< DAMP_LAT: damping ratio of the lateral sidewall (-), 0 .. 1 */
  double damp_yaw;              /**< DAMP_YAW: damping ratio of yaw and camber (-), 0 .. 1 */
  double damp_windup;           /**< DAMP_WINDUP: damping ratio of the wind-up (-), 0 .. 1 */
  double damp_residual_s;       /**< DAMP_RESIDUAL: residual vertical damping over its stiffness, s (>= 0) */
  double damp_vlow_s;           /**< DAMP_VLOW: the patch's low-speed damping over its stiffness, s (>= 0) */
  double long_stiffness_Npm;    /**< LONGITUDINAL_STIFFNESS: total at the contact point, N/m (> 0;
                                     <= 0: the law's K_x / sigma_x at its rated load) */
  double lat_stiffness_Npm;     /**< LATERAL_STIFFNESS: total at the contact point, N/m (> 0;
                                     <= 0: the law's |K_y| / sigma_y at its rated load) */
  double yaw_stiffness_Nmprad;  /**< YAW_STIFFNESS: total about z_W, N m/rad (> 0) */
} rtire_ring_structure;

/** Bounds beyond which a slip-level input is absurd: the step is rejected and held. Each at most
    its rtire_config_default() value (the laws' own bounds); a looser bound is
    RTIRE_INVALID_ARGUMENT at configure. */
typedef struct rtire_slip_limits {
  double Fz_max_N;           /**< vertical load bound, N */
  double kappa_max;          /**< |kappa| bound (-) */
  double alpha_max_rad;      /**< |alpha| bound, rad */
  double gamma_max_rad;      /**< |gamma| bound, rad */
  double phit_max_1pm;       /**< |turn slip| bound, 1/m */
  double vx_max_mps;         /**< |V_x| bound, m/s */
  double omega_max_radps;    /**< |spin rate| bound, rad/s */
  double p_max_pa;           /**< pressure bound, Pa */
  double mu_road_max;        /**< road friction scale bound (-) */
  double pen_rate_max_mps;   /**< |penetration rate| bound, m/s */
} rtire_slip_limits;

/** Bounds beyond which a wheel-level input is absurd: the step is rejected and held. The spin
    rate, pressure and friction bounds at most slip_limits' (and road_mu_scale at most mu_max),
    else RTIRE_INVALID_ARGUMENT at configure. */
typedef struct rtire_wheel_limits {
  double pos_max_m;          /**< |wheel-centre position| bound, m */
  double vel_max_mps;        /**< |wheel-centre / road velocity| bound, m/s */
  double angvel_max_radps;   /**< |carrier angular velocity| bound, rad/s */
  double omega_max_radps;    /**< |spin rate| bound, rad/s */
  double spin_axis_tol;      /**< max ||y_C|^2 - 1| of the spin axis (-) */
  double p_max_pa;           /**< pressure bound, Pa */
  double mu_max;             /**< road friction scale bound (-) */
} rtire_wheel_limits;

/** The runtime's user-facing configuration. Start from rtire_config_default(). */
typedef struct rtire_config {
  int32_t shape;                 /**< RTIRE_SHAPE_DISC (car) or RTIRE_SHAPE_TOROIDAL (motorcycle) */
  bool transient;                /**< true: deflection (relaxation) states; false: steady state */
  bool continuous_touchdown;     /**< true: damping part of F_z limited to +-(spring part) */
  bool linearise_spin;           /**< true: fill dFx_domega_Nsprad (a second law call) */
  bool law_extras;               /**< true: fill rtire_output.contact.extras completely */
  double crown_radius_m;         /**< toroidal crown radius, m; <= 0: the law's, else width/2 */
  double v_low_mps;              /**< low-speed threshold, m/s; <= 0: the file's VXLOW, else 1 */
  double lowspeed_zeta;          /**< low-speed damping, fraction of critical (-) */
  double lowspeed_damping_Nspm;  /**< > 0: fixed low-speed damping, N s/m (overrides zeta) */
  double v_eps_mps;              /**< denominator floor of the kinematic slips, m/s (> 0) */
  double gravity_mps2;           /**< g for the carried mass of the default damping, m/s^2 */
  double road_height_m;          /**< built-in plane road: height at the E origin, m */
  double road_grade_rad;         /**< its inclination, rad (0 flat) */
  double road_heading_rad;       /**< the direction in which it rises, from +x_E to +y_E, rad */
  double road_mu_scale;          /**< its friction scale (-), 1 = the file's friction */
  rtire_slip_limits slip_limits;
  rtire_wheel_limits wheel_limits;
  int32_t side;                  /**< RTIRE_SIDE_AS_FILE (default), RTIRE_SIDE_LEFT or _RIGHT */
  int32_t reserved;              /**< 0 */
  int32_t contact;               /**< RTIRE_CONTACT_POINT (default) or RTIRE_CONTACT_ENVELOPE: how
                                      rtire_tyre_step_road meets the attached road */
  bool cams_given;               /**< true: the envelope's cams are `cams`; false (default): from
                                      the property text's [CONTACT_PATCH] ELLIPS_* keys (MFeval's
                                      placeholders where absent) and the law's radius, width,
                                      rated load and stiffness (docs/roads.md, "Parameters") */
  rtire_cams cams;               /**< with cams_given and RTIRE_CONTACT_ENVELOPE */
  int32_t ring;                  /**< RTIRE_RING_AS_MODEL (default), RTIRE_RING_OFF or RTIRE_RING_ON */
  bool ring_structure_given;     /**< true: ring_structure is the ring's for a law whose file has
                                      none (a Magic Formula file's own keys are used whatever it
                                      says); false (default): such a law cannot take RTIRE_RING_ON */
  rtire_ring_structure ring_structure;  /**< with ring_structure_given */
} rtire_config;

/** A configured tyre's geometry and vertical properties (rtire_tyre_geometry). */
typedef struct rtire_geometry {
  double R0_m;          /**< unloaded radius, m */
  double width_m;       /**< tread width, m */
  double Kz_Npm;        /**< vertical stiffness at the nominal load, N/m */
  double Cz_Nspm;       /**< vertical damping, N s/m */
  double Fz_nominal_N;  /**< the file's nominal (rated) load (FNOMIN, RATED_LOAD), N; 0 if none */
  int32_t side;         /**< the side the law describes: RTIRE_SIDE_LEFT or _RIGHT, or
                             RTIRE_SIDE_AS_FILE for a law without sidedness */
  int32_t reserved;     /**< 0 */
} rtire_geometry;

/* ---- inputs and outputs -------------------------------------------------------------------- */

/** Wheel-level input: the carrier's motion in E, the spin rate, optionally a road sample. */
typedef struct rtire_wheel_input {
  double centre_pos_E_m[3];        /**< wheel-centre position, E, m */
  double centre_vel_E_mps[3];      /**< wheel-centre velocity, E, m/s */
  double R_EC[9];                  /**< carrier orientation, row-major: R_EC[3 i + j] is row i,
                                        column j; columns x_C y_C z_C in E. Only the spin axis
                                        y_C = (R_EC[1], R_EC[4], R_EC[7]) is read; it must be a
                                        unit vector (rtire_wheel_limits.spin_axis_tol). */
  double carrier_angvel_E_radps[3];  /**< carrier angular velocity (no spin), E, rad/s */
  double omega_radps;              /**< spin rate about +y_C, rad/s (> 0 rolling forward) */
  double p_pa;                     /**< inflation pressure, Pa (<= 0: the file's nominal) */
  bool road_given;                 /**< true: use the road sample below; false: the configured
                                        plane (C99 bool: 1 byte, 0 or 1; then 7 padding bytes) */
  double road_point_E_m[3];        /**< a point of the road's tangent plane, E, m */
  double road_normal_E[3];         /**< its unit normal, up out of the road, E */
  double road_velocity_E_mps[3];   /**< the road surface's velocity (belt, platform), E, m/s */
  double road_mu_scale;            /**< road friction scale (-), 1 = the file's friction */
} rtire_wheel_input;

/** Slip-level input, for vehicle models that already have the slips (ISO-W signs). */
typedef struct rtire_slip_level_input {
  bool use_penetration;      /**< false: Fz_N is the load; true: load from pen_m and pen_rate_mps */
  double Fz_N;               /**< vertical load, N (>= 0) */
  double pen_m;              /**< penetration, m (> 0 in contact) */
  double pen_rate_mps;       /**< penetration rate, m/s (> 0 compressing) */
  double kappa;              /**< ISO longitudinal slip -V_sx/|V_x| (-) */
  double alpha_rad;          /**< slip angle, rad (tan alpha = V_sy/|V_x|; > 0 gives F_y < 0) */
  double gamma_rad;          /**< inclination, rad (> 0 top leaning to -y_W) */
  double phit_1pm;           /**< turn slip, 1/m */
  double vx_mps;             /**< contact-point longitudinal speed, m/s (sign: running direction) */
  double omega_radps;        /**< spin rate, rad/s (> 0 forward) */
  double p_pa;               /**< inflation pressure, Pa (<= 0: nominal) */
  double mu_road;            /**< road friction scale (-) */
  bool slip_velocity_given;  /**< true: vsx/vsy drive the deflections (needed at standstill) */
  double vsx_mps;            /**< longitudinal slip velocity V_x - R_e omega, m/s */
  double vsy_mps;            /**< lateral slip velocity V_y, m/s */
} rtire_slip_level_input;

/** Steady-state operating point of the law alone (rtire_evaluate). */
typedef struct rtire_slip_input {
  double Fz_N;          /**< vertical load, N (>= 0) */
  double kappa;         /**< ISO longitudinal slip -V_sx/|V_x| (-) */
  double alpha_rad;     /**< slip angle, rad (tan alpha = V_sy/|V_x|; > 0 gives F_y < 0) */
  double gamma_rad;     /**< inclination, rad (> 0 top leaning to -y_W) */
  double phit_1pm;      /**< turn slip, 1/m */
  double vx_mps;        /**< contact-point longitudinal speed, m/s (sign: running direction) */
  double omega_radps;   /**< spin rate about +y_C, rad/s (> 0 forward; read only when omega_given) */
  double p_pa;          /**< inflation pressure, Pa (<= 0: nominal) */
  double mu_road;       /**< road friction scale (-) */
  double pen_rate_mps;  /**< penetration rate, m/s (> 0 compressing) */
  bool omega_given;     /**< true: omega_radps is meaningful; false: free rolling */
} rtire_slip_input;

/** What a law reports beside the wrench (0 where it has no notion). */
typedef struct rtire_extras {
  double Re_m;              /**< effective rolling radius, m */
  double Rl_m;              /**< loaded radius, m */
  double rho_m;             /**< vertical deflection, m */
  double contact_length_m;  /**< contact length 2a, m */
  double contact_width_m;   /**< contact width 2b, m */
  double trail_m;           /**< pneumatic trail, m */
  double Mzr_Nm;            /**< residual aligning moment, N m (about z_W) */
  double mu_x;              /**< longitudinal friction coefficient in use (-) */
  double mu_y;              /**< lateral friction coefficient in use (-) */
  double Cx_Npm;            /**< longitudinal carcass stiffness, N/m */
  double Cy_Npm;            /**< lateral carcass stiffness, N/m */
  double Cz_Npm;            /**< vertical stiffness, N/m */
  double Kxk_N;             /**< longitudinal slip stiffness dF_x/dkappa at zero slip, N (> 0 normal tyre) */
  double Kya_Nprad;         /**< cornering stiffness dF_y/dalpha at zero slip, N/rad (< 0 normal tyre) */
  double sigma_x_m;         /**< longitudinal relaxation length, m */
  double sigma_y_m;         /**< lateral relaxation length, m */
  double kappa_sat;         /**< |kappa| beyond which F_x no longer grows (-) */
  double alpha_sat_rad;     /**< |alpha| beyond which F_y no longer grows, rad */
} rtire_extras;

/** Forces and moments at the contact point, ISO-W. */
typedef struct rtire_force_output {
  double Fx_N;     /**< longitudinal force, N (> 0 forward) */
  double Fy_N;     /**< lateral force, N (> 0 left) */
  double Fz_N;     /**< vertical load, N (>= 0) */
  double Mx_Nm;    /**< overturning moment about x_W, N m (right-handed about x_W) */
  double My_Nm;    /**< rolling-resistance moment about y_W, N m (< 0 opposes forward rolling) */
  double Mz_Nm;    /**< aligning moment about z_W, N m (right-handed about z_W) */
  rtire_extras extras;  /**< complete only with rtire_config.law_extras, else Re_m and Rl_m */
  uint32_t health; /**< RTIRE_HEALTH_* bits */
  uint32_t reserved; /**< 0 */
} rtire_force_output;

/** Everything one step produces. On a rejected step the forces and wrenches repeat the last
 *  accepted step and the rest is zero. */
typedef struct rtire_output {
  rtire_force_output contact;  /**< at the contact point P, W; health: every bit of the step */
  double F_E_N[3];             /**< the same wrench at the wheel centre: force, E, N (wheel level) */
  double M_E_Nm[3];            /**< moment at the wheel centre, E, N m (wheel level) */
  double P_E_m[3];             /**< contact point, E, m (wheel level) */
  double R_EW[9];              /**< contact frame, COLUMN-major: R_EW[3 j + i] is row i, column j;
                                    columns x_W y_W z_W in E (wheel level) */
  double rho_m;                /**< penetration, m (> 0 in contact) */
  double rho_dot_mps;          /**< penetration rate, m/s (> 0 compressing) */
  double Rl_m;                 /**< loaded radius |P - centre|, m (wheel level) */
  double Re_m;                 /**< effective rolling radius, m */
  double gamma_rad;            /**< inclination, rad (> 0 top leaning to -y_W) */
  double vx_mps;               /**< contact-point V_x along x_W, m/s (sign: running direction) */
  double vy_mps;               /**< contact-point V_y along y_W, m/s (> 0 to the left) */
  double vsx_mps;              /**< slip velocity V_x - R_e omega, m/s */
  double vsy_mps;              /**< slip velocity V_y, m/s */
  double kappa;                /**< kinematic ISO slip given to the law (low-speed faded) (-) */
  double alpha_rad;            /**< kinematic slip angle given to the law, rad */
  double phit_1pm;             /**< turn slip given to the law, 1/m */
  double kappa_t;              /**< transient slip given to the law, ISO sign as kappa (-) */
  double alpha_t_rad;          /**< transient slip angle given to the law, rad (sign as alpha) */
  double low_speed_weight;     /**< 1 at standstill, 0 above V_low (-) */
  double k_low_Nspm;           /**< low-speed damping in use, N s/m */
  double dFx_domega_Nsprad;    /**< dF_x/domega, N s/rad (>= 0; with linearise_spin, else 0) */
  uint32_t health;             /**< RTIRE_HEALTH_* bits of the step (as contact.health) */
  uint32_t reserved;           /**< 0 */
} rtire_output;

/* ---- the tyre ------------------------------------------------------------------------------ */

typedef struct rtire_tyre rtire_tyre;  /**< opaque; lives in caller memory or rtire_tyre_create's */

/** "MAJOR.MINOR.PATCH" of the library (static storage). */
RTIRE_API const char* rtire_version(void);
/** RTIRE_ABI_VERSION of the library: compare with the header's at start-up. */
RTIRE_API int32_t rtire_abi_version(void);
/** Name of a status, e.g. "parse error" (static storage; "unknown status" if unknown). */
RTIRE_API const char* rtire_status_name(rtire_status status);
/** Name of one health bit, e.g. "airborne" (static storage; "" if not a single known bit). */
RTIRE_API const char* rtire_health_bit_name(uint32_t bit);
/** Name of a step result, e.g. "rejected-held". */
RTIRE_API const char* rtire_step_result_name(rtire_step_result result);

/** The default configuration (the C++ TireConfig's defaults). */
RTIRE_API rtire_config rtire_config_default(void);

/** Bytes and alignment of the caller memory one tyre needs (rtire_tyre_init). */
RTIRE_API size_t rtire_tyre_storage_size(void);
RTIRE_API size_t rtire_tyre_storage_align(void);
/** Bytes of the scratch memory rtire_tyre_init parses the property text in (~130 KB; needed
 *  only during init, may be shared by all tyres initialised one after another). */
RTIRE_API size_t rtire_parse_workspace_size(void);

/** Builds a tyre in caller memory, without the heap: parses the property text (tir, tir_len
 *  bytes; need not be NUL-terminated; the law is detected from [MODEL]), loads and validates the
 *  law, configures the runtime with `config` (NULL: the default) and the fixed step dt_s
 *  (seconds, > 0, rounded to whole nanoseconds, at most 1 s). On success *out_tyre points into
 *  `storage`. On failure the storage holds an unconfigured tyre if it was large and aligned
 *  enough, and `error` (may be NULL) says why, with the key, line and column. */
RTIRE_API rtire_status rtire_tyre_init(void* storage, size_t storage_size, const char* tir,
                                       size_t tir_len, const rtire_config* config, double dt_s,
                                       void* workspace, size_t workspace_size,
                                       rtire_tyre** out_tyre, rtire_error* error);

/** Convenience: from a property file path or "builtin:NAME" (the project's own tyres). It
 *  allocates once (the tyre) and frees its parse scratch before returning; destroy with
 *  rtire_tyre_destroy. */
RTIRE_API rtire_status rtire_tyre_create(const char* spec, const rtire_config* config, double dt_s,
                                         rtire_tyre** out_tyre, rtire_error* error);
/** Frees a tyre from rtire_tyre_create (NULL: nothing). Never call it on rtire_tyre_init's. */
RTIRE_API void rtire_tyre_destroy(rtire_tyre* tyre);

/** Number of built-in tyres and the name of the i-th (NULL past the end). */
RTIRE_API size_t rtire_builtin_count(void);
RTIRE_API const char* rtire_builtin_name(size_t i);

/** The law's name ("harty", "mf", "linear", ...) of a configured tyre; "none" otherwise. */
RTIRE_API const char* rtire_tyre_model_name(const rtire_tyre* tyre);
/** The configured tyre's geometry, nominal load and mounted side. RTIRE_NOT_CONFIGURED, or
 *  RTIRE_NULL_ARGUMENT for NULL. */
RTIRE_API rtire_status rtire_tyre_geometry(const rtire_tyre* tyre, rtire_geometry* out);
/** The loaded radius at which the runtime's vertical law carries Fz_N (N, finite, >= 0) on the
 *  flat road, at rest (no spin, camber or penetration rate): R0 minus the penetration that gives
 *  that load, solved by bisection to 1e-12 m. The wheel-centre height at which a wheel stepped by
 *  rtire_tyre_step carries Fz_N (examples/: at the nominal load of rtire_tyre_geometry).
 *  RTIRE_INVALID_ARGUMENT for a bad load or one the law does not reach within R0. Not for the loop:
 *  about 60 evaluations of the vertical law. */
RTIRE_API rtire_status rtire_tyre_loaded_radius(const rtire_tyre* tyre, double Fz_N, double* Rl_m);
/** The fixed step, s (0 for NULL). */
RTIRE_API double rtire_tyre_dt(const rtire_tyre* tyre);
/** Time of the state: accepted steps since reset times dt, s. */
RTIRE_API double rtire_tyre_time(const rtire_tyre* tyre);
/** Zero deflections, time 0, no held wrench. */
RTIRE_API rtire_status rtire_tyre_reset(rtire_tyre* tyre);

/** Wheel-level step: kinematics, load, transient slip, law. RT-safe. `out` is written whole. */
RTIRE_API rtire_step_result rtire_tyre_step(rtire_tyre* tyre, const rtire_wheel_input* in,
                                            rtire_output* out);
/** Slip-level step: load (given or from penetration), transient slip, law. RT-safe. */
RTIRE_API rtire_step_result rtire_tyre_step_slip(rtire_tyre* tyre, const rtire_slip_level_input* in,
                                                 rtire_output* out);
/** The law alone at one steady-state operating point (no state change). Inputs are sanitised
 *  (non-finite or absurd ones flagged in out->health). */
RTIRE_API rtire_status rtire_evaluate(const rtire_tyre* tyre, const rtire_slip_input* in,
                                      rtire_force_output* out);

/** Bytes of a state blob (the same for every tyre of this library version). */
RTIRE_API size_t rtire_tyre_state_size(void);
/** Writes the tyre's state into buf: versioned, size-prefixed, tagged with the tyre (a hash of
 *  its property text, its law, dt, when mounted on a side the side, and when the rigid ring runs
 *  the ring with the structure given) and checksummed. With the ring it holds the belt's states
 *  too (its displacements, rotations, rates and the patch deflections). */
RTIRE_API rtire_status rtire_tyre_get_state(const rtire_tyre* tyre, void* buf, size_t buf_size);
/** Restores a state from rtire_tyre_get_state of the same tyre (same text, law and dt). A blob
 *  of another version, tyre or size, or a corrupted one, is rejected and the tyre unchanged. */
RTIRE_API rtire_status rtire_tyre_set_state(rtire_tyre* tyre, const void* buf, size_t buf_size);

/* ---- roads (docs/roads.md, "The C ABI's roads") ----------------------------------------------- */

typedef struct rtire_road rtire_road;  /**< opaque; caller memory (init) or the heap (create) */

/** OpenCRG's border modes (rtire_grid.border_u, border_v): beyond the grid's first or last row
    (u) or long section (v). */
enum {
  RTIRE_BORDER_NONE = 0,       /**< no height: a step there is rejected */
  RTIRE_BORDER_ZERO = 1,       /**< height 0 */
  RTIRE_BORDER_KEEP_LAST = 2,  /**< the border's value continued (OpenCRG's default) */
  RTIRE_BORDER_REPEAT = 3,     /**< the grid repeated */
  RTIRE_BORDER_REFLECT = 4     /**< the grid mirrored */
};

/** A grid road in caller memory: heights on a straight reference line (OpenCRG's model, u along
    the line, v to its left), bilinear between the nodes. The heights stay the caller's: they must
    outlive the road and every step on it, unchanged while a tyre steps. */
typedef struct rtire_grid {
  const double* z_m;     /**< n_u * n_v heights, m, row by row: z_m[iu * n_v + iv] at
                              u = u_first_m + iu u_inc_m, v = v_first_m + iv v_inc_m; NaN for a
                              missing cell (a step whose contact touches it is rejected) */
  int32_t n_u;           /**< rows along the line (>= 2) */
  int32_t n_v;           /**< long sections across it (>= 2) */
  double u_first_m;      /**< u of row 0, m */
  double u_inc_m;        /**< row spacing, m (> 0) */
  double v_first_m;      /**< v of long section 0, the rightmost, m (v > 0 left of the line) */
  double v_inc_m;        /**< long-section spacing, m (> 0) */
  double x0_m;           /**< E x of the line at row 0, m */
  double y0_m;           /**< E y of the line at row 0, m */
  double heading_rad;    /**< the line's direction, from +x_E towards +y_E, rad */
  double mu_scale;       /**< friction scale (-), >= 0; 1 = the file's friction */
  int32_t border_u;      /**< RTIRE_BORDER_* beyond the first and last rows */
  int32_t border_v;      /**< RTIRE_BORDER_* beyond the outer long sections */
} rtire_grid;

/** A host's own road: height z_m (m, E), unit normal normal_E (E, up out of the road) and friction
    scale mu_scale (-) at (x_m, y_m) in E. Returns 0 when it filled them, any other value where it
    has no road. It must be pure (the same answer for the same point) for a run to replay, and
    it is called from the step (RTIRE_CONTACT_ENVELOPE: 3 rows (samples + 48) calls a step). An
    answer that is not finite, whose normal is not a unit vector (within 1e-3) pointing up, or a
    non-zero return rejects the step (held outputs, RTIRE_HEALTH_REJECTED). */
typedef int (*rtire_host_road_fn)(void* context, double x_m, double y_m, double* z_m, double normal_E[3],
                                  double* mu_scale);

/** Bytes and alignment of the caller memory one road needs (rtire_road_init_grid / _host). */
RTIRE_API size_t rtire_road_storage_size(void);
RTIRE_API size_t rtire_road_storage_align(void);

/** A grid road over the caller's heights, in caller memory, without the heap. The description
    is copied; the heights are not. RTIRE_INVALID_ARGUMENT with the field's name for a
    description out of its domain. */
RTIRE_API rtire_status rtire_road_init_grid(void* storage, size_t storage_size, const rtire_grid* grid,
                                            rtire_road** out_road, rtire_error* error);
/** A host road: `fn` and its `context` (passed back on every call), in caller memory. */
RTIRE_API rtire_status rtire_road_init_host(void* storage, size_t storage_size, rtire_host_road_fn fn,
                                            void* context, rtire_road** out_road, rtire_error* error);
/** A road from an OpenCRG file (LRFI, LDFI, KRBI, KDBI), evaluated as written or, with
    default_modifiers, with OpenCRG's default modifier set. It allocates (the file's heights);
    destroy with rtire_road_destroy. A bad file gives RTIRE_FILE_ERROR with its line and key in
    the message; nothing is loaded. */
RTIRE_API rtire_status rtire_road_create_crg(const char* path, bool default_modifiers, rtire_road** out_road,
                                             rtire_error* error);
/** Frees a road from rtire_road_create_crg (NULL: nothing); never one of the init functions.
    No tyre may still be attached to it. */
RTIRE_API void rtire_road_destroy(rtire_road* road);
/** The road at (x_m, y_m) in E: height (m), unit normal (E) and friction scale. RTIRE_NON_FINITE
    where it has no height (a NaN cell, a NONE border, a failing host). Not for the loop. */
RTIRE_API rtire_status rtire_road_query(const rtire_road* road, double x_m, double y_m, double* z_m,
                                        double normal_E[3], double* mu_scale);

/** Puts a tyre on a road with the tyre's contact (rtire_config.contact), for rtire_tyre_step_road;
    the road may be shared by any number of tyres and must outlive the steps. NULL detaches. Not
    for the loop: the envelope's tables are prepared here (about 10^6 instructions, no heap). */
RTIRE_API rtire_status rtire_tyre_attach_road(rtire_tyre* tyre, const rtire_road* road);

/** Wheel-level step on the attached road: the road sample under the wheel centre by the tyre's
    contact method replaces the input's road fields (road_given is not read), then as
    rtire_tyre_step. No road attached, no height under the wheel, a rejected host answer or a
    spin axis along the vertical: RTIRE_STEP_REJECTED_HELD (RTIRE_HEALTH_REJECTED with
    RTIRE_HEALTH_DEGENERATE_GEOMETRY), the state untouched. RT-safe, no heap. */
RTIRE_API rtire_step_result rtire_tyre_step_road(rtire_tyre* tyre, const rtire_wheel_input* in,
                                                 rtire_output* out);

#ifdef __cplusplus
}  /* extern "C" */
#endif

#endif /* RTIRE_RTIRE_H */
