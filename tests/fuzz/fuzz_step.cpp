// Fuzz target: raw bytes as wheel-level and slip-level inputs to Tire::Step / StepSlip on a
// built-in tyre. Each field is either a special value (NaN, +-Inf, denormals, +-DBL_MAX, the
// absurd-input bounds), eight raw bytes as a double, or a plausible value near a rolling wheel's
// (so that most steps are in contact and reach the law). Contract (fuzz_common.h): every output
// finite; a rejected step leaves the state bit for bit; a non-finite input is rejected and
// flagged; and the same inputs from the same start give the same bits again (replay).
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "fuzz_common.h"
#include "rtire/tire.h"

namespace rtire::fuzz {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSpecials[] = {0.0,     -0.0,     kNaN,    -kNaN,     kInf,   -kInf,
                                4.9e-324, -4.9e-324, DBL_MIN, 1e-310,  DBL_MAX, -DBL_MAX,
                                1e300,   -1e300,   1e6,     -1e6,      1e3,    -1e3,
                                1e4,     1e8,      10,      1.5707963267948966, 100, 1.0 + 1e-6};
constexpr std::size_t kSpecialCount = sizeof(kSpecials) / sizeof(kSpecials[0]);

class Bytes {
 public:
  Bytes(const std::uint8_t* p, std::size_t n) : p_(p), n_(n) {}
  bool empty() const { return n_ == 0; }
  std::uint8_t U8() {
    if (n_ == 0) return 0;
    --n_;
    return *p_++;
  }
  double Raw() {
    std::uint8_t b[8] = {};
    for (std::uint8_t& x : b) x = U8();
    double v;
    std::memcpy(&v, b, sizeof v);
    return v;
  }
  /// One field: a special value, raw bytes, or nominal + span * (a number in [-1, 1]).
  double Field(double nominal, double span) {
    const std::uint8_t s = U8();
    if (s < kSpecialCount) return kSpecials[s];
    if (s < 2 * kSpecialCount) return Raw();
    return nominal + span * (static_cast<double>(s) - 152.0) / 103.0;
  }

