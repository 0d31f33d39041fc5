# fmu_check: the in-tree FMI 2.0 importer that checks rtire_tyre.fmu (run by ctest: fmu_check,
# fmu_exports). It needs the host's tinyxml2 and CLI11 (Debian libtinyxml2-dev, libcli11-dev),
# so it is built only for the host, not in cross builds.
if(NOT TARGET rtire_fmu OR NOT TARGET rtire_c_shared)
  return()
endif()
if(CMAKE_CROSSCOMPILING)
  message(STATUS "fmu_check: not built when cross compiling (tinyxml2 is the host's)")
  return()
endif()
find_package(tinyxml2 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

# The tests' allocation guard (tests/support/alloc_guard.cpp) is linked in: its malloc, free,
# operator new, ... defined in this executable are the ones the dlopen'ed FMU resolves to.
add_executable(fmu_check fmu_check.cpp model_description.cpp fmu_binary.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/alloc_guard.cpp)
target_include_directories(fmu_check PRIVATE ${PROJECT_SOURCE_DIR}/port/fmi/include
  ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(fmu_check PRIVATE tinyxml2::tinyxml2 CLI11::CLI11 rtire_c_shared
  Eigen3::Eigen rtire_flags ${CMAKE_DL_LIBS})
# As in the test binaries: Eigen's runtime no-malloc switch, which AllocGuard turns on.
target_compile_definitions(fmu_check PRIVATE EIGEN_RUNTIME_NO_MALLOC)
target_compile_definitions(fmu_check PRIVATE RTIRE_FMU_PLATFORM="${RTIRE_FMU_PLATFORM}"
  RTIRE_CMAKE_COMMAND="${CMAKE_COMMAND}")
add_dependencies(fmu_check rtire_tyre_fmu)
