// Budgets on the target (docs/embedded.md): instructions per Tire::Step under QEMU's
// deterministic instruction counter (-icount shift=0: one instruction per virtual ns, read
// through SysTick and calibrated against a loop of known length), the deepest stack of
// Tire::Step and of the start-up (parse, load, configure) by stack painting, and the sizes of
// the runtime objects. Prints "budget KEY VALUE" lines; budget_check.cmake compares them (and
// the map file's flash) with tests/target/budget_limits.csv.
#include "blobs.h"
#include "harness.h"
#include "replay.h"
#include "rtire/port/baremetal.h"
#include "step.h"

namespace rtire::target {
namespace bm = rtire::port::baremetal;
namespace {

ReplayWorkspace g_ws;
WheelInput g_inputs[512];
StepOutput g_out;

// Each built-in car tyre with the manoeuvre log recorded for its geometry (the linear_car's
// unloaded radius and vertical stiffness are those of the hsri, fiala, foundation and brush
// car files, so its manoeuvre inputs are theirs).
struct Case {
  const char* tyre;
  const char* log;
};
const Case kCases[] = {
    {"harty_car", "golden/manoeuvre_harty_car_1khz.log"},
    {"mf61_car", "golden/manoeuvre_mf61_car_1khz.log"},
    {"linear_car", "golden/manoeuvre_linear_car_1khz.log"},
    {"hsri_car", "golden/manoeuvre_linear_car_1khz.log"},
    {"fiala_car", "golden/manoeuvre_linear_car_1khz.log"},
    {"foundation_car", "golden/manoeuvre_linear_car_1khz.log"},
    {"brush_car", "golden/manoeuvre_linear_car_1khz.log"},
};

void Budget(const char* key, const char* tyre, std::uint64_t value) {
  Print("budget ");
  Print(key);
  if (tyre != nullptr) {
    Print("_");
    Print(tyre);
  }
  Print(" ");
  PrintUnsigned(value);
  Print("\n");
}

// Exactly 2 instructions per iteration (subs, bne).
__attribute__((noinline)) void Spin(std::uint32_t n) {
  asm volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc");
}

// The loop of the timed run with the step left out: its cost is subtracted.
__attribute__((noinline)) void NoStep(Tire&, const WheelInput& in, StepOutput& out) {
  asm volatile("" : : "r"(&in), "r"(&out) : "memory");
}

__attribute__((noinline)) void StepAll(Tire& tire, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) static_cast<void>(StepTire(tire, g_inputs[i], g_out));
}

__attribute__((noinline)) void NoStepAll(Tire& tire, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) NoStep(tire, g_inputs[i], g_out);
}

// Instructions per SysTick tick under -icount shift=0 (40 for QEMU's 25 MHz mps2 clock).
double InstructionsPerTick() {
  constexpr std::uint32_t kIterations = 1000000;
  const std::uint32_t t0 = bm::TickCounter();
  Spin(kIterations);
  const std::uint32_t ticks = bm::TicksSince(t0);
  return ticks == 0 ? 0.0 : 2.0 * kIterations / ticks;
}

void MeasureTyre(const Case& c, double per_tick) {
  const Blob* log = FindBlob(c.log);
  const char* text = BuiltinTyreText(c.tyre);
  TARGET_EXPECT(log != nullptr && text != nullptr);
  if (log == nullptr || text == nullptr) return;
  std::size_t n = 0;
  const char* error = nullptr;
  LogSetup setup;
  TARGET_EXPECT(LoadInputs(std::string_view(log->data, log->size), BuiltinTyreText, g_ws, g_inputs,
                           512, n, error, &setup));
  TARGET_EXPECT(n >= 400);
  // Start-up on this tyre: parse, load, configure (stack painted).
  bm::PaintStack();
  std::uintptr_t sp = bm::StackPointer();
  const bool loaded = LoadTyreText(text, g_ws, error) &&
                      g_ws.tire.Configure(g_ws.model, setup.config, setup.dt) == Status::kOk;
  const std::size_t load_stack = bm::StackUsedBelow(sp);
  TARGET_EXPECT(loaded);
  if (!loaded) return;
  // Every step of the manoeuvre, timed as one run, the empty loop subtracted.
  bm::PaintStack();
  sp = bm::StackPointer();
  std::uint32_t t0 = bm::TickCounter();
  StepAll(g_ws.tire, n);
  const std::uint32_t step_ticks = bm::TicksSince(t0);
  const std::size_t step_stack = bm::StackUsedBelow(sp);
  t0 = bm::TickCounter();
  NoStepAll(g_ws.tire, n);
  const std::uint32_t loop_ticks = bm::TicksSince(t0);
  // The slowest single step (to the tick: +-1 tick of quantisation).
  TARGET_EXPECT(g_ws.tire.Configure(g_ws.model, setup.config, setup.dt) == Status::kOk);
  std::uint32_t worst_ticks = 0;
  std::size_t in_contact = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t s0 = bm::TickCounter();
    static_cast<void>(StepTire(g_ws.tire, g_inputs[i], g_out));
    const std::uint32_t t = bm::TicksSince(s0);
    worst_ticks = t > worst_ticks ? t : worst_ticks;
    in_contact += g_ws.tire.state().in_contact != 0 ? 1u : 0u;
  }
  TARGET_EXPECT(step_ticks > loop_ticks);
  TARGET_EXPECT(in_contact > n / 2);  // the budget is for a tyre on the road
  TARGET_EXPECT(step_stack > 0 && step_stack < bm::StackSize() / 2);
  const double mean = (step_ticks - loop_ticks) * per_tick / static_cast<double>(n);
  Budget("step_instructions", c.tyre, static_cast<std::uint64_t>(mean + 0.5));
  Budget("step_instructions_max", c.tyre, static_cast<std::uint64_t>(worst_ticks * per_tick + 0.5));
  Budget("step_stack_bytes", c.tyre, step_stack);
  Budget("startup_stack_bytes", c.tyre, load_stack);
}

}  // namespace

int TargetTest() noexcept {
  const bool has_dwt = bm::StartCycleCounter();
  const std::uint32_t c0 = bm::CycleCount();
  Spin(1000);
  Print(has_dwt ? "DWT cycle counter: present, " : "DWT cycle counter: absent, ");
  Print("counted ");
  PrintUnsigned(bm::CycleCount() - c0);
  Print(" cycles over a 2000-instruction loop (QEMU does not model cycles)\n");
  bm::StartTickCounter();
  const double per_tick = InstructionsPerTick();
  Print("instructions per SysTick tick (icount): ");
  PrintFixed(per_tick, 3);
  Print("\n");
  // -icount shift=0 and a 25 MHz core clock: 40 instructions per tick, exactly.
  TARGET_EXPECT(per_tick > 39.99 && per_tick < 40.01);
  Budget("sizeof_Tire", nullptr, sizeof(Tire));
  Budget("sizeof_Model", nullptr, sizeof(Model));
  Budget("sizeof_tir_Document", nullptr, sizeof(tir::Document));
  Budget("sizeof_StepOutput", nullptr, sizeof(StepOutput));
  Budget("sizeof_WheelInput", nullptr, sizeof(WheelInput));
  Budget("sizeof_TireState", nullptr, sizeof(TireState));
  Budget("stack_region_bytes", nullptr, bm::StackSize());
  for (const Case& c : kCases) MeasureTyre(c, per_tick);
  return Finish("budget");
}

}  // namespace rtire::target
