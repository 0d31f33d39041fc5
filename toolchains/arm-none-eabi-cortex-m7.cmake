# Bare-metal Cortex-M7 with the double-precision FPU (FPv5-D16), the double build of the core.
# QEMU's mps2-an500 board models this core with a working double FPU (docs/embedded.md), so the
# core's doubles are hardware vmul.f64 / vdiv.f64 / vsqrt.f64, IEEE-exact like x86-64's SSE2.
# Tests run under qemu-system-arm (tests/target/).
set(RTIRE_CPU_FLAGS "-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb")
set(RTIRE_BAREMETAL_BOARD "mps2-an500" CACHE STRING "QEMU board (linker script port/baremetal/<board>.ld)")
set(RTIRE_QEMU_CPU "cortex-m7" CACHE STRING "qemu-system-arm -cpu")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
