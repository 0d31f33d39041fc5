# Host Clang: must give the same bits as GCC (see runtime determinism tests).
set(CMAKE_C_COMPILER clang)
set(CMAKE_CXX_COMPILER clang++)
set(RTIRE_PORT posix CACHE STRING "platform backend")
