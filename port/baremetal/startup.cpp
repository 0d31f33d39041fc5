// Bare-metal Cortex-M start-up: the vector table, the reset handler (FPU on, .data copied, .bss
// zeroed, static constructors run, rtire_app_main called, its return value the exit status) and the fault
// handlers (a message and exit status 3 instead of a silent hang). Section and symbol names are
// those of cortex-m.ld.
#include <cstdint>

#include "rtire/port/baremetal.h"

extern "C" {
// Linker script symbols (addresses only; never read as objects).
extern std::uint32_t __stack_top;
extern std::uint32_t __data_load;
extern std::uint32_t __data_start;
extern std::uint32_t __data_end;
extern std::uint32_t __bss_start;
extern std::uint32_t __bss_end;
using InitFunction = void (*)();
extern InitFunction __init_array_start[];
extern InitFunction __init_array_end[];

// The program's entry (C++ may not call main): its return value is the exit status.
int rtire_app_main();
[[noreturn]] void rtire_reset_handler();
// newlib's __libc_fini_array (pulled in by some libc objects) needs these two.
void _init() {}
void _fini() {}
}

namespace {

using Handler = void (*)();

// CPACR: CP10 and CP11 full access. The FPU must be on before the first floating-point
// instruction, or the core locks up on it.
void EnableFpu() {
  volatile std::uint32_t& cpacr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  cpacr = cpacr | (0xFu << 20);
  asm volatile("dsb\n\tisb" ::: "memory");
}

[[noreturn]] void Fault(const char* what) {
  rtire::port::baremetal::Write(what);
  rtire::port::baremetal::Exit(3);
}

void NmiHandler() { Fault("fault: NMI\n"); }
void HardFaultHandler() { Fault("fault: HardFault\n"); }
void MemManageHandler() { Fault("fault: MemManage\n"); }
void BusFaultHandler() { Fault("fault: BusFault\n"); }
void UsageFaultHandler() { Fault("fault: UsageFault\n"); }
void UnexpectedHandler() { Fault("fault: unexpected exception or interrupt\n"); }

}  // namespace

extern "C" [[noreturn]] void rtire_reset_handler() {
  EnableFpu();
  // Plain loops, not memcpy/memset: nothing that might touch the FPU or the stack protector
  // runs before the FPU is on.
  const std::uint32_t* src = &__data_load;
  for (std::uint32_t* dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = &__bss_start; dst < &__bss_end;) *dst++ = 0;
  for (InitFunction* f = __init_array_start; f < __init_array_end; ++f) (*f)();
  rtire::port::baremetal::Exit(rtire_app_main());
}

// Word 0 the initial stack pointer, word 1 the reset handler, then the ARMv7-M exceptions.
// 16 interrupt lines are enough for the boards here (none is enabled). The link pulls this file
// in through -u rtire_reset_handler (CMakeLists.txt).
__attribute__((section(".vectors"), used)) const Handler kVectorTable[16 + 16] = {
    reinterpret_cast<Handler>(&__stack_top),
    rtire_reset_handler,
    NmiHandler,
    HardFaultHandler,
    MemManageHandler,
    BusFaultHandler,
    UsageFaultHandler,
    nullptr, nullptr, nullptr, nullptr,  // reserved
    UnexpectedHandler,                   // SVCall
    UnexpectedHandler,                   // DebugMonitor
    nullptr,                             // reserved
    UnexpectedHandler,                   // PendSV
    UnexpectedHandler,                   // SysTick (never enabled: the tick counter free-runs)
    UnexpectedHandler, UnexpectedHandler, UnexpectedHandler, UnexpectedHandler,
    UnexpectedHandler, UnexpectedHandler, UnexpectedHandler, UnexpectedHandler,
    UnexpectedHandler, UnexpectedHandler, UnexpectedHandler, UnexpectedHandler,
    UnexpectedHandler, UnexpectedHandler, UnexpectedHandler, UnexpectedHandler,
};

// abort(): libstdc++'s -fno-exceptions paths (std::__throw_*, unreachable cases of
// std::from_chars) end here. newlib's abort raises a signal, and newlib's signal table is
// allocated with malloc: this one reports and exits instead (status 134, as SIGABRT on a host).
extern "C" [[noreturn]] void abort() {
  rtire::port::baremetal::Write("abort\n");
  rtire::port::baremetal::Exit(134);
}
