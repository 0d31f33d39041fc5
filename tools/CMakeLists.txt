# The rtire command-line tool: eval, tir check (and the rig / replay commands).
add_library(rtire_tools_lib STATIC
  rtire/tyre_source.cpp
  rtire/csv_io.cpp
  rtire/eval_cmd.cpp
  rtire/tir_cmd.cpp
  rtire/replay_log.cpp
  rtire/replay_cmd.cpp
  rtire/rig_cmd.cpp
  rig/rig.cpp
  rig/scenarios.cpp
  rig/law_traits.cpp
  rig/svg.cpp)
target_include_directories(rtire_tools_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtire_tools_lib PUBLIC rtire::core rtire::port rtire::builtin PRIVATE rtire_flags)

add_executable(rtire rtire/main.cpp)
target_link_libraries(rtire PRIVATE rtire_tools_lib rtire_flags)

# fmu_check: the FMI 2.0 importer that checks rtire_tyre.fmu (port/fmi).
add_subdirectory(fmu_check)
