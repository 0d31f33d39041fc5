// The vehicle figures of docs/vehicle.md against references of the tests' own, written here from
// the numbers of the built-in vehicle and tyre files (read by key from their text), never from
// the tool's own references (QuarterCarTransfer, Linearise, HandCalcAccelerate, MuTable):
// - the quarter car's 2-DoF transfer functions from m_s, m_u, k_s, c_s and the tyre's k_t, c_t;
// - the single-track's steady cornering: K = m/L (b/C_f - a/C_r) and r/delta = V/(L + K V^2) with
//   the MF 6.1 cornering stiffness K_ya(F_z) of mf61_car at the static axle loads;
// - the low-speed kinematic turn r = V tan(delta) / L;
// - seed 004 §2's grip-limited acceleration (weight transfer, aero, drag, rolling resistance)
//   with the MF 6.1 peak friction mu_x(F_z) and rolling resistance M_y(F_z, V) of the file.
// Each manoeuvre runs through RunManoeuvre; the figures are computed here from its rows.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "rtire/builtin_tyres.h"
#include "rtire/tir.h"
#include "rtire/tyre_source.h"
#include "vehicle/drive.h"
#include "vehicle/vehicle.h"

namespace rtire::vehicle {
namespace {

constexpr double kGravity_mps2 = 9.80665;
constexpr double kPi = 3.14159265358979323846;

// The numbers of one built-in file (SI in every built-in file's [UNITS]), read by key.
class FileNumbers {
 public:
  explicit FileNumbers(const char* text) : doc_(std::make_unique<tir::Document>()) {
    EXPECT_EQ(doc_->Parse(text).status, Status::kOk);
  }
  double operator()(const char* key) const {
    const tir::Entry* e = doc_->Find("", key);
    EXPECT_TRUE(e != nullptr && e->kind == tir::ValueKind::kNumber) << key;
    return e != nullptr ? e->number : std::nan("");
  }
  std::string Text(const char* key) const {
    const tir::Entry* e = doc_->Find("", key);
    EXPECT_TRUE(e != nullptr) << key;
    return e != nullptr ? std::string(e->text) : std::string();
  }

