# rtire::port: what touches a platform (files, clocks). One backend per RTIRE_PORT.
if(RTIRE_PORT STREQUAL "baremetal")
  add_subdirectory(baremetal)  # startup, linker scripts, semihosting, no-heap link rules
  return()
endif()
file(GLOB RTIRE_PORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${RTIRE_PORT}/*.cpp)
add_library(rtire_port ${RTIRE_PORT_SOURCES})
add_library(rtire::port ALIAS rtire_port)
set_target_properties(rtire_port PROPERTIES EXPORT_NAME port)
target_include_directories(rtire_port PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rtire_port PRIVATE $<BUILD_INTERFACE:rtire_flags>)
# rt.cpp (threads, SCHED_FIFO, mlockall, clock_nanosleep) needs the platform's thread library.
find_package(Threads REQUIRED)
target_link_libraries(rtire_port PUBLIC Threads::Threads)

# rtire::crg: OpenCRG files (read LRFI/LDFI/KRBI/KDBI, write LDFI/KDBI) and the storage of a
# core GridRoad. Here, not in tools/: the C ABI and the FMU load a road file at create.
add_library(rtire_crg crg/crg_file.cpp)
add_library(rtire::crg ALIAS rtire_crg)
target_include_directories(rtire_crg PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rtire_crg PUBLIC rtire_core PRIVATE $<BUILD_INTERFACE:rtire_flags>)

# The C ABI (capi/, header include/rtire/rtire.h) over the double core:
#   rtire::c         librtire.so, SONAME librtire.so.<RTIRE_ABI_VERSION>; only rtire_* exported
#   rtire::c_static  librtire.a (the same functions; link rtire::core, port, builtin with it)
if(RTIRE_REAL STREQUAL "double")
  # Read at configure time (the SONAME): a changed rtire.h re-runs the configure.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/rtire/rtire.h)
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/rtire/rtire.h _abi REGEX "^#define RTIRE_ABI_VERSION [0-9]+")
  string(REGEX REPLACE "^#define RTIRE_ABI_VERSION ([0-9]+).*" "\\1" RTIRE_ABI_VERSION "${_abi}")
  set(RTIRE_ABI_VERSION ${RTIRE_ABI_VERSION} PARENT_SCOPE)
  foreach(kind SHARED STATIC)
    string(TOLOWER ${kind} k)
    set(t rtire_c_${k})
    add_library(${t} ${kind} capi/rtire_c.cpp)
    target_include_directories(${t} PUBLIC
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_compile_definitions(${t} PRIVATE RTIRE_VERSION_STRING="${PROJECT_VERSION}")
    set_target_properties(${t} PROPERTIES OUTPUT_NAME rtire C_VISIBILITY_PRESET hidden
      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  endforeach()
  # The shared library carries the core inside it; a version script keeps every C++ symbol local.
  target_link_libraries(rtire_c_shared PRIVATE rtire_core rtire_port rtire_builtin
    $<BUILD_INTERFACE:rtire_core_flags>)
  target_link_options(rtire_c_shared PRIVATE
    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/capi/rtire.map ${RTIRE_LINK_NO_UNDEFINED})
  set_target_properties(rtire_c_shared PROPERTIES EXPORT_NAME c
    VERSION ${RTIRE_ABI_VERSION}.${PROJECT_VERSION_MINOR}.${PROJECT_VERSION_PATCH}
    SOVERSION ${RTIRE_ABI_VERSION} LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/capi/rtire.map)
  target_link_libraries(rtire_c_static PUBLIC rtire_core rtire_port rtire_builtin
    PRIVATE $<BUILD_INTERFACE:rtire_core_flags>)
  set_target_properties(rtire_c_static PROPERTIES EXPORT_NAME c_static)
  add_library(rtire::c ALIAS rtire_c_shared)
  add_library(rtire::c_static ALIAS rtire_c_static)
endif()

# The STI tyre (sti/, docs/sti.md): librtire_sti.so with the TYR501 entry for ADAMS-style hosts,
# the core inside it, only tyr501_, TYR501 and rtire_flat_road_ exported (a version script).
if(RTIRE_REAL STREQUAL "double")
  add_library(rtire_sti SHARED sti/rtire_sti.cpp)
  set_target_properties(rtire_sti PROPERTIES OUTPUT_NAME rtire_sti CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sti/rtire_sti.map)
  target_include_directories(rtire_sti PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(rtire_sti PRIVATE rtire_core rtire_port rtire_builtin
    $<BUILD_INTERFACE:rtire_core_flags>)
  target_link_options(rtire_sti PRIVATE
    -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/sti/rtire_sti.map ${RTIRE_LINK_NO_UNDEFINED})
endif()
