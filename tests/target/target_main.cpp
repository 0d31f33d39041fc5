// The entry of every target program (startup.cpp calls rtire_app_main): the harness writes
// through semihosting, the program's TargetTest() runs its checks and returns Finish()'s status,
// which becomes QEMU's exit status.
#include "harness.h"
#include "rtire/port/baremetal.h"

namespace rtire::target {
int TargetTest() noexcept;
}

extern "C" int rtire_app_main() {
  rtire::target::SetSink(rtire::port::baremetal::Write);
  return rtire::target::TargetTest();
}
