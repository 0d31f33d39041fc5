# The rtire command-line tool: eval, tir check (and the rig / replay commands).
# The built-in default tyres: every data/tyres/*.tir compiled in as text.
file(GLOB RTIRE_BUILTIN_TIRS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/tyres/*.tir)
set(RTIRE_BUILTIN_CPP ${CMAKE_CURRENT_BINARY_DIR}/builtin_tyres_data.cpp)
set(_entries "")
foreach(f IN LISTS RTIRE_BUILTIN_TIRS)
  get_filename_component(stem ${f} NAME_WE)
  file(READ ${f} body)
  string(APPEND _entries "    {\"${stem}\", R\"rtire_tir(${body})rtire_tir\"},\n")
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/rtire/builtin_tyres_data.cpp.in ${RTIRE_BUILTIN_CPP} @ONLY)

add_library(rtire_tools_lib STATIC
  rtire/tyre_source.cpp
  rtire/text_file.cpp
  rtire/csv_io.cpp
  rtire/eval_cmd.cpp
  rtire/tir_cmd.cpp
  rtire/replay_log.cpp
  rtire/replay_cmd.cpp
  rtire/rig_cmd.cpp
  rig/rig.cpp
  rig/scenarios.cpp
  rig/law_traits.cpp
  rig/svg.cpp
  ${RTIRE_BUILTIN_CPP})
target_include_directories(rtire_tools_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtire_tools_lib PUBLIC rtire::core rtire::port PRIVATE rtire_flags)

add_executable(rtire rtire/main.cpp)
target_link_libraries(rtire PRIVATE rtire_tools_lib rtire_flags)
