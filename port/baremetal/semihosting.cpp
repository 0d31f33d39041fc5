// ARM semihosting (the debugger's or QEMU's console and exit): `bkpt 0xab` with the operation
// in r0 and its argument in r1. QEMU needs -semihosting-config enable=on,target=native.
#include "rtire/port/baremetal.h"

namespace rtire::port::baremetal {
namespace {

constexpr int kSysWrite0 = 0x04;
constexpr int kSysExitExtended = 0x20;
constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;

int Semihost(int operation, const void* argument) noexcept {
  register int r0 asm("r0") = operation;
  register const void* r1 asm("r1") = argument;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void Write(const char* text) noexcept { static_cast<void>(Semihost(kSysWrite0, text)); }

void Exit(int code) noexcept {
  // SYS_EXIT_EXTENDED (semihosting 2.0): a block {reason, status}, so the status reaches the host.
  const std::uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<std::uint32_t>(code)};
  static_cast<void>(Semihost(kSysExitExtended, block));
  for (;;) {
  }
}

}  // namespace rtire::port::baremetal
