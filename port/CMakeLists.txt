# rtire::port: what touches a platform (files, clocks). One backend per RTIRE_PORT.
if(RTIRE_PORT STREQUAL "baremetal")
  add_subdirectory(baremetal)  # startup, linker scripts, semihosting, no-heap link rules
  return()
endif()
file(GLOB RTIRE_PORT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${RTIRE_PORT}/*.cpp)
add_library(rtire_port ${RTIRE_PORT_SOURCES})
add_library(rtire::port ALIAS rtire_port)
target_include_directories(rtire_port PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rtire_port PRIVATE rtire_flags)
# rt.cpp (threads, SCHED_FIFO, mlockall, clock_nanosleep) needs the platform's thread library.
find_package(Threads REQUIRED)
target_link_libraries(rtire_port PUBLIC Threads::Threads)