 private:
  std::unique_ptr<tir::Document> doc_;
};

const char* BuiltinTyreText(const char* name) {
  for (std::size_t k = 0; k < kBuiltinTyreCount; ++k)
    if (std::strcmp(kBuiltinTyres[k].name, name) == 0) return kBuiltinTyres[k].text;
  ADD_FAILURE() << "no built-in tyre " << name;
  return "";
}

const char* BuiltinVehicleText(const char* name) {
  for (std::size_t k = 0; k < kBuiltinVehicleCount; ++k)
    if (std::strcmp(kBuiltinVehicles[k].name, name) == 0) return kBuiltinVehicles[k].text;
  ADD_FAILURE() << "no built-in vehicle " << name;
  return "";
}

VehicleParams LoadParams(const char* spec) {
  VehicleFile v;
  std::string err;
  EXPECT_TRUE(LoadVehicle(spec, v, err)) << err;
  return v.params;
}

DriveResult RunDrive(const VehicleParams& p, const char* tyre, const char* manoeuvre, ModelType model) {
  tools::LoadedTyre t;
  std::string err;
  EXPECT_TRUE(tools::LoadTyre(tyre, ModelKind::kNone, t, err)) << err;
  DriveOptions o;
  o.manoeuvre = manoeuvre;
  o.model = model;
  DriveResult r;
  EXPECT_TRUE(RunManoeuvre(p, t.model, t.model, o, r, err)) << manoeuvre << ": " << err;
  return r;
}

const Row& RowAt(const DriveResult& r, double t_s) {
  for (const Row& row : r.rows)
    if (row.t_s >= t_s - 1e-9) return row;
  return r.rows.back();
}

// ---- the MF 6.1 file's own formulas (zero camber, nominal pressure, pure slip) -----------------

// The reference formulas below hold at the file's nominal pressure (dp_i = 0) with no vertical
// shifts of F_x: asserted, so a changed file shows here, not as a silent offset.
void ExpectMfReferenceApplies(const FileNumbers& t) {
  EXPECT_EQ(t("INFLPRES"), t("NOMPRES"));
  EXPECT_EQ(t("PVX1"), 0.0);
  EXPECT_EQ(t("PVX2"), 0.0);
  EXPECT_EQ(t("QSY2"), 0.0);
}

// |K_ya| = |PKY1| F_z0 sin(PKY4 atan(F_z / (PKY2 F_z0))) LKY, N/rad (MF 6.1, gamma = 0).
double MfCorneringStiffness_Nprad(const FileNumbers& t, double Fz_N) {
  const double Fz0 = t("FNOMIN") * t("LFZO");
  return std::fabs(t("PKY1") * Fz0 * std::sin(t("PKY4") * std::atan(Fz_N / (t("PKY2") * Fz0))) * t("LKY"));
}

// Peak driving friction D_x / F_z = (PDX1 + PDX2 df_z) LMUX (MF 6.1, gamma = 0, S_Vx = 0).
double MfPeakMu(const FileNumbers& t, double Fz_N) {
  const double Fz0 = t("FNOMIN") * t("LFZO");
  return (t("PDX1") + t("PDX2") * (Fz_N - Fz0) / Fz0) * t("LMUX");
}

// Rolling resistance force of a free-rolling wheel, M_y / R_0 =
// F_z0 (QSY1 + QSY3 |V/V_0| + QSY4 (V/V_0)^4) (F_z/F_z0)^QSY7 LMY, N (MF 6.1, F_x = 0, gamma = 0).
double MfRollingResistance_N(const FileNumbers& t, double Fz_N, double V_mps) {
  const double Fz0 = t("FNOMIN"), v = V_mps / t("LONGVL");
  return Fz0 * (t("QSY1") + t("QSY3") * std::fabs(v) + t("QSY4") * v * v * v * v) * std::pow(Fz_N / Fz0, t("QSY7"));
}

// ---- quarter car ------------------------------------------------------------------------------

struct Transfer {
  std::complex<double> body, upright;
};

// [m_s s^2 + c s + k    -(c s + k)                    ] [Z_s]   [ 0                 ]
// [-(c s + k)           m_u s^2 + (c + c_t) s + k + k_t] [Z_u] = [ (c_t s + k_t) Z_r ]
// solved by Cramer's rule at s = i omega.
Transfer QuarterCarReference(double ms, double mu, double k, double c, double kt, double ct, double omega) {
  const std::complex<double> s(0, omega);
  const std::complex<double> a11 = ms * s * s + c * s + k, a12 = -(c * s + k);
  const std::complex<double> a22 = mu * s * s + (c + ct) * s + k + kt, road = ct * s + kt;
  const std::complex<double> det = a11 * a22 - a12 * a12;
  return {-a12 * road / det, a11 * road / det};
}

// The simulated Bode of `ride` against the reference with the given tyre stiffness and damping:
// gain within 1 %, phase within 2 deg at every one of the 19 frequencies (docs/vehicle.md).
void ExpectBodeMatchesReference(const char* tyre, double kt_Npm, double ct_Nspm) {
  const FileNumbers car(BuiltinVehicleText("small_car"));
  const double ms = car("SPRUNG_MASS"), mu = car("UNSPRUNG_MASS"), k = car("SPRING"), c = car("DAMPER");
  const DriveResult r = RunDrive(LoadParams("builtin:small_car"), tyre, "ride", ModelType::kQuarterCar);
  ASSERT_EQ(r.bode.size(), 19u);
  double gain_err = 0, phase_err_deg = 0;
  for (const DriveResult::Bode& b : r.bode) {
    const Transfer ref = QuarterCarReference(ms, mu, k, c, kt_Npm, ct_Nspm, 2 * kPi * b.f_Hz);
    const double deg = 180 / kPi;
    gain_err = std::fmax(gain_err, std::fabs(b.body_gain / std::abs(ref.body) - 1));
    gain_err = std::fmax(gain_err, std::fabs(b.upright_gain / std::abs(ref.upright) - 1));
    phase_err_deg = std::fmax(phase_err_deg, std::fabs(std::remainder(b.body_phase_deg - std::arg(ref.body) * deg, 360)));
    phase_err_deg =
        std::fmax(phase_err_deg, std::fabs(std::remainder(b.upright_phase_deg - std::arg(ref.upright) * deg, 360)));
  }
  std::printf("ride on %s (k_t %.1f N/m, c_t %.1f N s/m): worst gain error %.3f %%, worst phase error %.3f deg\n", tyre,
              kt_Npm, ct_Nspm, 100 * gain_err, phase_err_deg);
  EXPECT_LT(gain_err, 0.01) << tyre;
  EXPECT_LT(phase_err_deg, 2.0) << tyre;
}

TEST(VehicleReference, QuarterCarBodeLinearTyre) {
  // linear_car's vertical law is linear: k_t = VERTICAL_STIFFNESS, c_t = VERTICAL_DAMPING.
  const FileNumbers tyre(BuiltinTyreText("linear_car"));
  ExpectBodeMatchesReference("builtin:linear_car", tyre("VERTICAL_STIFFNESS"), tyre("VERTICAL_DAMPING"));
}

TEST(VehicleReference, QuarterCarBodeMfTyre) {
  // MF 6.1 at standstill spin and nominal pressure: F_z = F_z0 (q_1 rho/R_0 + Q_FZ2 (rho/R_0)^2)
  // with q_1 = sqrt((C_z R_0 / F_z0)^2 - 4 Q_FZ2); linearised at the static load (m_s + m_u) g:
  // k_t = F_z0 / R_0 (q_1 + 2 Q_FZ2 rho_0 / R_0).
  const FileNumbers tyre(BuiltinTyreText("mf61_car")), car(BuiltinVehicleText("small_car"));
  ExpectMfReferenceApplies(tyre);
  const double Fz0 = tyre("FNOMIN"), R0 = tyre("UNLOADED_RADIUS"), q2 = tyre("Q_FZ2");
  const double q1 = std::sqrt(std::pow(tyre("VERTICAL_STIFFNESS") * R0 / Fz0, 2) - 4 * q2);
  const double Fz_static = (car("SPRUNG_MASS") + car("UNSPRUNG_MASS")) * kGravity_mps2;
  // q2 x^2 + q1 x - F/F_z0 = 0 for x = rho_0 / R_0.
  const double x = (-q1 + std::sqrt(q1 * q1 + 4 * q2 * Fz_static / Fz0)) / (2 * q2);
  ExpectBodeMatchesReference("builtin:mf61_car", Fz0 / R0 * (q1 + 2 * q2 * x), tyre("VERTICAL_DAMPING"));
}

TEST(VehicleReference, QuarterCarReferenceLimits) {
  // The reference itself: the body follows a slow road (gain 1), and an undamped car isolates the
  // body far above both modes (gain ~ k k_t / (m_s m_u omega^4), to O(k_t / (m_u omega^2)) =
  // 1.25e-5 at 20,000 rad/s).
  const Transfer slow = QuarterCarReference(340, 40, 25000, 1900, 2e5, 0, 1e-4);
  EXPECT_NEAR(std::abs(slow.body), 1, 1e-6);
  EXPECT_NEAR(std::abs(slow.upright), 1, 1e-6);
  const double w = 20000;
  const Transfer fast = QuarterCarReference(340, 40, 25000, 0, 2e5, 0, w);
  EXPECT_NEAR(std::abs(fast.body) / (25000 * 2e5 / (340 * 40 * std::pow(w, 4))), 1, 2e-5);
}

// ---- single-track and two-track steady cornering ---------------------------------------------

// The linear single-track of the small car on mf61_car: two tyres per axle at half the static
// axle load, each at its MF 6.1 cornering stiffness.
struct LinearCar {
  double m, a, b, L, Cf, Cr;
  double K() const { return m / L * (b / Cf - a / Cr); }        ///< understeer gradient, s^2/m
  double Gain(double V) const { return V / (L + K() * V * V); }  ///< steady r/delta, 1/s
};

LinearCar SmallCarOnMf61() {
  const FileNumbers car(BuiltinVehicleText("small_car")), tyre(BuiltinTyreText("mf61_car"));
  ExpectMfReferenceApplies(tyre);
  EXPECT_EQ(car.Text("FRONT"), "builtin:mf61_car");
  EXPECT_EQ(car.Text("REAR"), "builtin:mf61_car");
  const double m = car("MASS"), L = car("WHEELBASE"), a = car("CG_TO_FRONT_AXLE"), b = L - a;
  const double Fzf = 0.5 * m * kGravity_mps2 * b / L, Fzr = 0.5 * m * kGravity_mps2 * a / L;
  return {m, a, b, L, 2 * MfCorneringStiffness_Nprad(tyre, Fzf), 2 * MfCorneringStiffness_Nprad(tyre, Fzr)};
}

// step-steer (default 25 m/s, 0.01 rad at 2 s, 10 s): steady r/delta against V/(L + K V^2),
// single-track within 3 %, two-track within 10 %.
void ExpectStepSteerGain(ModelType model, double limit) {
  const LinearCar lin = SmallCarOnMf61();
  const DriveResult r = RunDrive(LoadParams("builtin:small_car"), "builtin:mf61_car", "step-steer", model);
  const double delta = 0.01, V = 25;
  const double dr = r.rows.back().pose.yaw_rate_radps - RowAt(r, 2.0).pose.yaw_rate_radps;
  const double err = dr / delta / lin.Gain(V) - 1;
  std::printf("step-steer %s: r/delta %.4f 1/s vs V/(L + K V^2) %.4f 1/s (K %.4e s^2/m, C_f %.0f, C_r %.0f N/rad): "
              "%+.2f %% (limit %.0f %%)\n",
              ModelTypeName(model), dr / delta, lin.Gain(V), lin.K(), lin.Cf, lin.Cr, 100 * err, 100 * limit);
  EXPECT_LT(std::fabs(err), limit);
}

TEST(VehicleReference, StepSteerSingleTrackGainWithin3Percent) { ExpectStepSteerGain(ModelType::kSingleTrack, 0.03); }
TEST(VehicleReference, StepSteerTwoTrackGainWithin10Percent) { ExpectStepSteerGain(ModelType::kTwoTrack, 0.10); }

// ramp-steer (25 m/s, 0 -> 0.06 rad from 1 s to 31 s): K as the least-squares slope of
// delta - L r / V against a_y over 0.5-2 m/s^2, against the linear K.
double RampSteerK(ModelType model) {
  const LinearCar lin = SmallCarOnMf61();
  const DriveResult r = RunDrive(LoadParams("builtin:small_car"), "builtin:mf61_car", "ramp-steer", model);
  double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
  for (const Row& row : r.rows) {
    const double ay = std::fabs(row.out.ay_mps2);
    if (row.t_s <= 1.0 || ay < 0.5 || ay > 2.0) continue;
    const double y = row.in.steer_rad - lin.L * row.pose.yaw_rate_radps / row.pose.vx_mps;
    sx += ay, sy += y, sxx += ay * ay, sxy += ay * y, n += 1;
  }
  EXPECT_GT(n, 1000);
  const double K = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  std::printf("ramp-steer %s: K %.4e s^2/m vs the linear %.4e s^2/m (%+.2f %%)\n", ModelTypeName(model), K, lin.K(),
              100 * (K / lin.K() - 1));
  return K;
}

TEST(VehicleReference, RampSteerSingleTrackUndersteerWithin10Percent) {
  const double K_lin = SmallCarOnMf61().K();
  EXPECT_GT(K_lin, 0);  // the small car understeers: a relative bound means something
  EXPECT_NEAR(RampSteerK(ModelType::kSingleTrack) / K_lin, 1, 0.10);
}

TEST(VehicleReference, RampSteerTwoTrackUndersteerAtLeast90Percent) {
  const double K_lin = SmallCarOnMf61().K();
  EXPECT_GE(RampSteerK(ModelType::kTwoTrack), 0.9 * K_lin);
}

// sine-dwell's default amplitude, 0.07 rad, is "about 4 times the small car's steer for 0.3 g":
// delta(0.3 g) = (L + K V^2) a_y / V^2 at 80 km/h.
TEST(VehicleReference, SineDwellAmplitudeIsAboutFourTimesTheSteerFor03g) {
  const LinearCar lin = SmallCarOnMf61();
  const double V = 80 / 3.6, ay = 0.3 * kGravity_mps2;
  const double ratio = 0.07 / ((lin.L + lin.K() * V * V) * ay / (V * V));
  std::printf("sine-dwell amplitude / steer for 0.3 g: %.3f\n", ratio);
  EXPECT_NEAR(ratio, 4, 0.5);
}

// ---- low speed, ride step -------------------------------------------------------------------

// reverse (-1 m/s, 0.3 rad at 1 s, 8 s): r = V tan(delta) / L within 5 %, speed held (0.05 m/s).
TEST(VehicleReference, ReverseYawRateIsKinematicWithin5Percent) {
  const FileNumbers car(BuiltinVehicleText("small_car"));
  const DriveResult r = RunDrive(LoadParams("builtin:small_car"), "builtin:mf61_car", "reverse", ModelType::kTwoTrack);
  const Row& end = r.rows.back();
  const double r_kin = -1.0 * std::tan(0.3) / car("WHEELBASE");
  std::printf("reverse: r %.5f rad/s vs V tan(delta)/L %.5f rad/s (%+.2f %%); v_x %.4f m/s\n", end.pose.yaw_rate_radps,
              r_kin, 100 * (end.pose.yaw_rate_radps / r_kin - 1), end.pose.vx_mps);
  EXPECT_NEAR(end.t_s, 8, 1e-9);
  EXPECT_NEAR(end.pose.yaw_rate_radps / r_kin, 1, 0.05);
  EXPECT_NEAR(end.pose.vx_mps, -1, 0.05);
}

// ride-step (10 mm at 0.5 s, 3 s): body and upright within 1 % of the new level; F_z > 0.
TEST(VehicleReference, RideStepSettlesWithin1Percent) {
  const DriveResult r = RunDrive(LoadParams("builtin:small_car"), "builtin:mf61_car", "ride-step", ModelType::kQuarterCar);
  const Row& end = r.rows.back();
  double fz_min = 1e300;
  for (const Row& row : r.rows) fz_min = std::fmin(fz_min, row.out.wheel[kFL].fz_N);
  std::printf("ride-step: body %.5f mm, upright %.5f mm at %.2f s; smallest F_z %.0f N\n", 1e3 * end.pose.z_m,
              1e3 * end.pose.z_upright_m, end.t_s, fz_min);
  EXPECT_NEAR(end.t_s, 3, 1e-9);
  EXPECT_NEAR(end.pose.z_m / 0.01, 1, 0.01);
  EXPECT_NEAR(end.pose.z_upright_m / 0.01, 1, 0.01);
  EXPECT_GT(fz_min, 0);
}

// brake (100-0 km/h, brakes at 0.5 s): the car stops, held at rest (|v_x| < 1e-3 m/s), and no
// faster than the tyres' peak friction allows: the stopping distance is at least
// V^2 / (2 mu_max g), mu_max the largest peak friction of the file over the loads of the run.
TEST(VehicleReference, BrakeStopsHeldAndWithinTheFrictionLimit) {
  const FileNumbers tyre(BuiltinTyreText("mf61_car"));
  const DriveResult r = RunDrive(LoadParams("builtin:small_car"), "builtin:mf61_car", "brake", ModelType::kTwoTrack);
  const Row& on = RowAt(r, 0.5);
  double x_stop = -1, fz_min = 1e300, fz_max = 0;
  for (const Row& row : r.rows) {
    if (row.t_s < 0.5) continue;
    for (const WheelSample& w : row.out.wheel) fz_min = std::fmin(fz_min, w.fz_N), fz_max = std::fmax(fz_max, w.fz_N);
    if (x_stop < 0 && row.pose.vx_mps <= 0.01) x_stop = row.pose.x_m;
  }
  ASSERT_GT(x_stop, 0) << "does not stop";
  // mu(F_z) is linear in F_z: its largest value over the loads is at one end.
  const double mu_max = std::fmax(MfPeakMu(tyre, fz_min), MfPeakMu(tyre, fz_max));
  const double V = on.pose.vx_mps, d_min = V * V / (2 * mu_max * kGravity_mps2), d = x_stop - on.pose.x_m;
  std::printf("brake: from %.3f m/s in %.3f m; the friction limit (mu_max %.4f) %.3f m; |v_x| at the end %.3g m/s\n", V,
              d, mu_max, d_min, std::fabs(r.rows.back().pose.vx_mps));
  EXPECT_GE(d, d_min);
  EXPECT_LT(std::fabs(r.rows.back().pose.vx_mps), 1e-3);
  for (const Check& c : r.checks) EXPECT_TRUE(c.pass) << c.name << ": " << c.detail;
}

// ---- accelerate: seed 004 §2 -------------------------------------------------------------------

// Seed 004 §2's straight-line calculation, written from the vehicle file and mf61_car's numbers:
// at each speed the tractive force is the smallest of the grip limit (the driven axle at
// mu_x(F_z) F_z per wheel, its load static + aero downforce ± the weight transfer h F / L of the
// tractive force itself, solved as a fixed point), MAX_POWER / V and MAX_WHEEL_TORQUE / R_0; less
// the drag q C_D and the non-driven wheels' rolling resistance; the non-driven wheels' spin inertia
// adds 2 I_w / R_0^2 to the mass. The time from V_from to V_to is the integral of dV / a.
double Seed004AccelerationTime(const FileNumbers& car, double max_power_W, double max_torque_Nm, double V_from,
                               double V_to) {
  const FileNumbers tyre(BuiltinTyreText("mf61_car"));
  ExpectMfReferenceApplies(tyre);
  const double m = car("MASS"), L = car("WHEELBASE"), a = car("CG_TO_FRONT_AXLE"), b = L - a, h = car("CG_HEIGHT");
  const double R0 = tyre("UNLOADED_RADIUS"), W = m * kGravity_mps2;
  const bool front_driven = car.Text("DRIVEN") == "front";
  EXPECT_TRUE(front_driven || car.Text("DRIVEN") == "rear");
  // Driven and non-driven axle: static load, downforce coefficient; the transfer unloads the front.
  const double W_drv = front_driven ? W * b / L : W * a / L, W_free = W - W_drv;
  const double cl_drv = car(front_driven ? "CL_FRONT" : "CL_REAR"), cl_free = car(front_driven ? "CL_REAR" : "CL_FRONT");
  const double transfer_sign = front_driven ? -1 : 1;  // onto the driven axle
  const double m_eff = m + 2 * car("WHEEL_INERTIA") / (R0 * R0);
  auto accel = [&](double V) {
    const double q = 0.5 * car("AIR_DENSITY") * car("AREA") * V * V;
    double F = 0;
    for (int it = 0; it < 100; ++it) {
      const double Fz_axle = W_drv + q * cl_drv + transfer_sign * h * F / L;
      F = MfPeakMu(tyre, 0.5 * Fz_axle) * Fz_axle;
    }
    F = std::fmin(F, std::fmin(max_power_W / std::fmax(V, 1e-6), max_torque_Nm / R0));
    const double Fz_free_wheel = 0.5 * (W_free + q * cl_free - transfer_sign * h * F / L);
    return (F - q * car("CD") - 2 * MfRollingResistance_N(tyre, Fz_free_wheel, V)) / m_eff;
  };
  const int n = 4000;
  double t = 0;
  for (int i = 0; i < n; ++i) t += (V_to - V_from) / n / accel(V_from + (i + 0.5) * (V_to - V_from) / n);
  return t;
}

double FirstTimeAtSpeed(const DriveResult& r, double V) {
  for (const Row& row : r.rows)
    if (row.pose.vx_mps >= V) return row.t_s;
  return -1;
}

// accelerate, grip-limited: the simulated 20-100 km/h time within 2 % of the hand calculation.
void ExpectAccelerateMatchesSeed004(const char* vehicle, bool boost) {
  const FileNumbers car(BuiltinVehicleText(vehicle));
  VehicleParams p = LoadParams((std::string("builtin:") + vehicle).c_str());
  double P = car("MAX_POWER"), T = car("MAX_WHEEL_TORQUE");
  if (boost) {  // power and torque beyond the grip: traction control acts up to 100 km/h
    P = p.max_power_W = 2e6;
    T = p.max_wheel_torque_Nm = 2e4;
  }
  const DriveResult r = RunDrive(p, "builtin:mf61_car", "accelerate", ModelType::kTwoTrack);
  const double V20 = 20 / 3.6, V100 = 100 / 3.6;
  const double t20 = FirstTimeAtSpeed(r, V20), t100 = FirstTimeAtSpeed(r, V100);
  ASSERT_GT(t20, 0);
  ASSERT_GT(t100, 0);
  const double t_hand = Seed004AccelerationTime(car, P, T, V20, V100), t_sim = t100 - t20;
  std::printf("accelerate %s%s: 20-100 km/h simulated %.3f s, seed 004 §2 by hand %.3f s (%+.2f %%)\n", vehicle,
              boost ? " (boosted)" : "", t_sim, t_hand, 100 * (t_sim / t_hand - 1));
  EXPECT_NEAR(t_sim / t_hand, 1, 0.02) << vehicle;
}

TEST(VehicleReference, AccelerateSmallCarGripLimitedWithin2Percent) { ExpectAccelerateMatchesSeed004("small_car", true); }
TEST(VehicleReference, AccelerateSeed004CarWithin2Percent) { ExpectAccelerateMatchesSeed004("seed004_car", false); }

}  // namespace
}  // namespace rtire::vehicle
