# Bare-metal Cortex-M4F (single-precision FPU, FPv4-SP-D16), the float build of the core
# (preset cortex-m4f sets RTIRE_REAL=float). The FPU has no double instructions: the few doubles
# left in the core (load-time parameter arithmetic) are newlib/libgcc software, IEEE-exact.
# Tests run under qemu-system-arm on the mps2-an386 board (tests/target/).
set(RTIRE_CPU_FLAGS "-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard -mthumb")
set(RTIRE_BAREMETAL_BOARD "mps2-an386" CACHE STRING "QEMU board (linker script port/baremetal/<board>.ld)")
set(RTIRE_QEMU_CPU "cortex-m4" CACHE STRING "qemu-system-arm -cpu")
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi-common.cmake)
