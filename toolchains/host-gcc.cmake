# Host GCC: the reference build.
set(CMAKE_C_COMPILER gcc)
set(CMAKE_CXX_COMPILER g++)
set(RTIRE_PORT posix CACHE STRING "platform backend")
