// NaN, Inf and absurd run-time inputs on the target (the host's BadInput tests,
// tests/runtime/test_tire.cpp): for each built-in tyre with a golden manoeuvre, 150 good steps,
// then one step with one poisoned field: the step is rejected (StepStatus::kRejectedHeld,
// Health::kRejected, and kNonFiniteInput for NaN/Inf), the output is finite, the last good F_y
// is held and the state is untouched.
#include <cmath>
#include <cstring>
#include <limits>

#include "blobs.h"
#include "harness.h"
#include "replay.h"
#include "step.h"

namespace rtire::target {
namespace {

ReplayWorkspace g_ws;
WheelInput g_inputs[512];
Tire g_snapshot;

using Poison = void (*)(WheelInput&, Real);
struct Field {
  const char* name;
  Poison set;
};
const Field kFields[] = {
    {"centre.x", [](WheelInput& w, Real v) { w.carrier.centre_pos_E_m.x() = v; }},
    {"centre.z", [](WheelInput& w, Real v) { w.carrier.centre_pos_E_m.z() = v; }},
    {"vel.x", [](WheelInput& w, Real v) { w.carrier.centre_vel_E_mps.x() = v; }},
    {"vel.y", [](WheelInput& w, Real v) { w.carrier.centre_vel_E_mps.y() = v; }},
    {"vel.z", [](WheelInput& w, Real v) { w.carrier.centre_vel_E_mps.z() = v; }},
    {"R_EC(1,1)", [](WheelInput& w, Real v) { w.carrier.R_EC(1, 1) = v; }},
    {"R_EC(0,1)", [](WheelInput& w, Real v) { w.carrier.R_EC(0, 1) = v; }},
    {"R_EC(2,1)", [](WheelInput& w, Real v) { w.carrier.R_EC(2, 1) = v; }},
    {"angvel.z", [](WheelInput& w, Real v) { w.carrier.carrier_angvel_E_radps.z() = v; }},
    {"omega", [](WheelInput& w, Real v) { w.omega_radps = v; }},
    {"p_pa", [](WheelInput& w, Real v) { w.p_pa = v; }},
    {"road.normal.z", [](WheelInput& w, Real v) { w.road_given = true; w.road.normal_E.z() = v; }},
    {"road.point.z", [](WheelInput& w, Real v) { w.road_given = true; w.road.point_E_m.z() = v; }},
    {"road.velocity.x", [](WheelInput& w, Real v) { w.road_given = true; w.road.velocity_E_mps.x() = v; }},
    {"road.mu", [](WheelInput& w, Real v) { w.road_given = true; w.road.mu_scale = v; }},
};

bool Finite(const StepOutput& o, const StepDiagnostics& d) {
  double v[kLogOutputs];
  static const TireState kAny{};
  OutputValues(o, d, kAny, v);
  for (const double x : v)
    if (!std::isfinite(x)) return false;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!std::isfinite(d.R_EW(i, j))) return false;
  return true;
}

bool SameState(const TireState& a, const TireState& b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void CheckTyre(const Blob& log) {
  std::size_t n = 0;
  const char* error = nullptr;
  const bool loaded = LoadInputs(std::string_view(log.data, log.size), BuiltinTyreText, g_ws,
                                 g_inputs, 512, n, error);
  TARGET_EXPECT(loaded && n > 160);
  if (!loaded || n <= 160) return;
  // The good run up to step 150, kept as the snapshot every poisoned step starts from.
  StepOutput o;
  StepDiagnostics& d = g_ws.diag;  // the replay's groups: contact and slips
  for (std::size_t i = 0; i < 150; ++i)
    TARGET_EXPECT(StepTire(g_ws.tire, g_inputs[i], o, d) == StepStatus::kAccepted);
  g_snapshot = g_ws.tire;
  const Real held_Fy_N = o.contact.Fy_N;
  const TireState good = g_snapshot.state();
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  const Real inf = std::numeric_limits<Real>::infinity();
  const Real bads[] = {nan, inf, -inf, Real(1e30), Real(-1e30)};
  std::uint32_t failures_before = Failures();
  for (const Field& f : kFields) {
    for (const Real bad : bads) {
      g_ws.tire = g_snapshot;
      WheelInput w = g_inputs[150];
      f.set(w, bad);
      const StepStatus status = StepTire(g_ws.tire, w, o, d);
      const std::uint32_t before = Failures();
      TARGET_EXPECT(status == StepStatus::kRejectedHeld);
      TARGET_EXPECT(Finite(o, d));
      TARGET_EXPECT(o.health.Has(Health::kRejected));
      TARGET_EXPECT(o.health.Has(Health::kNonFiniteInput) == !std::isfinite(bad));
      TARGET_EXPECT(!o.health.Has(Health::kInputClamped));
      TARGET_EXPECT(Bits(static_cast<double>(o.contact.Fy_N)) == Bits(static_cast<double>(held_Fy_N)));
      TARGET_EXPECT(SameState(g_ws.tire.state(), good));
      if (Failures() != before) {
        Print("  field ");
        Print(f.name);
        Print("\n");
      }
    }
  }
  Print(log.name);
  Print(Failures() == failures_before ? ": every poisoned field finite and flagged\n"
                                      : ": poisoned fields FAILED\n");
}

}  // namespace

int TargetTest() noexcept {
  std::size_t tyres = 0;
  for (std::size_t i = 0; i < kBlobCount; ++i) {
    const std::string_view name = kBlobs[i].name;
    if (name.substr(0, 17) == "golden/manoeuvre_") {
      CheckTyre(kBlobs[i]);
      ++tyres;
    }
  }
  TARGET_EXPECT(tyres == 3);
  return Finish("bad_input");
}

}  // namespace rtire::target
