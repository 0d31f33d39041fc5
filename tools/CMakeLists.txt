# The rtire command-line tool: eval, tir check, rig, replay, report, drive.
# The built-in vehicles of `rtire drive`: every data/vehicles/*.tir compiled in as text.
file(GLOB RTIRE_BUILTIN_VEHICLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/data/vehicles/*.tir)
set(RTIRE_BUILTIN_VEHICLES_CPP ${CMAKE_CURRENT_BINARY_DIR}/builtin_vehicles_data.cpp)
set(_entries "")
foreach(f IN LISTS RTIRE_BUILTIN_VEHICLES)
  get_filename_component(stem ${f} NAME_WE)
  file(READ ${f} body)
  string(APPEND _entries "    {\"${stem}\", R\"rtire_tir(${body})rtire_tir\"},\n")
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/vehicle/builtin_vehicles_data.cpp.in ${RTIRE_BUILTIN_VEHICLES_CPP} @ONLY)

# tools/ is libraries, one per folder, and the `rtire` command (tools/rtire/): each command a
# thin CLI11 front end over them. A library links only what it uses:
#   rtire_tools_common  tools/rtire/{tyre_source,text_file,csv_io}: tyre specs, files, CSV
#   rtire_plot          tools/plot/: the SVG figures every command draws
#   rtire_replay_log    tools/replay/replay_log: recording and checking replay logs (the parser
#                       is rtire_replay, tools/replay/CMakeLists.txt, also built for the targets)
#   rtire_rig           tools/rig/: the virtual tyre test rig
#   rtire_vehicle       tools/vehicle/: the vehicle models (simulation), the manoeuvres, their
#                       verdicts and references
#   rtire_report        tools/report/: a tyre's characteristics
#   rtire_tools_lib     tools/rtire/ and tools/roads/: the commands, linking all of the above
add_library(rtire_tools_common STATIC rtire/tyre_source.cpp rtire/text_file.cpp rtire/csv_io.cpp)
target_include_directories(rtire_tools_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtire_tools_common PUBLIC rtire::core rtire::port rtire::builtin PRIVATE rtire_flags)

add_library(rtire_plot STATIC plot/svg.cpp)
target_include_directories(rtire_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtire_plot PRIVATE rtire_flags)

add_library(rtire_replay_log STATIC replay/replay_log.cpp)
target_link_libraries(rtire_replay_log PUBLIC rtire_replay rtire_tools_common PRIVATE rtire_flags)

add_library(rtire_rig STATIC rig/rig.cpp rig/scenarios.cpp rig/law_reference.cpp rig/cleat.cpp rig/ring_rig.cpp
  rig/checks.cpp)
target_link_libraries(rtire_rig PUBLIC rtire_tools_common PRIVATE rtire_flags)

add_library(rtire_vehicle STATIC
  vehicle/vehicle.cpp
  vehicle/single_track.cpp
  vehicle/quarter_car.cpp
  vehicle/two_track.cpp
  vehicle/sims.cpp
  vehicle/run_loop.cpp
  vehicle/drive_common.cpp
  vehicle/references.cpp
  vehicle/verdicts.cpp
  vehicle/manoeuvres.cpp
  ${RTIRE_BUILTIN_VEHICLES_CPP})
target_include_directories(rtire_vehicle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtire_vehicle PUBLIC rtire::core rtire::port PRIVATE rtire_flags)

add_library(rtire_report STATIC
  report/characteristics.cpp
  report/curves.cpp
  report/peak.cpp
  report/seed002.cpp
  report/writers.cpp)
target_link_libraries(rtire_report PUBLIC rtire_plot rtire_tools_common PRIVATE rtire_flags)

add_library(rtire_tools_lib STATIC
  rtire/eval_cmd.cpp
  rtire/tir_cmd.cpp
  rtire/mf_grade.cpp
  rtire/export_model_cmd.cpp
  rtire/blob_c_source.cpp
  rtire/replay_cmd.cpp
  rtire/rig_cmd.cpp
  rtire/report_cmd.cpp
  rtire/cli_parse.cpp
  rtire/drive_cmd.cpp
  rtire/road_cmd.cpp
  rtire/rig_cleat.cpp
  rtire/rig_ring.cpp
  roads/road_make.cpp
  roads/road_inputs.cpp)
target_link_libraries(rtire_tools_lib PRIVATE rtire_cli11)
target_link_libraries(rtire_tools_lib
  PUBLIC rtire_tools_common rtire_plot rtire_replay_log rtire_rig rtire_vehicle rtire_report
         rtire::core rtire::port rtire::crg rtire::builtin
  PRIVATE rtire_flags)

# rtire fit (tools/fit/, docs/fit.md) needs Ceres Solver (Debian libceres-dev, with glog and
# gflags). Only where it is found, and only in the native double-precision builds that build the
# tools without sanitizers: the gcc and clang presets. The cross (aarch64), sanitizer (asan) and
# fuzz builds have no Ceres built for them, and fitting is desktop work, never a target's.
if(NOT CMAKE_CROSSCOMPILING AND NOT RTIRE_SANITIZE AND NOT RTIRE_BUILD_FUZZ AND RTIRE_REAL STREQUAL "double")
  find_package(Ceres 2.0 QUIET)
  rtire_require_under_ci(Ceres_FOUND "Ceres Solver (libceres-dev, rtire fit and its Fit* tests)")
endif()
if(Ceres_FOUND)
  add_library(rtire_fit_lib STATIC
    fit/data.cpp
    fit/units.cpp
    fit/tydex.cpp
    fit/csv_data.cpp
    fit/prepare.cpp
    fit/stages.cpp
    fit/solver.cpp
    fit/synth.cpp
    fit/tir_writer.cpp
    fit/fit_report.cpp
    fit/fit_run.cpp
    rtire/fit_cmd.cpp)
  target_link_libraries(rtire_fit_lib PUBLIC rtire_tools_lib Ceres::ceres PRIVATE rtire_cli11 rtire_flags)
  message(STATUS "rtire fit: Ceres ${Ceres_VERSION} found, building the fit")
else()
  message(STATUS "rtire fit: not built (Ceres not found, or not a native gcc/clang host build)")
endif()

add_executable(rtire rtire/main.cpp)
target_link_libraries(rtire PRIVATE rtire_tools_lib rtire_flags)
if(TARGET rtire_fit_lib)
  target_link_libraries(rtire PRIVATE rtire_fit_lib)
  target_compile_definitions(rtire PRIVATE RTIRE_HAVE_FIT=1)
endif()

# fmu_check: the FMI 2.0 importer that checks rtire_tyre.fmu (port/fmi).
add_subdirectory(fmu_check)
