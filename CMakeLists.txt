# rtire: real-time tyre models. Top-level build.
# Layout: core/ (portable, pure), port/ (platform), tools/ (rtire CLI), tests/, bench/.
cmake_minimum_required(VERSION 3.25)
project(rtire VERSION 0.1.0 LANGUAGES C CXX)

set(RTIRE_PORT "posix" CACHE STRING "Platform backend under port/")
# Bare metal (toolchains/arm-none-eabi-*.cmake): no OS for the rtire tool, Google Benchmark or
# googletest; RTIRE_BUILD_TESTS builds the target tests of tests/target/ instead.
if(RTIRE_PORT STREQUAL "baremetal")
  set(_rtire_host_parts OFF)
else()
  set(_rtire_host_parts ON)
endif()
option(RTIRE_BUILD_TESTS "Build the tests (googletest on hosts, tests/target/ on bare metal)" ON)
option(RTIRE_BUILD_BENCH "Build the Google Benchmark programs" ${_rtire_host_parts})
option(RTIRE_BUILD_TOOLS "Build the rtire command-line tool" ${_rtire_host_parts})
option(RTIRE_BUILD_FMU "Build rtire_tyre.fmu (FMI 2.0 co-simulation) and its importer check" ${_rtire_host_parts})
set(RTIRE_REAL "double" CACHE STRING "Scalar type of the core (double is the reference; float builds too)")
set_property(CACHE RTIRE_REAL PROPERTY STRINGS double float)
set(RTIRE_SANITIZE "" CACHE STRING "Sanitizers for every target, as -fsanitize= takes them (asan preset: address,undefined)")
option(RTIRE_BUILD_FUZZ "Build the libFuzzer targets in tests/fuzz (Clang only)" OFF)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(cmake/ci.cmake)  # rtire_require_under_ci: under CI=true a missing tool fails the configure

# Every library is position-independent (the C ABI's shared library carries the core inside it)
# and exports nothing by default: librtire.so's only public names are rtire_* (port/capi).
if(NOT RTIRE_PORT STREQUAL "baremetal")  # bare metal links statically, at fixed addresses
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

# The one place the project's flags live. Determinism: no FMA contraction, no fast-math,
# so GCC, Clang and aarch64 builds agree bit for bit on the same inputs.
add_library(rtire_flags INTERFACE)
target_compile_features(rtire_flags INTERFACE cxx_std_17)
target_compile_options(rtire_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow -Wdouble-promotion
  -Wnon-virtual-dtor -Wold-style-cast -Werror
  -ffp-contract=off -fno-fast-math -fno-associative-math
  # PIC without symbol interposition: calls inside the library inline and bind as in an executable.
  -fno-semantic-interposition
  # GCC writes each function's frame and direct calls (*.ci beside the objects): the stack bound
  # of a step (tools/stack_usage.py, ctest stack_usage_step). Information only; same code.
  $<$<CXX_COMPILER_ID:GNU>:-fcallgraph-info=su>)
# Core only: no exceptions, no RTTI, Eigen may never allocate.
add_library(rtire_core_flags INTERFACE)
target_link_libraries(rtire_core_flags INTERFACE rtire_flags)
target_compile_options(rtire_core_flags INTERFACE -fno-exceptions -fno-rtti -Wfloat-equal)
# GCC on x86-64 zeroes each law call's 200-byte ForceOutput with `rep stos`, which is microcoded:
# about 15 ns of start-up per call on the benchmark machine (bench/README.md: the linear law
# 47 -> 31 ns per call). SSE stores instead, up to 512 bytes: a store strategy, not arithmetic,
# so the results are the same bits.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_compile_options(rtire_core_flags INTERFACE
    -mmemset-strategy=vector_loop:512:noalign,libcall:-1:noalign)
endif()

# Sanitizers (the asan preset): every target, including the tests and tools, so a finding
# anywhere stops the run (-fno-sanitize-recover=all: UBSan aborts instead of printing and going on).
if(RTIRE_SANITIZE)
  add_compile_options(-fsanitize=${RTIRE_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${RTIRE_SANITIZE} -fno-sanitize-recover=all)
endif()
# libFuzzer: every library is built with coverage instrumentation (fuzzer-no-link); only the
# fuzz targets link the fuzzer's main (tests/fuzz/CMakeLists.txt).
if(RTIRE_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RTIRE_BUILD_FUZZ needs Clang (libFuzzer): use the asan preset")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
# Shared libraries and the FMU are linked with --no-undefined, except in the sanitizer builds:
# there the sanitizer runtimes come with the executable that loads the library, so the
# library's references to them stay undefined until it is loaded.
if(RTIRE_SANITIZE OR RTIRE_BUILD_FUZZ)
  set(RTIRE_LINK_NO_UNDEFINED "")
else()
  set(RTIRE_LINK_NO_UNDEFINED "-Wl,--no-undefined")
endif()

include(GNUInstallDirs)
add_subdirectory(port)
add_subdirectory(core)
add_subdirectory(data)
# The replay-log reader: every build, the bare-metal target tests included (not only the tools).
add_subdirectory(tools/replay)
# rtire_tyre.fmu (port/fmi): the FMI 2.0 co-simulation FMU over the C ABI (double core, Linux).
if(RTIRE_BUILD_FMU AND RTIRE_REAL STREQUAL "double" AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_subdirectory(port/fmi)
endif()
# CLI11 (Debian libcli11-dev, header-only) parses the command lines of tools/ and bench/. Its
# headers sit in /usr/include, which a cross compiler must not search (the host's C library
# headers are there): only its CLI/ directory is exposed, through a link in the build tree.
if(RTIRE_BUILD_TOOLS OR RTIRE_BUILD_BENCH)
  find_path(RTIRE_CLI11_INCLUDE CLI/CLI.hpp REQUIRED)
  set(RTIRE_CLI11_LINK_DIR ${CMAKE_BINARY_DIR}/cli11-include)
  file(MAKE_DIRECTORY ${RTIRE_CLI11_LINK_DIR})
  file(CREATE_LINK ${RTIRE_CLI11_INCLUDE}/CLI ${RTIRE_CLI11_LINK_DIR}/CLI SYMBOLIC)
  add_library(rtire_cli11 INTERFACE)
  target_include_directories(rtire_cli11 SYSTEM INTERFACE ${RTIRE_CLI11_LINK_DIR})
endif()
if(RTIRE_BUILD_TOOLS)
  add_subdirectory(tools)
  # rtire for Python (port/python: the pybind11 module over the tools' drive and rig libraries;
  # gcc preset only, CMakeLists.txt there says why). Before tests/, which runs its pytest suite.
  if(TARGET rtire_c_static)
    add_subdirectory(port/python)
  endif()
endif()
if(RTIRE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RTIRE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
include(cmake/install.cmake)