 private:
  const std::uint8_t* p_;
  std::size_t n_;
};

struct Setup {
  std::size_t tyre;
  TireConfig config;
  Dt dt;
};

Setup ReadSetup(Bytes& b) {
  Setup s;
  s.tyre = b.U8() % BuiltinCount();
  const std::uint8_t f = b.U8();
  s.config.transient = (f & 1) == 0;
  s.config.continuous_touchdown = (f & 2) == 0;
  s.config.diagnostics = ((f & 4) != 0 ? kDiagSpinLinearisation : 0u) | ((f & 8) != 0 ? kDiagLawExtras : 0u) |
                         ((f & 128) != 0 ? kDiagContact | kDiagSlips : 0u);
  s.config.shape = (f & 16) != 0 ? ContactShape::kToroidal : ContactShape::kDisc;
  if ((f & 32) != 0) s.config.road.grade_rad = 0.2;
  if ((f & 64) != 0) s.config.lowspeed_damping_Nspm = 2000;
  constexpr std::int64_t kDtNs[] = {1'000'000, 100'000, 10'000'000, 1, 1'000'000'000, 250'000};
  s.dt.ns = kDtNs[b.U8() % (sizeof(kDtNs) / sizeof(kDtNs[0]))];
  return s;
}

WheelInput ReadWheel(Bytes& b, const ModelGeometry& g, double t_s) {
  const double v = 15, pen = g.Kz_Npm > 0 ? 4000 / g.Kz_Npm : 0.01;
  WheelInput w;
  CarrierMotion& c = w.carrier;
  c.centre_pos_E_m = Vec3(b.Field(v * t_s, 1), b.Field(0, 0.5), b.Field(g.R0_m - pen, 2 * pen));
  c.centre_vel_E_mps = Vec3(b.Field(v, 2 * v), b.Field(0, 3), b.Field(0, 1));
  for (int i = 0; i < 9; ++i) c.R_EC(i / 3, i % 3) = b.Field(i / 3 == i % 3 ? 1 : 0, 0.2);
  c.carrier_angvel_E_radps = Vec3(b.Field(0, 1), b.Field(0, 1), b.Field(0, 1));
  w.omega_radps = b.Field(v / g.R0_m, 0.3 * v / g.R0_m);
  w.p_pa = b.Field(0, 3e5);
  w.road_given = (b.U8() & 1) != 0;
  if (w.road_given) {
    w.road.point_E_m = Vec3(b.Field(0, 1), b.Field(0, 1), b.Field(0, 0.05));
    w.road.normal_E = Vec3(b.Field(0, 0.3), b.Field(0, 0.3), b.Field(1, 0.3));
    w.road.velocity_E_mps = Vec3(b.Field(0, 5), b.Field(0, 1), b.Field(0, 0.2));
    w.road.mu_scale = b.Field(1, 1);
  }
  return w;
}

SlipLevelInput ReadSlip(Bytes& b) {
  SlipLevelInput s;
  const std::uint8_t f = b.U8();
  s.use_penetration = (f & 1) != 0;
  s.slip_velocity_given = (f & 2) != 0;
  s.Fz_N = b.Field(4000, 4000);
  s.pen_m = b.Field(0.02, 0.02);
  s.pen_rate_mps = b.Field(0, 0.5);
  s.kappa = b.Field(0, 0.5);
  s.alpha_rad = b.Field(0, 0.5);
  s.gamma_rad = b.Field(0, 0.2);
  s.phit_1pm = b.Field(0, 0.5);
  s.vx_mps = b.Field(10, 15);
  s.omega_radps = b.Field(30, 40);
  s.p_pa = b.Field(0, 3e5);
  s.mu_road = b.Field(1, 1);
  s.vsx_mps = b.Field(0, 2);
  s.vsy_mps = b.Field(0, 2);
  return s;
}

constexpr int kMaxSteps = 64;

struct Sample {
  bool wheel = true;
  WheelInput w{};
  SlipLevelInput s{};
};

// One step through the checked helpers.
StepSeen Run(Tire& t, const Sample& x, StepRecord& out) {
  return x.wheel ? StepChecked(t, x.w, out) : StepSlipChecked(t, x.s, out);
}

bool SameWrench(const StepOutput& a, const StepOutput& b) {
  const ContactWrench& p = a.contact;
  const ContactWrench& q = b.contact;
  const double x[] = {p.Fx_N, p.Fy_N, p.Fz_N, p.Mx_Nm, p.My_Nm, p.Mz_Nm};
  const double y[] = {q.Fx_N, q.Fy_N, q.Fz_N, q.Mx_Nm, q.My_Nm, q.Mz_Nm};
  return std::memcmp(x, y, sizeof x) == 0 && a.health.bits == b.health.bits;
}

}  // namespace
}  // namespace rtire::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace rtire;
  using namespace rtire::fuzz;
  Bytes b(data, size);
  const Setup setup = ReadSetup(b);
  const Model& m = Builtin(setup.tyre);
  const ModelGeometry g = Geometry(m);
  static Sample samples[kMaxSteps];
  static StepRecord first[kMaxSteps];
  int n = 0;
  while (!b.empty() && n < kMaxSteps) {
    Sample& x = samples[n];
    x.wheel = (b.U8() & 1) == 0;
    if (x.wheel)
      x.w = ReadWheel(b, g, static_cast<double>(n) * setup.dt.s());
    else
      x.s = ReadSlip(b);
    ++n;
  }
  Tire t;
  // Configure may refuse a setup; the unconfigured tyre must still keep the contract.
  (void)t.Configure(m, setup.config, setup.dt);
  const TireState start = t.state();
  for (int i = 0; i < n; ++i) (void)Run(t, samples[i], first[i]);
  // Replay: the same inputs from the same state give the same bits.
  t.Restore(start);
  StepRecord again;
  for (int i = 0; i < n; ++i) {
    (void)Run(t, samples[i], again);
    Check(SameWrench(first[i], again), "a replay from the same state gave different bits");
  }
  return 0;
}
