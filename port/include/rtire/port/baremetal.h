// rtire port, bare-metal Cortex-M (port/baremetal/): semihosting output and exit, the cycle and
// tick counters, and stack painting. Used by the target tests and budgets (tests/target/), never
// by the core. The startup code (vector table, reset handler) needs no declarations here.
#pragma once

#include <cstddef>
#include <cstdint>

namespace rtire::port::baremetal {

/// Writes a NUL-terminated text to the debugger or QEMU's standard output (semihosting SYS_WRITE0).
void Write(const char* text) noexcept;

/// Ends the program with an exit status (semihosting SYS_EXIT_EXTENDED): QEMU exits with `code`.
[[noreturn]] void Exit(int code) noexcept;

/// Starts the DWT cycle counter; false when the core has none (DWT_CTRL.NOCYCCNT or no DWT).
/// Under QEMU the counter reads 0: cycles need real hardware.
bool StartCycleCounter() noexcept;

/// DWT_CYCCNT: core clock cycles since StartCycleCounter, modulo 2^32.
std::uint32_t CycleCount() noexcept;

/// Starts SysTick free-running on the core clock (24-bit, no interrupt).
void StartTickCounter() noexcept;

/// SysTick's current value (counts down, modulo 2^24).
std::uint32_t TickCounter() noexcept;

/// Core-clock ticks from `start` (a TickCounter value) to now, modulo 2^24 (intervals must be
/// shorter than 2^24 ticks).
std::uint32_t TicksSince(std::uint32_t start) noexcept;

/// The current stack pointer.
std::uintptr_t StackPointer() noexcept;

/// Fills the free stack (from the bottom of the stack region to a little below the caller's
/// frame) with a known pattern.
void PaintStack() noexcept;

/// Bytes of stack used below `sp` since PaintStack: `sp` minus the lowest overwritten address.
std::size_t StackUsedBelow(std::uintptr_t sp) noexcept;

/// Size of the stack region, bytes (linker script).
std::size_t StackSize() noexcept;

}  // namespace rtire::port::baremetal
