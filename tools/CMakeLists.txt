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

add_library(rtire_tools_lib STATIC
  rtire/tyre_source.cpp
  rtire/text_file.cpp
  rtire/csv_io.cpp
  rtire/eval_cmd.cpp
  rtire/tir_cmd.cpp
  rtire/mf_grade.cpp
  rtire/export_model_cmd.cpp
  rtire/blob_c_source.cpp
  rtire/replay_log.cpp
  rtire/replay_cmd.cpp
  rtire/rig_cmd.cpp
  rtire/report_cmd.cpp
  rtire/cli_parse.cpp
  rtire/drive_cmd.cpp
  rtire/road_cmd.cpp
  roads/road_make.cpp
  report/characteristics.cpp
  report/curves.cpp
  report/peak.cpp
  report/seed002.cpp
  report/writers.cpp
  rig/rig.cpp
  rig/scenarios.cpp
  rig/law_traits.cpp
  rig/law_reference.cpp
  rig/svg.cpp
  vehicle/vehicle.cpp
  vehicle/single_track.cpp
  vehicle/quarter_car.cpp
  vehicle/two_track.cpp
  vehicle/drive.cpp
  ${RTIRE_BUILTIN_VEHICLES_CPP})
target_include_directories(rtire_tools_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtire_tools_lib PRIVATE rtire_cli11)
target_link_libraries(rtire_tools_lib PUBLIC rtire::core rtire::port rtire::crg rtire::builtin PRIVATE rtire_flags)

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
