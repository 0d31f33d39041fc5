# Shared part of the bare-metal Cortex-M toolchains (Debian's gcc-arm-none-eabi with newlib).
# The including file sets RTIRE_CPU_FLAGS, RTIRE_BAREMETAL_BOARD and RTIRE_QEMU_CPU.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
# No OS to link a try-compile program against: try-compiles build static libraries.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
# One section per function and object: the linker drops what is unused and the map file gives
# the size of each law.
set(CMAKE_C_FLAGS_INIT "${RTIRE_CPU_FLAGS} -ffunction-sections -fdata-sections")
# -fcallgraph-info: each object's call graph with frame sizes (.ci files), for the static
# worst-case stack of Tire::Step (tests/target/stack_callgraph.py).
set(CMAKE_CXX_FLAGS_INIT "${RTIRE_CPU_FLAGS} -ffunction-sections -fdata-sections -fcallgraph-info=su,da")
set(CMAKE_ASM_FLAGS_INIT "${RTIRE_CPU_FLAGS}")
# Eigen is header-only: the host's headers and CMake package are used as they are.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(RTIRE_PORT baremetal CACHE STRING "platform backend")
# Every target program runs under QEMU with semihosting (output, exit status) and a
# deterministic instruction count (-icount shift=0: one instruction per virtual nanosecond).
set(CMAKE_CROSSCOMPILING_EMULATOR
    qemu-system-arm;-M;${RTIRE_BAREMETAL_BOARD};-cpu;${RTIRE_QEMU_CPU};-nographic;
    -semihosting-config;enable=on,target=native;-icount;shift=0;-kernel)
