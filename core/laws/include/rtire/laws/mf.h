// rtire: the Magic Formula tyre model, versions 5.2 (FITTYP 6, ADAMS 'PAC2002' / 'MF_05'),
// 6.1 (FITTYP 61) and 6.2 (FITTYP 62), steady state, evaluated the way MFeval 4.0 does
// (Besselink/Schmeitz/Pacejka 2010 "A" equations, Pacejka 2012 "4.E" equations, MFeval's
// TNO-matching choices). Equations: ../shared/specs/magic-formula.md; user docs and every
// deliberate difference from MFeval: docs/magic-formula.md.
//
// Axis system ISO-W (TYDEX W) at the contact point C: x forward, y left, z up; Fz >= 0.
// alpha > 0 gives Fy < 0 for a normal file (PKY1 < 0). All parameters are SI after Load.
#pragma once

#include <cstddef>
#include <cstdint>

#include "rtire/load_error.h"
#include "rtire/law.h"

namespace rtire::mf {

/// Which equation set a file uses.
enum class Version : std::uint8_t {
  kMf52 = 0,  ///< MF 5.2 / PAC2002 / MF_05 (FITTYP 5, 6, 21, 52 or the PROPERTY_FILE_FORMAT)
  kMf61,      ///< MF 6.1 (FITTYP 61): closed-form loaded radius
  kMf62,      ///< MF 6.2 (FITTYP 62): 6.2 vertical model, loaded radius by a fixed-cost Newton solve
};

/// MFeval's use-mode digits as switches. Default = MFeval useMode 111.
struct Options {
  /// Hundreds digit 1: apply the file's limits (FZMAX, KPU*, ALP*, CAM*, PRES*, the E <= 1 guards,
  /// FZMIN for Mz/Rl) and the low-speed model below VXLOW. 2 (false): neither.
  bool limits_and_low_speed = true;
  /// Tens digit 2: alpha* = tan(alpha) sgn(Vx), gamma* = sin(gamma) (book). 1 (false): alpha, gamma (TNO).
  bool alpha_star = false;
  /// Units digit 2: turn slip (MF 6.x only; ignored for MF 5.2, which has no turn-slip parameters).
  bool turn_slip = false;
  /// MFeval's low-speed model below VXLOW (slips and shifts scaled down towards V_x = 0), applied
  /// only together with limits_and_low_speed. The tyre runtime switches it off on its copy of
  /// the model: its contact-deflection states and low-speed damping replace it (runtime.md §5),
  /// and the file's limits stay on. Not part of the useMode.
  bool low_speed_model = true;
  /// false: uncombined forces and moments (the file's USE_MODE units digit 3; MFeval's useMode has
  /// no digit for it): F_x = F_x0, F_y = F_y0 (combined-slip weights G = 1, no kappa-induced
  /// F_y), M_z = M_z0 as MFeval's calculateMz0 defines it (-t0 F_y0(gamma = 0, no turn slip) +
  /// M_zr0, with t0 and M_zr0 of the pure slip angles, both times cos alpha', no s F_x term);
  /// M_x, M_y and the extras from those forces. true: combined slip (units digit 4 or 5).
  bool combined_slip = true;
};

/// Parses MFeval's three-digit useMode (111, 112, 121, 122, 211, 212, 221, 222). False if invalid.
bool OptionsFromUseMode(int use_mode, Options& out) noexcept;
/// The MFeval useMode of a set of options.
int UseModeOf(const Options& o) noexcept;

// Every parameter the model reads: X(key, dimension, default). The field name is the .tir key;
// the value is SI after Load (dimension below; "-" = dimensionless). Defaults are those of
// MFeval 4.0's readTIR (the book's 205/60R15 tyre) so that a file that omits a key is evaluated as
// MFeval evaluates it; Load warns for each omitted force/moment coefficient of the file's version.
#define RTIRE_MF_PARAMS(X)                                                        \
  /* [MODEL] */                                                                   \
  X(LONGVL, kSpeed, 16.7)          /* reference speed V0, m/s */                  \
  X(VXLOW, kSpeed, 1.0)            /* low-speed threshold, m/s */                 \
  /* [DIMENSION] */                                                               \
  X(UNLOADED_RADIUS, kLength, 0.3135) /* R0, m */                                 \
  X(WIDTH, kLength, 0.205)         /* m */                                        \
  X(ASPECT_RATIO, kNone, 0.6)      /* - */                                        \
  X(RIM_RADIUS, kLength, 0.1905)   /* m */                                        \
  X(RIM_WIDTH, kLength, 0.152)     /* m */                                        \
  /* [OPERATING_CONDITIONS] */                                                    \
  X(INFLPRES, kPressure, 220000.0) /* default operating pressure, Pa */           \
  X(NOMPRES, kPressure, 220000.0)  /* reference pressure p0, Pa */                \
  /* [VERTICAL] */                                                                \
  X(FNOMIN, kForce, 4000.0)        /* nominal load Fz0, N */                      \
  X(VERTICAL_STIFFNESS, kForcePerLength, 200000.0) /* Cz0, N/m */                 \
  X(VERTICAL_DAMPING, kForceTimePerLength, 50.0)   /* N s/m */                    \
  X(BREFF, kNone, 8.4)                                                            \
  X(DREFF, kNone, 0.27)                                                           \
  X(FREFF, kNone, 0.07)                                                           \
  X(Q_RE0, kNone, 1.0)                                                            \
  X(Q_V1, kNone, 0.0)                                                             \
  X(Q_V2, kNone, 0.0)                                                             \
  X(Q_FZ2, kNone, 1.0e-4)                                                         \
  X(Q_FCX, kNone, 0.0)                                                            \
  X(Q_FCY, kNone, 0.0)                                                            \
  X(PFZ1, kNone, 0.0)                                                             \
  X(Q_FCY2, kNone, 0.0)                                                           \
  X(Q_CAM1, kInvLength, 0.0)       /* 1/m */                                      \
  X(Q_CAM2, kInvLength2, 0.0)      /* 1/m^2 */                                    \
  X(Q_CAM3, kNone, 0.0)                                                           \
  X(Q_FYS1, kForce, 0.0)           /* N (per rad of camber) */                    \
  X(Q_FYS2, kForce, 0.0)                                                          \
  X(Q_FYS3, kForce, 0.0)                                                          \
  X(BOTTOM_OFFST, kLength, 0.01)   /* m */                                        \
  X(BOTTOM_STIFF, kForcePerLength, 2000000.0) /* N/m (not used by MFeval 4.0) */  \
  /* [STRUCTURAL] */                                                              \
  X(LONGITUDINAL_STIFFNESS, kForcePerLength, 300000.0) /* N/m */                  \
  X(LATERAL_STIFFNESS, kForcePerLength, 100000.0)      /* N/m */                  \
  X(PCFX1, kNone, 0.0) X(PCFX2, kNone, 0.0) X(PCFX3, kNone, 0.0)                  \
  X(PCFY1, kNone, 0.0) X(PCFY2, kNone, 0.0) X(PCFY3, kNone, 0.0)                  \
  /* the rigid ring (docs/comfort.md; defaults: MFeval's placeholders) */        \
  X(YAW_STIFFNESS, kTorquePerAngle, 5000.0) /* total yaw stiffness, N m/rad */    \
  X(FREQ_LONG, kFrequency, 80.0)   /* fore-aft and vertical free-ring mode, Hz */ \
  X(FREQ_LAT, kFrequency, 40.0)    /* lateral free-ring mode, Hz */              \
  X(FREQ_YAW, kFrequency, 50.0)    /* yaw (and camber) free-ring mode, Hz */     \
  X(FREQ_WINDUP, kFrequency, 70.0) /* wind-up free-ring mode, Hz */              \
  X(DAMP_LONG, kNone, 0.04)        /* damping ratios of those modes, in [0, 1] */ \
  X(DAMP_LAT, kNone, 0.04) X(DAMP_YAW, kNone, 0.04) X(DAMP_WINDUP, kNone, 0.04)   \
  X(DAMP_RESIDUAL, kTime, 0.002)   /* residual damping / residual stiffness, s */ \
  X(DAMP_VLOW, kTime, 0.001)       /* patch low-speed damping / residual stiffness, s */ \
  /* [CONTACT_PATCH] */                                                           \
  X(Q_RA1, kNone, 0.5) X(Q_RA2, kNone, 1.0) X(Q_RB1, kNone, 1.0) X(Q_RB2, kNone, -1.0) \
  X(Q_A1, kNone, 0.0) X(Q_A2, kNone, 0.0)   /* MF 5.2 contact length */           \
  /* ranges */                                                                    \
  X(PRESMIN, kPressure, 10000.0) X(PRESMAX, kPressure, 1000000.0)                 \
  X(FZMIN, kForce, 100.0) X(FZMAX, kForce, 10000.0)                               \
  X(KPUMIN, kNone, -1.5) X(KPUMAX, kNone, 1.5)                                    \
  X(ALPMIN, kAngle, -1.5) X(ALPMAX, kAngle, 1.5)                                  \
  X(CAMMIN, kAngle, -0.175) X(CAMMAX, kAngle, 0.175)                              \
  /* [SCALING_COEFFICIENTS] */                                                    \
  X(LFZO, kNone, 1.0) X(LCX, kNone, 1.0) X(LMUX, kNone, 1.0) X(LEX, kNone, 1.0)    \
  X(LKX, kNone, 1.0) X(LHX, kNone, 1.0) X(LVX, kNone, 1.0) X(LCY, kNone, 1.0)      \
  X(LMUY, kNone, 1.0) X(LEY, kNone, 1.0) X(LKY, kNone, 1.0) X(LHY, kNone, 1.0)     \
  X(LVY, kNone, 1.0) X(LTR, kNone, 1.0) X(LRES, kNone, 1.0) X(LXAL, kNone, 1.0)    \
  X(LYKA, kNone, 1.0) X(LVYKA, kNone, 1.0) X(LS, kNone, 1.0) X(LKYC, kNone, 1.0)   \
  X(LKZC, kNone, 1.0) X(LVMX, kNone, 1.0) X(LMX, kNone, 1.0) X(LMY, kNone, 1.0)    \
  X(LMP, kNone, 1.0) X(LSGKP, kNone, 1.0) X(LSGAL, kNone, 1.0)                    \
  /* [LONGITUDINAL_COEFFICIENTS] */                                               \
  X(PCX1, kNone, 1.65) X(PDX1, kNone, 1.3) X(PDX2, kNone, -0.15) X(PDX3, kNone, 0.0) \
  X(PEX1, kNone, 0.0) X(PEX2, kNone, 0.0) X(PEX3, kNone, 0.0) X(PEX4, kNone, 0.0)  \
  X(PKX1, kNone, 20.0) X(PKX2, kNone, 0.0) X(PKX3, kNone, 0.0)                    \
  X(PHX1, kNone, 0.0) X(PHX2, kNone, 0.0) X(PVX1, kNone, 0.0) X(PVX2, kNone, 0.0)  \
  X(PPX1, kNone, 0.0) X(PPX2, kNone, 0.0) X(PPX3, kNone, 0.0) X(PPX4, kNone, 0.0)  \
  X(RBX1, kNone, 20.0) X(RBX2, kNone, 15.0) X(RBX3, kNone, 0.0) X(RCX1, kNone, 1.0) \
  X(REX1, kNone, 0.0) X(REX2, kNone, 0.0) X(RHX1, kNone, 0.0)                     \
  X(PTX1, kNone, 0.0) X(PTX2, kNone, 0.0) X(PTX3, kNone, 0.0) /* MF 5.2 */        \
  /* [OVERTURNING_COEFFICIENTS] */                                                \
  X(QSX1, kNone, 0.0) X(QSX2, kNone, 0.0) X(QSX3, kNone, 0.0) X(QSX4, kNone, 5.0)  \
  X(QSX5, kNone, 1.0) X(QSX6, kNone, 10.0) X(QSX7, kNone, 0.0) X(QSX8, kNone, 0.0) \
  X(QSX9, kNone, 0.4) X(QSX10, kNone, 0.0) X(QSX11, kNone, 5.0) X(QSX12, kNone, 0.0) \
  X(QSX13, kNone, 0.0) X(QSX14, kNone, 0.0) X(PPMX1, kNone, 0.0)                  \
  /* [LATERAL_COEFFICIENTS] */                                                    \
  X(PCY1, kNone, 1.3) X(PDY1, kNone, 1.1) X(PDY2, kNone, -0.15) X(PDY3, kNone, 0.0) \
  X(PEY1, kNone, 0.0) X(PEY2, kNone, 0.0) X(PEY3, kNone, 0.0) X(PEY4, kNone, 0.0)  \
  X(PEY5, kNone, 0.0) X(PKY1, kNone, -20.0) X(PKY2, kNone, 1.0) X(PKY3, kNone, 0.0) \
  X(PKY4, kNone, 2.0) X(PKY5, kNone, 0.0) X(PKY6, kNone, -1.0) X(PKY7, kNone, 0.0) \
  X(PHY1, kNone, 0.0) X(PHY2, kNone, 0.0) X(PHY3, kNone, 0.0) /* PHY3: MF 5.2 */  \
  X(PVY1, kNone, 0.0) X(PVY2, kNone, 0.0) X(PVY3, kNone, 0.0) X(PVY4, kNone, 0.0)  \
  X(PPY1, kNone, 0.0) X(PPY2, kNone, 0.0) X(PPY3, kNone, 0.0) X(PPY4, kNone, 0.0)  \
  X(PPY5, kNone, 0.0) X(RBY1, kNone, 10.0) X(RBY2, kNone, 10.0) X(RBY3, kNone, 0.0) \
  X(RBY4, kNone, 0.0) X(RCY1, kNone, 1.0) X(REY1, kNone, 0.0) X(REY2, kNone, 0.0)  \
  X(RHY1, kNone, 0.0) X(RHY2, kNone, 0.0) X(RVY1, kNone, 0.0) X(RVY2, kNone, 0.0)  \
  X(RVY3, kNone, 0.0) X(RVY4, kNone, 20.0) X(RVY5, kNone, 2.0) X(RVY6, kNone, 10.0) \
  X(PTY1, kNone, 0.0) X(PTY2, kNone, 0.0) /* MF 5.2 */                            \
  /* [ROLLING_COEFFICIENTS] */                                                    \
  X(QSY1, kNone, 0.01) X(QSY2, kNone, 0.0) X(QSY3, kNone, 4.0e-4) X(QSY4, kNone, 4.0e-5) \
  X(QSY5, kNone, 0.0) X(QSY6, kNone, 0.0) X(QSY7, kNone, 0.85) X(QSY8, kNone, -0.4) \
  /* [ALIGNING_COEFFICIENTS] */                                                   \
  X(QBZ1, kNone, 10.0) X(QBZ2, kNone, 0.0) X(QBZ3, kNone, 0.0) X(QBZ4, kNone, 0.0) \
  X(QBZ5, kNone, 0.0) X(QBZ9, kNone, 10.0) X(QBZ10, kNone, 0.0) X(QCZ1, kNone, 1.1) \
  X(QDZ1, kNone, 0.12) X(QDZ2, kNone, 0.0) X(QDZ3, kNone, 0.0) X(QDZ4, kNone, 0.0) \
  X(QDZ6, kNone, 0.0) X(QDZ7, kNone, 0.0) X(QDZ8, kNone, -0.05) X(QDZ9, kNone, 0.0) \
  X(QDZ10, kNone, 0.0) X(QDZ11, kNone, 0.0) X(QEZ1, kNone, 0.0) X(QEZ2, kNone, 0.0) \
  X(QEZ3, kNone, 0.0) X(QEZ4, kNone, 0.0) X(QEZ5, kNone, 0.0) X(QHZ1, kNone, 0.0)  \
  X(QHZ2, kNone, 0.0) X(QHZ3, kNone, 0.0) X(QHZ4, kNone, 0.0) X(PPZ1, kNone, 0.0)  \
  X(PPZ2, kNone, 0.0) X(SSZ1, kNone, 0.0) X(SSZ2, kNone, 0.0) X(SSZ3, kNone, 0.0)  \
  X(SSZ4, kNone, 0.0)                                                             \
  /* [TURNSLIP_COEFFICIENTS] */                                                   \
  X(PDXP1, kNone, 0.4) X(PDXP2, kNone, 0.0) X(PDXP3, kNone, 0.0) X(PKYP1, kNone, 1.0) \
  X(PDYP1, kNone, 0.4) X(PDYP2, kNone, 0.0) X(PDYP3, kNone, 0.0) X(PDYP4, kNone, 0.0) \
  X(PHYP1, kNone, 1.0) X(PHYP2, kNone, 0.15) X(PHYP3, kNone, 0.0) X(PHYP4, kNone, -4.0) \
  X(PECP1, kNone, 0.5) X(PECP2, kNone, 0.0) X(QDTP1, kNone, 10.0) X(QCRP1, kNone, 0.2) \
  X(QCRP2, kNone, 0.1) X(QBRP1, kNone, 0.1) X(QDRP1, kNone, 1.0)

// The [INERTIA] keys, read from that block only ([UNITS] has a MASS key too): X(key, dim, def),
// as RTIRE_MF_PARAMS. Defaults: MFeval's placeholders.
#define RTIRE_MF_INERTIA_PARAMS(X)                                                \
  X(MASS, kMass, 9.3)              /* tyre mass, kg */                            \
  X(IXX, kInertia, 0.391)          /* tyre diametral moment of inertia, kg m^2 */ \
  X(IYY, kInertia, 0.736)          /* tyre polar moment of inertia, kg m^2 */     \
  X(BELT_MASS, kMass, 7.0)         /* belt (ring) mass m_b, kg */                 \
  X(BELT_IXX, kInertia, 0.34)      /* belt diametral inertia (yaw, camber), kg m^2 */ \
  X(BELT_IYY, kInertia, 0.6)       /* belt polar inertia (wind-up), kg m^2 */

/// Tyre side of a mounting (for TYRESIDE mirroring at load).
enum class Side : std::uint8_t { kAsFile = 0, kLeft, kRight };

/// The inflation-pressure factors of the MF 6.x equations at one pressure (all 1 at NOMPRES; the
/// MF 5.2 coefficients they use are 0, so they are 1 there too). Params::at_inflpres holds them
/// at INFLPRES, the pressure of every call that gives none.
struct PressureFactors {
  Real dpi = 0;       ///< (p - NOMPRES)/NOMPRES (-)
  Real mux = 1;       ///< 1 + PPX3 dpi + PPX4 dpi^2
  Real Kxk = 1;       ///< 1 + PPX1 dpi + PPX2 dpi^2
  Real Kya = 1;       ///< 1 + PPY1 dpi
  Real Kya_load = 1;  ///< 1 + PPY2 dpi
  Real muy = 1;       ///< 1 + PPY3 dpi + PPY4 dpi^2
  Real Kyg = 1;       ///< 1 + PPY5 dpi
  Real Dt = 1;        ///< 1 - PPZ1 dpi
  Real Dr = 1;        ///< 1 + PPZ2 dpi
  Real Mx = 1;        ///< 1 + PPMX1 dpi
  Real Cz = 1;        ///< 1 + PFZ1 dpi (vertical stiffness)
  Real Cx = 1;        ///< 1 + PCFX3 dpi
  Real Cy = 1;        ///< 1 + PCFY3 dpi
  Real My = 1;        ///< (p/NOMPRES)^QSY8 (exactly 1 at dpi = 0)
  /// FNOMIN/(VERTICAL_STIFFNESS Cz), m: the deflection scale of the effective rolling radius
  /// (MFeval calculateRe), formed here so that the call does not divide again.
  Real Re_defl_m = 0;
  Real NCz_Npm = 0;    ///< VERTICAL_STIFFNESS Cz, N/m: the contact patch's vertical stiffness
  Real NCz_R0_N = 0;   ///< NCz_Npm R0, N: the contact patch's load scale
};

/// Effective SI parameters: the file's keys (SI after Load) and how it was read.
struct Params {
#define RTIRE_MF_FIELD(name, dim, def) Real name = Real(def);
  RTIRE_MF_PARAMS(RTIRE_MF_FIELD)
  RTIRE_MF_INERTIA_PARAMS(RTIRE_MF_FIELD)
#undef RTIRE_MF_FIELD
  Version version = Version::kMf61;
  Options options{};             ///< use mode used by Evaluate(params, in) (default 111)
  Side file_side = Side::kLeft;  ///< TYRESIDE of the file (LEFT if absent/unknown)
  bool mirrored = false;         ///< asymmetric coefficients mirrored (at load, or by Mount)
  std::int32_t fittyp = 61;      ///< FITTYP as read (or implied by PROPERTY_FILE_FORMAT)
  /// USE_MODE of the file: its units digit set `options`, its tens digit 3 selects the rigid
  /// ring in the runtime (RigidRingSelected), its hundreds digit (contact) is informative.
  std::int32_t use_mode_file = 4;
};

/// Every field of Params, in order: the model blob's layout hash (rtire/layout_hash.h). The keys
/// come from RTIRE_MF_PARAMS (RTIRE_MF_KEY_FIELD), the other fields follow.
#define RTIRE_MF_KEY_FIELD(name, dim, def) RTIRE_LAYOUT_FIELD(name)
#define RTIRE_MF_FIELDS(X)                                                                \
  RTIRE_MF_PARAMS(RTIRE_MF_KEY_FIELD)                                                     \
  RTIRE_MF_INERTIA_PARAMS(RTIRE_MF_KEY_FIELD)                                             \
  X(version) X(options.limits_and_low_speed) X(options.alpha_star) X(options.turn_slip)   \
  X(options.low_speed_model) X(options.combined_slip) X(file_side) X(mirrored) X(fittyp)  \
  X(use_mode_file)
RTIRE_PARAMS_LAYOUT(RTIRE_MF_FIELDS)

/// The parameters with the values the law derives from them once (rtire/law.h, "Prepared"):
/// what a Model holds and Evaluate reads. Made by Prepare, so the two cannot disagree.
struct Prepared : Params {
  Real Q_FZ1 = 0;        ///< sqrt((Cz0 R0/Fz0)^2 - 4 Q_FZ2) (-), not a file key
  Real Fz0_prime_N = 0;  ///< LFZO * FNOMIN, N
  Real Q_A1_eff = 0;     ///< MF 5.2 contact length coefficients after MFeval's empirical default
  Real Q_A2_eff = 0;
  Real peak_x = 0;       ///< tan(pi/(2 Cx)) (> 0 when Cx > 1, else 0): peak-slip estimate B kappa_peak
  Real peak_y = 0;       ///< tan(pi/(2 Cy)), same for alpha
  bool pky4_is_two = false;  ///< PKY4 == 2: sin(PKY4 atan x) = 2x/(1 + x^2) (no library calls)
  // Products of parameters every evaluation uses (Prepare), so that the per-call path does not
  // form them again:
  Real re_a_m = 0;       ///< R0 Q_RE0, m: R_omega = re_a + re_b omega^2
  Real re_b_m = 0;       ///< R0 Q_V1 (R0/V0)^2, m s^2
  Real Cx = 0, Cy = 0;   ///< PCX1 LCX, PCY1 LCY (-)
  Real Kx1 = 0, Kx2 = 0;  ///< PKX1 LKX, PKX2 LKX (-)
  Real SHx1 = 0, SHx2 = 0;  ///< PHX1 LHX, PHX2 LHX (-)
  Real SVx1 = 0, SVx2 = 0;  ///< PVX1 LVX, PVX2 LVX (-)
  Real Kya1_N = 0;       ///< PKY1 Fz0' LKY, N (per rad)
  Real Dt_scale_mpN = 0;  ///< (R0/Fz0') LTR, m/N
  Real Mx_scale_m = 0;   ///< R0 LMX, m
  Real My_scale_Nm = 0;  ///< -R0 Fz0 LMY (MF 6.x), N m
  Real s_scale_m = 0;    ///< R0 LS, m
  Real Mx_offset = 0;    ///< QSX1 LVMX (-): the constant term of M_x/(R0 Fz LMX)
  Real Br_mu_scale = 0;  ///< QBZ9 LKY (-): B_r's first term before the division by lambda*_muy
  Real Ex_kappa_pos = 1;  ///< 1 - PEX4: E_x's asymmetry factor (1 - PEX4 sgn kappa_x) for kappa_x > 0
  Real Ex_kappa_neg = 1;  ///< 1 + PEX4: the same for kappa_x < 0 (1 at kappa_x = 0)
  Real Fz_speed_s = 0;   ///< Q_V2 (R0/V0), s: the vertical law's speed term per rad/s of |omega|
  Real Rl_force_floor_N = 0;  ///< 1e-3 FNOMIN, N: floor of the MF 6.1 loaded radius' force factor
  Real Q_FZ1_sq = 0;     ///< Q_FZ1^2 (-): the MF 6.1 deflection's quadratic, B^2
  Real Q_FZ2_x4 = 0;     ///< 4 Q_FZ2 (-): 4 A of the same quadratic
  Real Q_FZ2_x2 = 0;     ///< 2 Q_FZ2 (-): 2 A, its root's denominator
  Real rim_bottom_m = 0;  ///< RIM_RADIUS + BOTTOM_OFFST, m: the contact patch's bottoming radius
  Real bottom_defl_m = 0;  ///< R0 - RIM_RADIUS - BOTTOM_OFFST, m: the deflection at bottoming
  // Coefficients that are exactly 0 in the file, found once (Prepare) instead of testing the
  // parameter on every call. Where a flag is set, Evaluate skips a term that is then exactly 0
  // (or a factor exactly 1), so the results are bit-identical to evaluating it. false = evaluate
  // the term (right for any value: the defaults).
  bool no_PKX3 = false;        ///< PKX3 == 0: exp(PKX3 dfz) = 1 in K_xk (no library call)
  bool no_PKY5 = false;        ///< PKY5 == 0: K_ya's atan argument does not depend on gamma*
  bool no_SHyk = false;        ///< RHY1 == RHY2 == 0: S_Hyk = 0, so G_yk0 = cos(C atan 0) = 1
  bool no_SHxa = false;        ///< RHX1 == 0: S_Hxa = 0, so G_xa0 = 1
  bool no_ply_steer = false;   ///< RVY1 == RVY2 == RVY3 == 0: the kappa-induced S_Vyk is 0
  bool no_Mx_mixed = false;    ///< QSX4 == 0: no cos(QSX5 atan(.)) sin(.) term in M_x
  bool no_Mx_load = false;     ///< QSX10 == 0: no QSX10 atan(QSX11 Fz/Fz0) gamma term in M_x
  bool no_Q_FCY2 = false;      ///< Q_FCY2 == 0: (rho/R0)^Q_FCY2 = 1 in the MF 6.2 vertical law
  bool no_Q_FCX = false;       ///< Q_FCX == 0: no F_x term in the loaded radius' force factor
  bool no_Q_FCY = false;       ///< Q_FCY == 0: no F_y term there
  PressureFactors at_inflpres{};  ///< the pressure factors at INFLPRES
};

/// True when the file's USE_MODE tens digit is 3 (MF-Swift: rigid ring dynamics).
inline bool RigidRingSelected(const Params& p) noexcept { return (p.use_mode_file / 10) % 10 == 3; }

/// The pressure factors at p_pa (Pa, > 0; not clipped here).
PressureFactors PressureFactorsAt(const Params& p, Real p_pa) noexcept;

/// Mounts the tyre on `side` of a vehicle, as ADAMS does with TYRESIDE: when the side differs
/// from the file's TYRESIDE the asymmetric coefficients are mirrored (y -> -y, the same list as
/// LoadOptions::mount_side), when it is the file's side (or kAsFile) they are as in the file.
/// Idempotent and reversible (a second Mount on the other side restores the first). False, p
/// unchanged, when the file has no side (TYRESIDE 'UNKNOWN', 'SYMMETRIC').
bool Mount(Params& p, Side side) noexcept;
/// The same on prepared parameters, prepared again when mirrored.
bool Mount(Prepared& p, Side side) noexcept;
/// The side the parameters describe now: the file's TYRESIDE, or the other one when mirrored;
/// kAsFile when the file has no side.
Side MountedSide(const Params& p) noexcept;

/// What its reader (rtire/law_load.h Load) can be asked beyond reading.
struct LoadOptions {
  /// Mount side. If it differs from the file's TYRESIDE, the asymmetric coefficients are
  /// mirrored (y -> -y; list in docs/magic-formula.md). kAsFile: no mirroring (MFeval).
  Side mount_side = Side::kAsFile;
  Options options{};  ///< stored in Params::options; USE_MODE units digit 5 turns turn_slip on
  /// false: skip Validate, so that a file with invalid values can still be read for
  /// CheckCoefficients (`rtire tir check`). Never evaluate such parameters.
  bool validate = true;
};

/// Validates parameters: finite, R0, FNOMIN, LFZO, VERTICAL_STIFFNESS, NOMPRES, LONGVL, WIDTH > 0,
/// (Cz0 R0/Fz0)^2 > 4 Q_FZ2, ordered ranges, VXLOW > 0. Sets err.key. Does not judge the curve
/// coefficients: that is CheckCoefficients.
Status Validate(const Params& p, LoadError& err) noexcept;

/// p with its derived values (Q_FZ1, Fz0', the parameter products and zero-coefficient flags
/// Evaluate uses, the pressure factors at INFLPRES, MF 5.2 contact-length defaults). MakeModel
/// and LoadModel call it; prepare again after editing parameters (Evaluate reads the derived
/// values, not the keys they come from). PrepareInPlace derives them in p itself (MakeModel,
/// LoadModel, the model blob, Prepare(Model&), Mount): the rest of p's bytes stay as they are;
/// Prepare returns a Prepared holding p, derived by PrepareInPlace.
void PrepareInPlace(Prepared& p) noexcept;
[[nodiscard]] Prepared Prepare(const Params& p) noexcept;

/// Steady-state combined slip with p.options. Inputs: in.Fz_N, kappa, alpha_rad, gamma_rad,
/// phit_1pm, vx_mps, p_pa (<= 0: INFLPRES), omega_radps if omega_given (else omega is estimated
/// as MFeval does, from Vx(1+kappa)/Re). kappa is the ISO slip (model.h); MFeval's
/// running-direction slip is sign(vx) kappa, formed here. The slips used are the transient ones, in.kappa_t and
/// in.alpha_t_rad (equal to kappa/alpha_rad after MakeSteadyState); in.mu_road scales LMUX/LMUY.
ForceOutput Evaluate(const Prepared& p, const SlipInput& in) noexcept;
ForceOutput Evaluate(const Prepared& p, const SlipInput& in, const Options& opt,
                     Outputs outputs = Outputs::kAll) noexcept;
/// The same with p.options (the registry's form).
inline ForceOutput Evaluate(const Prepared& p, const SlipInput& in, Outputs outputs) noexcept {
  return Evaluate(p, in, p.options, outputs);
}

/// The geometry and vertical properties the runtime needs (model.h ModelGeometry).
ModelGeometry Geometry(const Prepared& p) noexcept;

/// The runtime's zero-slip properties (R_e, K_xk, K_ya, sigma_x, sigma_y, saturation slips) as
/// Evaluate(p, zero-slip input, opt) reports them in its extras, without the forces. The point is
/// sanitised (models.h ZeroSlipProperties); omega is taken as given.
RuntimeProperties ZeroSlipProperties(const Prepared& p, const ZeroSlipPoint& z, const Options& opt) noexcept;
/// The same with p.options, after sanitising z's camber, speed, spin and pressure as
/// SanitizeSlipInput would (the registry's form; the load and friction come sanitised).
RuntimeProperties ZeroSlipProperties(const Prepared& p, const ZeroSlipPoint& z) noexcept;

/// MF vertical law (6.1 polynomial, or the 6.2 model with camber) from a deflection pen_m (> 0 in
/// contact) plus VERTICAL_DAMPING * pen_rate; lateral/longitudinal force terms taken as 0.
/// in supplies gamma, omega (if given) and pressure. N, >= 0.
Real VerticalForce(const Prepared& p, Real pen_m, Real pen_rate_mps, const SlipInput& in) noexcept;

/// Loaded radius from Fz (MF 6.1 closed form; 6.2/5.2 with a fixed 5-step Newton solve), the
/// radius part of Evaluate on its own. Fx, Fy: the call's forces. Returns Rl and sets rho
/// (deflection, m).
Real LoadedRadius(const Prepared& p, Real Fz_N, Real Fx_N, Real Fy_N, Real gamma_rad,
                  Real omega_radps, Real dpi, Real R_omega_m, Real& rho_m) noexcept;

/// Free-spinning radius R_omega = R0 (Q_RE0 + Q_V1 (omega R0/V0)^2), m.
Real FreeRadius(const Prepared& p, Real omega_radps) noexcept;

/// The vertical law the loaded radius inverts: Fz(Rl) of MF 6.1 (polynomial) or MF 6.2 (with
/// camber and Fy terms; also used for MF 5.2 files, as MFeval does), N. dpi = (p - NOMPRES)/NOMPRES.
Real LoadFromRadius(const Prepared& p, Real Rl_m, Real gamma_rad, Real omega_radps, Real dpi, Real Fx_N,
                    Real Fy_N) noexcept;

// ---------------------------------------------------------------------------------------------
// Coefficient check (in the spirit of MFeval's coefficientCheck): the curve coefficients that
// must keep a sign or a bound are evaluated on a fixed grid over the file's ranges.

enum class Check : std::uint8_t {
  kCxPositive = 0,  ///< Cx = PCX1 LCX > 0
  kDxPositive,      ///< Dx = mux Fz > 0 over FZMIN..FZMAX, CAMMIN..CAMMAX, PRESMIN..PRESMAX
  kExAtMostOne,     ///< Ex <= 1 over loads and both signs of kappa
  kKxkPositive,     ///< Kxk > 0
  kCyPositive,      ///< Cy = PCY1 LCY > 0
  kDyPositive,      ///< Dy = muy Fz > 0
  kEyAtMostOne,     ///< Ey <= 1 over loads, cambers, both signs of alpha
  kKyaNegative,     ///< Kya < 0 (ISO: alpha > 0 gives Fy < 0)
  kBtPositive,      ///< Bt > 0
  kCtPositive,      ///< Ct = QCZ1 > 0
  kEtAtMostOne,     ///< Et <= 1 over loads, cambers, slip angles
  kGxaPositive,     ///< combined weighting Gxa > 0 over the alpha range
  kGykPositive,     ///< combined weighting Gyk > 0 over the kappa range
  kExaAtMostOne,    ///< Exa = REX1 + REX2 dfz <= 1
  kEykAtMostOne,    ///< Eyk = REY1 + REY2 dfz <= 1
  kCount
};

/// Name of a check ("Cx>0", ...), static storage.
const char* CheckName(Check c) noexcept;
/// What one sample of a check is, i.e. the grid it is evaluated on ("loads x pressures x
/// cambers", ...), static storage. Finding::failures and Finding::checked count these samples.
const char* CheckDomain(Check c) noexcept;

/// One failed check: the worst value found and where (SI).
struct Finding {
  Check check = Check::kCxPositive;
  Real worst = 0;       ///< worst value of the checked quantity
  Real Fz_N = 0;        ///< where it was found
  Real kappa = 0;
  Real alpha_rad = 0;
  Real gamma_rad = 0;
  Real p_pa = 0;
  std::uint32_t failures = 0;  ///< samples of this check that failed (<= checked)
  std::uint32_t checked = 0;   ///< samples of this check evaluated (its grid: CheckDomain)
};

/// Fixed-capacity report: at most one finding per Check.
struct CheckReport {
  static constexpr std::size_t kMaxFindings = static_cast<std::size_t>(Check::kCount);
  Finding findings[kMaxFindings]{};
  std::size_t count = 0;
  /// Operating points (load, pressure, camber) of the grid. Each check samples its own subset or
  /// refinement of them (Finding::checked, CheckDomain), so compare a finding's failures with
  /// its own `checked`, not with this.
  std::uint32_t points = 0;
  bool ok() const noexcept { return count == 0; }
};

/// Bit of a check in a CheckCoefficients mask.
constexpr std::uint32_t CheckBit(Check c) noexcept { return std::uint32_t{1} << static_cast<unsigned>(c); }
/// Every check.
constexpr std::uint32_t kAllChecks = (std::uint32_t{1} << static_cast<unsigned>(Check::kCount)) - 1;

/// Evaluates the checks on a fixed grid (11 loads, 5 pressures, 9 cambers, 21 slips) over the
/// ranges in p (FZMIN..FZMAX, PRESMIN..PRESMAX, CAMMIN..CAMMAX, ALPMIN..ALPMAX, KPUMIN..KPUMAX).
/// `checks`: a mask of CheckBit, the checks to evaluate (the others are skipped and not
/// reported). Pure; no allocation; bounded cost. Returns kOk when all pass, kInvalidParameter
/// when some fail.
Status CheckCoefficients(const Params& p, CheckReport& report, std::uint32_t checks = kAllChecks) noexcept;

/// The law's physical facts the rig checks (rtire/law.h LawTraits).
constexpr LawTraits Traits(const Params&) noexcept {
  // The MF's trail follows the running direction (cos alpha' < 0 in reverse, MFeval): M_z is
  // kept. A file's shifts and PEY3/QEZ4 make the law itself asymmetric between the running
  // directions; the rig measures that on the law. Its combined slip is not an ellipse: the
  // weighting functions scale the pure-slip forces.
  LawTraits t;
  t.mz_mirror_sign = 1;
  t.mz_why = "the MF's trail follows the running direction (MFeval's cos alpha'): M_z kept";
  t.bound = FrictionBound::kWeighting;
  t.flags_saturation = false;
  return t;
}

}  // namespace rtire::mf
