// The C ABI's rigid ring (rtire_config.ring, ring_structure; docs/comfort.md): swift_car stepped
// by C code (capi_host.c) with the ring on and off over a 10 mm x 50 mm cleat, the state blob
// carrying the belt's states through save and restore, laws without a structure of their own
// taking a given one or refused, and bad ring values giving a status with the field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "capi/capi_host.h"
#include "rtire/builtin_tyres.h"
#include "rtire/ring.h"
#include "rtire/rtire.h"
#include "support/alloc_guard.h"
#include "support/bits.h"

namespace rtire {
namespace {

using test::Bits;

constexpr double kDt_s = 1e-3;
constexpr double kSpeed_mps = 10;
constexpr double kCleatStart_m = 22;   ///< the cleat's leading edge, reached at 2.2 s
constexpr double kCleatLength_m = 0.05;
constexpr double kCleatHeight_m = 0.01;
constexpr std::size_t kSteps = 2600;           ///< 2.2 s settling on the flat, then the cleat and 0.35 s after it
constexpr std::size_t kCleatStep = 2200;

/// The road under the wheel centre at x: flat, the cleat's top on [kCleatStart_m, + 50 mm].
double RoadHeight(double x_m) {
  return x_m >= kCleatStart_m && x_m < kCleatStart_m + kCleatLength_m ? kCleatHeight_m : 0.0;
}

/// The wheel at step k: the centre at `height_m`, rolling at 10 m/s with a slip angle of 0.017 rad
/// (a lateral speed) and 2 % driving slip, the road sample under the centre (point contact).
rtire_wheel_input Rolling(std::size_t k, double height_m, double Rl_m) {
  rtire_wheel_input in{};
  const double R_EC[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::memcpy(in.R_EC, R_EC, sizeof R_EC);
  const double x_m = kSpeed_mps * kDt_s * static_cast<double>(k);
  in.centre_pos_E_m[0] = x_m;
  in.centre_pos_E_m[2] = height_m;
  in.centre_vel_E_mps[0] = kSpeed_mps;
  in.centre_vel_E_mps[1] = -0.17;
  in.omega_radps = 1.02 * kSpeed_mps / Rl_m;
  in.road_given = true;
  in.road_point_E_m[0] = x_m;
  in.road_point_E_m[2] = RoadHeight(x_m);
  in.road_normal_E[2] = 1;
  in.road_mu_scale = 1;
  return in;
}

/// swift_car's centre height at its nominal load on the flat (the relaxation's vertical law).
double SwiftHeight(double& Rl_m) {
  rtire_config cfg = rtire_config_default();
  cfg.ring = RTIRE_RING_OFF;
  rtire_tyre* t = nullptr;
  EXPECT_EQ(rtire_tyre_create("builtin:swift_car", &cfg, kDt_s, &t, nullptr), RTIRE_OK);
  rtire_geometry g{};
  EXPECT_EQ(rtire_tyre_geometry(t, &g), RTIRE_OK);
  Rl_m = 0;
  EXPECT_EQ(rtire_tyre_loaded_radius(t, g.Fz_nominal_N, &Rl_m), RTIRE_OK);
  rtire_tyre_destroy(t);
  return Rl_m;
}

std::string Text(const char* name) { return FindBuiltinTyre(name)->text; }

/// The run of `inputs` on a tyre of `name` built and stepped by C code (capi_replay).
std::vector<rtire_output> RunInC(const char* name, const rtire_config& cfg, const std::vector<rtire_wheel_input>& inputs,
                                 rtire_status& status) {
  const std::string text = Text(name);
  std::vector<rtire_output> out(inputs.size());
  std::vector<rtire_step_result> results(inputs.size(), RTIRE_STEP_BAD_ARGUMENT);
  status = capi_replay(text.data(), text.size(), &cfg, kDt_s, inputs.data(), inputs.size(), out.data(), results.data());
  for (std::size_t i = 0; status == RTIRE_OK && i < results.size(); ++i) EXPECT_EQ(results[i], RTIRE_STEP_ACCEPTED) << i;
  return out;
}

bool Finite(const rtire_output& o) {
  const double v[] = {o.contact.Fx_N, o.contact.Fy_N, o.contact.Fz_N, o.contact.Mx_Nm, o.contact.My_Nm,
                      o.contact.Mz_Nm, o.F_E_N[0], o.F_E_N[1], o.F_E_N[2], o.M_E_Nm[0], o.M_E_Nm[1], o.M_E_Nm[2]};
  return std::all_of(std::begin(v), std::end(v), [](double x) { return std::isfinite(x); });
}

/// The wheel-centre wrench and the contact wrench of two outputs, bit for bit.
bool SameWrench(const rtire_output& a, const rtire_output& b) {
  for (int i = 0; i < 3; ++i)
    if (Bits(a.F_E_N[i]) != Bits(b.F_E_N[i]) || Bits(a.M_E_Nm[i]) != Bits(b.M_E_Nm[i])) return false;
  return Bits(a.contact.Fx_N) == Bits(b.contact.Fx_N) && Bits(a.contact.Fy_N) == Bits(b.contact.Fy_N) &&
         Bits(a.contact.Fz_N) == Bits(b.contact.Fz_N) && Bits(a.contact.Mz_Nm) == Bits(b.contact.Mz_Nm) &&
         a.health == b.health;
}

// GIVEN swift_car (USE_MODE 434) stepped by a C host at 10 m/s with slip, its axle at the nominal
// load's height, 2.2 s on the flat and then over a 10 mm x 50 mm cleat (point contact), with
// ring = as_model, on and off WHEN the axle forces are compared THEN as_model is the ring (the
// file asks for it) bit for bit; settled on the flat the ring and the relaxation give the same
// axle forces within 1 % of F_z (the belt's
// offsets under load: 0.6 % measured); over the cleat, where the belt moves, their F_z differ by more
// than 500 N, every output finite.
TEST(CRing, SwiftCarRingOnAndOffDifferOverACleatAndAgreeInSteadyState) {
  double Rl_m = 0;
  const double height_m = SwiftHeight(Rl_m);
  std::vector<rtire_wheel_input> in;
  for (std::size_t k = 0; k < kSteps; ++k) in.push_back(Rolling(k, height_m, Rl_m));
  rtire_config on = rtire_config_default(), off = rtire_config_default(), as_model = rtire_config_default();
  on.ring = RTIRE_RING_ON;
  off.ring = RTIRE_RING_OFF;
  rtire_status s_on = RTIRE_OK, s_off = RTIRE_OK, s_as = RTIRE_OK;
  const std::vector<rtire_output> ring = RunInC("swift_car", on, in, s_on);
  const std::vector<rtire_output> relax = RunInC("swift_car", off, in, s_off);
  const std::vector<rtire_output> file = RunInC("swift_car", as_model, in, s_as);
  ASSERT_EQ(s_on, RTIRE_OK);
  ASSERT_EQ(s_off, RTIRE_OK);
  ASSERT_EQ(s_as, RTIRE_OK);
  for (std::size_t k = 0; k < kSteps; ++k) {
    ASSERT_TRUE(Finite(ring[k]) && Finite(relax[k])) << k;
    ASSERT_TRUE(SameWrench(ring[k], file[k])) << "as_model is the file's ring, step " << k;
  }
  // Settled on the flat, just before the cleat: the same wrench at the axle.
  const rtire_output& r = ring[kCleatStep - 1];
  const rtire_output& x = relax[kCleatStep - 1];
  const double scale_N = x.contact.Fz_N;
  ASSERT_GT(scale_N, 3000.0);
  double worst_N = 0;
  for (int i = 0; i < 3; ++i) worst_N = std::max(worst_N, std::fabs(r.F_E_N[i] - x.F_E_N[i]));
  EXPECT_LT(worst_N, 0.01 * scale_N) << "axle force ring vs relaxation, settled";
  EXPECT_LT(std::fabs(r.M_E_Nm[1] - x.M_E_Nm[1]), 0.01 * scale_N * Rl_m) << "axle spin moment, settled";
  std::printf("[c ring] settled, ring - relaxation: F_E %.2f %.2f %.2f N, M_E_y %.3f N m\n", r.F_E_N[0] - x.F_E_N[0],
              r.F_E_N[1] - x.F_E_N[1], r.F_E_N[2] - x.F_E_N[2], r.M_E_Nm[1] - x.M_E_Nm[1]);
  EXPECT_GT(std::fabs(x.contact.Fy_N), 200.0) << "the slip angle loads the tyre laterally";
  // Over the cleat: the belt's modes.
  double diff_N = 0, peak_ring_N = 0, peak_relax_N = 0;
  for (std::size_t k = kCleatStep; k < kSteps; ++k) {
    diff_N = std::max(diff_N, std::fabs(ring[k].F_E_N[2] - relax[k].F_E_N[2]));
    peak_ring_N = std::max(peak_ring_N, ring[k].F_E_N[2]);
    peak_relax_N = std::max(peak_relax_N, relax[k].F_E_N[2]);
  }
  EXPECT_GT(diff_N, 500.0);
  std::printf("[c ring] swift_car at 10 m/s: settled axle force ring - relaxation %.3g N (F_z %.1f N); over the cleat "
              "|dF_z| up to %.1f N, peak axle F_z ring %.1f N, relaxation %.1f N\n",
              worst_N, scale_N, diff_N, peak_ring_N, peak_relax_N);
}

std::vector<unsigned char> StateOf(const rtire_tyre* t) {
  std::vector<unsigned char> s(rtire_tyre_state_size());
  EXPECT_EQ(rtire_tyre_get_state(t, s.data(), s.size()), RTIRE_OK);
  return s;
}

// GIVEN swift_car on the ring, stepped to the cleat's leading edge and 5 ms onto it (the belt
// ringing) WHEN its state is saved, 300 steps taken, the state restored and the 300 steps taken
// again THEN the second run is the first bit for bit (the blob holds the belt's states), no step or
// state call allocates, and the blob is refused by the same file on the relaxation (another tyre).
TEST(CRing, SaveStepRestoreRepeatsTheBeltBitForBit) {
  double Rl_m = 0;
  const double height_m = SwiftHeight(Rl_m);
  rtire_config on = rtire_config_default();
  on.ring = RTIRE_RING_ON;
  rtire_config off = rtire_config_default();
  off.ring = RTIRE_RING_OFF;
  rtire_tyre* t = nullptr;
  rtire_tyre* relax = nullptr;
  ASSERT_EQ(rtire_tyre_create("builtin:swift_car", &on, kDt_s, &t, nullptr), RTIRE_OK);
  ASSERT_EQ(rtire_tyre_create("builtin:swift_car", &off, kDt_s, &relax, nullptr), RTIRE_OK);
  constexpr std::size_t kSave = kCleatStep + 5, kRun = 300;
  std::vector<rtire_wheel_input> in;
  for (std::size_t k = 0; k < kSave + kRun; ++k) in.push_back(Rolling(k, height_m, Rl_m));
  rtire_output o{};
  for (std::size_t k = 0; k < kSave; ++k) ASSERT_EQ(rtire_tyre_step(t, &in[k], &o), RTIRE_STEP_ACCEPTED);
  std::vector<unsigned char> blob(rtire_tyre_state_size());
  std::vector<rtire_output> first(kRun), again(kRun);
  {
    test::AllocGuard guard;
    ASSERT_EQ(rtire_tyre_get_state(t, blob.data(), blob.size()), RTIRE_OK);
    for (std::size_t k = 0; k < kRun; ++k) ASSERT_EQ(rtire_tyre_step(t, &in[kSave + k], &first[k]), RTIRE_STEP_ACCEPTED);
    ASSERT_EQ(rtire_tyre_set_state(t, blob.data(), blob.size()), RTIRE_OK);
    for (std::size_t k = 0; k < kRun; ++k) ASSERT_EQ(rtire_tyre_step(t, &in[kSave + k], &again[k]), RTIRE_STEP_ACCEPTED);
    EXPECT_EQ(guard.allocations(), 0);
  }
  for (std::size_t k = 0; k < kRun; ++k) ASSERT_TRUE(SameWrench(first[k], again[k])) << "step " << kSave + k;
  // The restore reached the belt: a relaxation tyre over the same steps gives other forces.
  double diff_N = 0;
  for (std::size_t k = 0; k < kSave + kRun; ++k) {
    ASSERT_EQ(rtire_tyre_step(relax, &in[k], &o), RTIRE_STEP_ACCEPTED);
    if (k >= kSave) diff_N = std::max(diff_N, std::fabs(o.F_E_N[2] - first[k - kSave].F_E_N[2]));
  }
  EXPECT_GT(diff_N, 500.0);
  EXPECT_EQ(rtire_tyre_set_state(relax, blob.data(), blob.size()), RTIRE_STATE_MODEL);
  EXPECT_EQ(rtire_tyre_set_state(relax, StateOf(relax).data(), blob.size()), RTIRE_OK);
  rtire_tyre_destroy(t);
  rtire_tyre_destroy(relax);
}

/// A structure for laws whose file has none: MFeval's placeholders (rtire_config_default) with the
/// totals given (N/m), since a law without relaxation lengths has no K/sigma to take.
rtire_config RingWithStructure() {
  rtire_config c = rtire_config_default();
  c.ring = RTIRE_RING_ON;
  c.ring_structure_given = true;
  c.ring_structure.long_stiffness_Npm = 300e3;
  c.ring_structure.lat_stiffness_Npm = 150e3;
  return c;
}

/// Builds `name` with `cfg` in caller memory; the status, `err` filled, the storage kept in `mem`.
rtire_status Init(const char* name, const rtire_config& cfg, std::vector<unsigned char>& mem, rtire_tyre*& t,
                  rtire_error& err, double dt_s = kDt_s) {
  const std::string text = Text(name);
  const std::size_t align = rtire_tyre_storage_align();
  mem.assign(rtire_tyre_storage_size() + align, 0);
  std::vector<unsigned char> workspace(rtire_parse_workspace_size());
  const auto p = reinterpret_cast<std::uintptr_t>(mem.data());
  void* storage = reinterpret_cast<void*>((p + align - 1) / align * align);
  t = nullptr;
  const rtire_status s = rtire_tyre_init(storage, rtire_tyre_storage_size(), text.data(), text.size(), &cfg, dt_s,
                                         workspace.data(), workspace.size(), &t, &err);
  if (s != RTIRE_OK) t = static_cast<rtire_tyre*>(storage);  // what a careless host would step
  return s;
}

// GIVEN linear_car and harty_car (laws whose files carry no ring) WHEN ring = on with a structure
// given THEN each builds and steps finite with load, other forces than its relaxation; WHEN ring =
// on without one THEN RTIRE_INVALID_PARAMETER naming ring_structure, and the storage's tyre steps
// as not configured.
TEST(CRing, LawsWithoutAStructureTakeAGivenOneOrAreRefused) {
  for (const char* name : {"linear_car", "harty_car"}) {
    std::vector<unsigned char> mem_ring, mem_relax, mem_bad;
    rtire_tyre *ring = nullptr, *relax = nullptr, *bad = nullptr;
    rtire_error err{};
    ASSERT_EQ(Init(name, RingWithStructure(), mem_ring, ring, err), RTIRE_OK) << name << ": " << err.message;
    ASSERT_EQ(Init(name, rtire_config_default(), mem_relax, relax, err), RTIRE_OK) << name;
    rtire_geometry g{};
    ASSERT_EQ(rtire_tyre_geometry(relax, &g), RTIRE_OK);
    double Rl_m = 0;
    ASSERT_EQ(rtire_tyre_loaded_radius(relax, g.Fz_nominal_N > 0 ? g.Fz_nominal_N : 4000.0, &Rl_m), RTIRE_OK);
    double diff_N = 0, Fz_N = 0;
    for (std::size_t k = 0; k < kSteps; ++k) {
      const rtire_wheel_input in = Rolling(k, Rl_m, Rl_m);
      rtire_output a{}, b{};
      ASSERT_EQ(rtire_tyre_step(ring, &in, &a), RTIRE_STEP_ACCEPTED) << name << " " << k;
      ASSERT_EQ(rtire_tyre_step(relax, &in, &b), RTIRE_STEP_ACCEPTED) << name << " " << k;
      ASSERT_TRUE(Finite(a)) << name << " " << k;
      diff_N = std::max(diff_N, std::fabs(a.F_E_N[2] - b.F_E_N[2]));
      Fz_N = a.contact.Fz_N;
    }
    EXPECT_GT(Fz_N, 1000.0) << name;
    EXPECT_GT(diff_N, 100.0) << name << ": the ring runs";
    EXPECT_EQ(Init(name, rtire_config_default(), mem_bad, bad, err), RTIRE_OK);
    rtire_config no_structure = rtire_config_default();
    no_structure.ring = RTIRE_RING_ON;
    EXPECT_EQ(Init(name, no_structure, mem_bad, bad, err), RTIRE_INVALID_PARAMETER) << name;
    EXPECT_STREQ(err.key, "ring_structure") << name;
    EXPECT_GT(std::strlen(err.message), 0u);
    rtire_output o{};
    const rtire_wheel_input in = Rolling(0, Rl_m, Rl_m);
    EXPECT_EQ(rtire_tyre_step(bad, &in, &o), RTIRE_STEP_NOT_CONFIGURED) << name;
    EXPECT_EQ(o.contact.Fz_N, 0.0);
  }
}

// GIVEN a ring structure WHEN one value is bad THEN a status with the field, never a crash: an
// unknown mode RTIRE_INVALID_ARGUMENT "ring"; a NaN anywhere RTIRE_INVALID_ARGUMENT
// "ring_structure"; a negative mass or a damping ratio above 1 RTIRE_INVALID_PARAMETER; FREQ_LONG
// at 600 Hz (above 1/(2 dt) = 500 Hz) RTIRE_INVALID_ARGUMENT; swift_car at dt = 10 ms (its own modes
// above 50 Hz) RTIRE_INVALID_ARGUMENT naming [STRUCTURAL]. A Magic Formula file takes its own
// keys: swift_car with ring on and a given (bad) structure is the file's ring bit for bit.
TEST(CRing, BadRingValuesGiveAStatusWithTheField) {
  struct Case {
    const char* what;
    void (*edit)(rtire_config&);
    rtire_status expect;
    const char* key;
  };
  const Case cases[] = {
      {"mode 3", [](rtire_config& c) { c.ring = 3; }, RTIRE_INVALID_ARGUMENT, "ring"},
      {"mode -1", [](rtire_config& c) { c.ring = -1; }, RTIRE_INVALID_ARGUMENT, "ring"},
      {"NaN mass", [](rtire_config& c) { c.ring_structure.belt_mass_kg = std::numeric_limits<double>::quiet_NaN(); },
       RTIRE_INVALID_ARGUMENT, "ring_structure"},
      {"NaN total", [](rtire_config& c) { c.ring_structure.long_stiffness_Npm = std::numeric_limits<double>::quiet_NaN(); },
       RTIRE_INVALID_ARGUMENT, "ring_structure"},
      {"infinite damping", [](rtire_config& c) { c.ring_structure.damp_vlow_s = std::numeric_limits<double>::infinity(); },
       RTIRE_INVALID_ARGUMENT, "ring_structure"},
      {"negative mass", [](rtire_config& c) { c.ring_structure.belt_mass_kg = -7; }, RTIRE_INVALID_PARAMETER,
       "ring_structure"},
      {"damping 1.5", [](rtire_config& c) { c.ring_structure.damp_long = 1.5; }, RTIRE_INVALID_PARAMETER,
       "ring_structure"},
      {"sidewall softer than the total", [](rtire_config& c) { c.ring_structure.long_stiffness_Npm = 5e6; },
       RTIRE_INVALID_PARAMETER, "ring_structure"},
      {"FREQ_LONG 600 Hz", [](rtire_config& c) { c.ring_structure.freq_long_Hz = 600; }, RTIRE_INVALID_ARGUMENT,
       "ring_structure"},
  };
  for (const Case& k : cases) {
    rtire_config cfg = RingWithStructure();
    k.edit(cfg);
    std::vector<unsigned char> mem;
    rtire_tyre* t = nullptr;
    rtire_error err{};
    EXPECT_EQ(Init("linear_car", cfg, mem, t, err), k.expect) << k.what;
    EXPECT_STREQ(err.key, k.key) << k.what;
    rtire_output o{};
    const rtire_wheel_input in = Rolling(0, 0.3, 0.3);
    EXPECT_EQ(rtire_tyre_step(t, &in, &o), RTIRE_STEP_NOT_CONFIGURED) << k.what;
  }
  // swift_car's own modes (85.6 Hz loaded) above the Nyquist frequency of a 10 ms step: its keys named.
  {
    std::vector<unsigned char> mem;
    rtire_tyre* t = nullptr;
    rtire_error err{};
    EXPECT_EQ(Init("swift_car", rtire_config_default(), mem, t, err, 0.01), RTIRE_INVALID_ARGUMENT);
    EXPECT_STREQ(err.key, "[STRUCTURAL]");
  }
  // A Magic Formula file's own [STRUCTURAL] and [INERTIA]: the given structure is not read.
  rtire_config given = RingWithStructure();
  given.ring_structure.belt_mass_kg = -7;
  std::vector<unsigned char> mem_a, mem_b;
  rtire_tyre *a = nullptr, *b = nullptr;
  rtire_error err{};
  ASSERT_EQ(Init("swift_car", given, mem_a, a, err), RTIRE_OK) << err.message;
  ASSERT_EQ(Init("swift_car", rtire_config_default(), mem_b, b, err), RTIRE_OK);
  double Rl_m = 0;
  const double height_m = SwiftHeight(Rl_m);
  for (std::size_t k = 0; k < 200; ++k) {
    const rtire_wheel_input in = Rolling(k, height_m, Rl_m);
    rtire_output oa{}, ob{};
    ASSERT_EQ(rtire_tyre_step(a, &in, &oa), RTIRE_STEP_ACCEPTED);
    ASSERT_EQ(rtire_tyre_step(b, &in, &ob), RTIRE_STEP_ACCEPTED);
    ASSERT_TRUE(SameWrench(oa, ob)) << k;
  }
}

// GIVEN rtire_config_default() THEN its ring fields are the C++ TireConfig's defaults: as the
// model asks, no structure given, the structure MFeval's placeholders (RingStructure{}).
TEST(CRing, DefaultConfigurationIsTheCppDefault) {
  const rtire_config c = rtire_config_default();
  EXPECT_EQ(c.ring, RTIRE_RING_AS_MODEL);
  EXPECT_FALSE(c.ring_structure_given);
  const RingStructure d{};
  EXPECT_EQ(c.ring_structure.belt_mass_kg, d.belt_mass_kg);
  EXPECT_EQ(c.ring_structure.belt_Ixx_kgm2, d.belt_Ixx_kgm2);
  EXPECT_EQ(c.ring_structure.belt_Iyy_kgm2, d.belt_Iyy_kgm2);
  EXPECT_EQ(c.ring_structure.freq_long_Hz, d.freq_long_Hz);
  EXPECT_EQ(c.ring_structure.freq_lat_Hz, d.freq_lat_Hz);
  EXPECT_EQ(c.ring_structure.freq_yaw_Hz, d.freq_yaw_Hz);
  EXPECT_EQ(c.ring_structure.freq_windup_Hz, d.freq_windup_Hz);
  EXPECT_EQ(c.ring_structure.damp_long, d.damp_long);
  EXPECT_EQ(c.ring_structure.damp_lat, d.damp_lat);
  EXPECT_EQ(c.ring_structure.damp_yaw, d.damp_yaw);
  EXPECT_EQ(c.ring_structure.damp_windup, d.damp_windup);
  EXPECT_EQ(c.ring_structure.damp_residual_s, d.damp_residual_s);
  EXPECT_EQ(c.ring_structure.damp_vlow_s, d.damp_vlow_s);
  EXPECT_EQ(c.ring_structure.long_stiffness_Npm, d.long_stiffness_Npm);
  EXPECT_EQ(c.ring_structure.lat_stiffness_Npm, d.lat_stiffness_Npm);
  EXPECT_EQ(c.ring_structure.yaw_stiffness_Nmprad, d.yaw_stiffness_Nmprad);
}

}  // namespace
}  // namespace rtire
