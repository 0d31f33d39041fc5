// The DWT cycle counter and SysTick, and stack painting (ARMv7-M system registers).
#include "rtire/port/baremetal.h"

extern "C" {
extern std::uint32_t __stack_bottom;  // cortex-m.ld
extern std::uint32_t __stack_top;
}

namespace rtire::port::baremetal {
namespace {

volatile std::uint32_t& Register(std::uintptr_t address) noexcept {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}

constexpr std::uintptr_t kDemcr = 0xE000EDFC;      // debug exception and monitor control
constexpr std::uint32_t kDemcrTrcena = 1u << 24;  // enables DWT and ITM
constexpr std::uintptr_t kDwtCtrl = 0xE0001000;
constexpr std::uintptr_t kDwtCyccnt = 0xE0001004;
constexpr std::uint32_t kDwtCtrlCyccntena = 1u << 0;
constexpr std::uint32_t kDwtCtrlNocyccnt = 1u << 25;
constexpr std::uintptr_t kSystCsr = 0xE000E010;
constexpr std::uintptr_t kSystRvr = 0xE000E014;
constexpr std::uintptr_t kSystCvr = 0xE000E018;
constexpr std::uint32_t kSysTickMask = 0x00FFFFFF;
constexpr std::uint32_t kStackPattern = 0xA5C3F00Du;
// Left unpainted below the painting function's own frame.
constexpr std::uintptr_t kPaintMargin = 64;

}  // namespace

bool StartCycleCounter() noexcept {
  Register(kDemcr) = Register(kDemcr) | kDemcrTrcena;
  if ((Register(kDwtCtrl) & kDwtCtrlNocyccnt) != 0) return false;
  Register(kDwtCyccnt) = 0;
  Register(kDwtCtrl) = Register(kDwtCtrl) | kDwtCtrlCyccntena;
  return true;
}

std::uint32_t CycleCount() noexcept { return Register(kDwtCyccnt); }

void StartTickCounter() noexcept {
  Register(kSystCsr) = 0;
  Register(kSystRvr) = kSysTickMask;
  Register(kSystCvr) = 0;              // any write clears the current value
  Register(kSystCsr) = 1u << 2 | 1u;   // CLKSOURCE = core clock, ENABLE, no interrupt
}

std::uint32_t TickCounter() noexcept { return Register(kSystCvr) & kSysTickMask; }

std::uint32_t TicksSince(std::uint32_t start) noexcept {
  return (start - TickCounter()) & kSysTickMask;
}

std::uintptr_t StackPointer() noexcept {
  std::uintptr_t sp = 0;
  asm volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

void PaintStack() noexcept {
  const std::uintptr_t end = StackPointer() - kPaintMargin;
  for (std::uintptr_t a = reinterpret_cast<std::uintptr_t>(&__stack_bottom); a < end; a += 4)
    *reinterpret_cast<volatile std::uint32_t*>(a) = kStackPattern;
}

std::size_t StackUsedBelow(std::uintptr_t sp) noexcept {
  std::uintptr_t a = reinterpret_cast<std::uintptr_t>(&__stack_bottom);
  while (a < sp && *reinterpret_cast<volatile std::uint32_t*>(a) == kStackPattern) a += 4;
  return a < sp ? sp - a : 0;
}

std::size_t StackSize() noexcept {
  return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(&__stack_top) -
                                  reinterpret_cast<std::uintptr_t>(&__stack_bottom));
}

}  // namespace rtire::port::baremetal
