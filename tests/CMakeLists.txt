# Tests: googletest, run by ctest. Tests reading ../shared/data skip with a message when absent (a
# user's clone) and fail under CI=true (support/shared_data.h).
# Bare metal has no googletest: the target harness of tests/target/ runs under qemu-system-arm.
if(RTIRE_PORT STREQUAL "baremetal")
  add_subdirectory(target)
  return()
endif()
if(RTIRE_GTEST_FROM_SOURCE)
  # Cross builds: Debian's googletest source package, built for the target.
  set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
  set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
  add_subdirectory(/usr/src/googletest ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)
  if(NOT TARGET GTest::gtest)
    add_library(GTest::gtest ALIAS gtest)
    add_library(GTest::gtest_main ALIAS gtest_main)
  endif()
else()
  find_package(GTest REQUIRED)
endif()
include(GoogleTest)

get_filename_component(RTIRE_SHARED_DATA_DEFAULT "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)

# Test-side helpers (may allocate). Flags: the project's, with exceptions (gtest needs them).
add_library(rtire_test_support STATIC
  support/shared_data.cpp support/csv.cpp support/tyres.cpp)
target_include_directories(rtire_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtire_test_support PUBLIC rtire::core rtire::port GTest::gtest rtire_flags)
target_compile_definitions(rtire_test_support PRIVATE
  RTIRE_SHARED_DATA_DEFAULT="${RTIRE_SHARED_DATA_DEFAULT}")
target_compile_definitions(rtire_test_support PUBLIC
  RTIRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Eigen's checks live in the test translation units despite NDEBUG: support/alloc_guard.h, included
# first in every test TU, defines eigen_assert to count a failed check (the no-malloc one
# included) in the allocation guard.
target_compile_options(rtire_test_support PUBLIC
  -include ${CMAKE_CURRENT_SOURCE_DIR}/support/alloc_guard.h)

# One test binary per area; alloc_guard.cpp interposes the C allocator and replaces every
# operator new/delete in each binary that links it.
function(rtire_add_test name)
  add_executable(${name} ${ARGN} support/alloc_guard.cpp)
  target_link_libraries(${name} PRIVATE rtire_test_support GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 DISCOVERY_MODE PRE_TEST)
  set_property(GLOBAL APPEND PROPERTY RTIRE_TEST_BINARIES "$<TARGET_FILE:${name}>")
endfunction()

# The model blob (core/include/rtire/model_blob.h), in the double and the float build: with the
# committed array of the target tests for this build's Real, compiled as C (its own flags: the
# test flags are C++'s), and the C source writer of `rtire tir export-model --format c`.
function(rtire_add_model_blob_test)
  if(RTIRE_REAL STREQUAL "float")
    set(array ${PROJECT_SOURCE_DIR}/tests/target/models/harty_car_float.c)
  else()
    set(array ${PROJECT_SOURCE_DIR}/tests/target/models/harty_car_double.c)
  endif()
  add_library(rtire_committed_model_array OBJECT ${array})
  set_target_properties(rtire_committed_model_array PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(rtire_committed_model_array PRIVATE -Wall -Wextra -Wpedantic -Werror)
  rtire_add_test(test_model_blob models/test_model_blob.cpp
    ${PROJECT_SOURCE_DIR}/tools/rtire/blob_c_source.cpp $<TARGET_OBJECTS:rtire_committed_model_array>)
  target_include_directories(test_model_blob PRIVATE ${PROJECT_SOURCE_DIR}/tools)
endfunction()

# docs/verification.md: every test its claims table names exists in this build (call last).
function(rtire_add_verification_doc_test mode)
  get_property(bins GLOBAL PROPERTY RTIRE_TEST_BINARIES)
  string(REPLACE ";" "," bins "${bins}")
  string(REPLACE ";" "," emulator "${CMAKE_CROSSCOMPILING_EMULATOR}")
  get_property(ctests DIRECTORY PROPERTY TESTS)  # the script tests (HeaderDeps.*, Registry.*)
  string(REPLACE ";" "," ctests "${ctests}")
  # Suites built only in some presets: the fit's (Fit*: Ceres, gcc and clang), the rig over
  # the public files (RigPublicFiles, RigInjected: native unsanitised hosts) and the allocation
  # probe's (CAllocProbe: gcc). A regular
  # expression of their prefixes; "" when every suite is here.
  set(absent_list "")
  if(NOT TARGET rtire_fit_lib)
    list(APPEND absent_list "Fit")
  endif()
  if(NOT TARGET test_rig_files)
    list(APPEND absent_list "RigPublicFiles[.]" "RigInjected[.]")
  endif()
  if(NOT TARGET test_capi_alloc_probe)  # the allocation probe: RTIRE_ALLOC_PROBES, gcc preset
    list(APPEND absent_list "CAllocProbe[.]")
  endif()
  set(absent "")
  if(absent_list)
    list(JOIN absent_list "|" absent)
    set(absent "(${absent})")
  endif()
  add_test(NAME Docs.VerificationTableNamesExistingTests
    COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/verification.md -DROOT=${PROJECT_SOURCE_DIR} -DMODE=${mode}
            -DBINARIES=${bins} -DEMULATOR=${emulator} -DCTESTS=${ctests} -DABSENT_PREFIX=${absent}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/determinism/check_verification_doc.cmake)
endfunction()

# The instruction counts are written in one place, docs/performance.md, made from the committed
# bench/results/instructions.csv (which bench_instruction_limits re-measures).
add_test(NAME Docs.PerformanceTableIsCurrent
  COMMAND python3 ${PROJECT_SOURCE_DIR}/bench/instructions_table.py
          ${PROJECT_SOURCE_DIR}/bench/results/instructions.csv --check ${PROJECT_SOURCE_DIR}/docs/performance.md)
# The roads' cost tables in docs/roads.md, made from the same CSV by bench/road_cost_table.py.
add_test(NAME Docs.RoadCostTablesAreCurrent
  COMMAND python3 ${PROJECT_SOURCE_DIR}/bench/road_cost_table.py
          ${PROJECT_SOURCE_DIR}/bench/results/instructions.csv --check ${PROJECT_SOURCE_DIR}/docs/roads.md)

# docs/embedded.md's budget tables, made from the Cortex-M measurements committed in
# tests/target/budget_measured.csv (which target_budget_limits re-measures on the target presets).
add_test(NAME Docs.EmbeddedBudgetTablesAreCurrent
  COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/target/budget_table.py
          ${PROJECT_SOURCE_DIR}/tests/target/budget_measured.csv --check ${PROJECT_SOURCE_DIR}/docs/embedded.md)

# The docs' lists of what the code enumerates: README's built-in tyres (data/tyres/*.tir) and
# docs/models.md's law names (the law list).
add_test(NAME Docs.ReadmeListsTheBuiltInTyres
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_lists.py ${PROJECT_SOURCE_DIR} builtins)
add_test(NAME Docs.ModelsNamesEveryLawOfTheList
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_lists.py ${PROJECT_SOURCE_DIR} laws)

# Determinism: no core object calls an inexact platform libm function (rmath.h): every room's
# library ('|' separates them on the command line).
add_test(NAME CoreObjects.NoInexactLibmSymbols
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM}
          "-DLIB=$<TARGET_FILE:rtire_math>|$<TARGET_FILE:rtire_laws>|$<TARGET_FILE:rtire_io>|$<TARGET_FILE:rtire_runtime>"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/determinism/check_libm_symbols.cmake)
add_test(NAME RoadsObjects.NoInexactLibmSymbols
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIB=$<TARGET_FILE:rtire_roads>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/determinism/check_libm_symbols.cmake)
if(RTIRE_BUILD_FUZZ AND TARGET rtire_tools_lib)
  add_subdirectory(fuzz)
endif()

if(RTIRE_REAL STREQUAL "float")
  # The float build runs its own checks (float accuracy); the reference suites are double-only.
  rtire_add_test(test_float float/test_float_build.cpp)
  target_compile_options(test_float PRIVATE -Wno-conversion -Wno-double-promotion -Wno-float-conversion)
  target_compile_options(rtire_test_support PRIVATE -Wno-conversion -Wno-double-promotion -Wno-float-conversion)
  # The float goldens of the Cortex-M4F replay, written and checked with the target's replay code.
  rtire_add_test(test_float_replay float/test_float_replay.cpp
    target/replay.cpp target/harness.cpp)
  target_link_libraries(test_float_replay PRIVATE rtire_replay)
  rtire_add_model_blob_test()
  rtire_add_verification_doc_test(float)
  return()
endif()

rtire_add_test(test_rmath math/test_rmath.cpp math/test_rmath_float.cpp debug/test_debug_checks.cpp)
rtire_add_model_blob_test()

rtire_add_test(test_harty
  harty/test_harty_tables.cpp
  harty/test_harty_edges.cpp
  harty/test_harty_properties.cpp
  harty/test_harty_load.cpp)

rtire_add_test(test_tir
  tir/test_tir.cpp
  tir/test_tir_limits.cpp)

if(TARGET rtire_tools_lib)
  # `rtire tir export-model --format c` at build time, compiled as C11 into test_tools (the C
  # source must compile; tools/test_export_model.cpp checks its bytes). Only where the tool can
  # write blobs: GCC (WriteModelBlob needs __builtin_clear_padding; Clang 14 has none).
  set(RTIRE_CLI_EXPORTED_C ${CMAKE_CURRENT_BINARY_DIR}/exported/harty_car_cli.c)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set(RTIRE_CLI_EXPORTED_C ${CMAKE_CURRENT_BINARY_DIR}/exported/no_cli_export.c)
    file(WRITE ${RTIRE_CLI_EXPORTED_C} "/* this compiler's rtire tool cannot export model blobs */\ntypedef int rtire_no_cli_export;\n")
  else()
  add_custom_command(OUTPUT ${RTIRE_CLI_EXPORTED_C}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/exported
    COMMAND ${CMAKE_CROSSCOMPILING_EMULATOR} $<TARGET_FILE:rtire> tir export-model builtin:harty_car
            --format c --name rtire_test_cli_harty_car -o ${RTIRE_CLI_EXPORTED_C}
    DEPENDS rtire VERBATIM)
  endif()
  add_library(rtire_cli_exported_array OBJECT ${RTIRE_CLI_EXPORTED_C})
  set_target_properties(rtire_cli_exported_array PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(rtire_cli_exported_array PRIVATE -Wall -Wextra -Wpedantic -Werror)
  rtire_add_test(test_tools
    tools/test_eval.cpp
    tools/test_report.cpp
    tools/test_input_limits.cpp
    tools/test_export_model.cpp
    tools/test_tir_grade.cpp
    $<TARGET_OBJECTS:rtire_cli_exported_array>)
  target_link_libraries(test_tools PRIVATE rtire_tools_lib)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_definitions(test_tools PRIVATE RTIRE_HAVE_CLI_EXPORT=1)
  endif()
  # tinyxml2 (Debian libtinyxml2-dev) checks that the report's SVGs are well-formed XML. Not
  # installed for a cross target: there the test checks the files without parsing them.
  find_path(RTIRE_TINYXML2_INCLUDE tinyxml2.h)
  find_library(RTIRE_TINYXML2_LIB tinyxml2)
  if(RTIRE_TINYXML2_INCLUDE AND RTIRE_TINYXML2_LIB AND NOT CMAKE_CROSSCOMPILING)
    target_link_libraries(test_tools PRIVATE ${RTIRE_TINYXML2_LIB})
    target_compile_definitions(test_tools PRIVATE RTIRE_HAVE_TINYXML2=1)
  endif()
endif()

# rtire fit (tools/fit): where the tool builds it (Ceres found; the gcc and clang presets). The
# fits are small (a few thousand points) so the binary runs in seconds.
if(TARGET rtire_fit_lib)
  rtire_add_test(test_fit fit/test_fit_data.cpp fit/test_fit_solve.cpp)
  target_link_libraries(test_fit PRIVATE rtire_fit_lib)
  add_test(NAME FitExample.CommandWritesACheckedTirAndReport
    COMMAND ${CMAKE_COMMAND} -DRTIRE=$<TARGET_FILE:rtire> -DDATA=${PROJECT_SOURCE_DIR}/data/fit/mf61_car_sweeps.tdx
            -DOUT=${CMAKE_CURRENT_BINARY_DIR}/fit-example -P ${CMAKE_CURRENT_SOURCE_DIR}/fit/run_example.cmake)
endif()

# Every public header compiles on its own, with the core's flags (every room's headers).
set(RTIRE_CORE_ROOMS math laws io roads runtime)
set(RTIRE_PUBLIC_HEADERS "")
set(RTIRE_CORE_INCLUDES "")
foreach(room IN LISTS RTIRE_CORE_ROOMS)
  file(GLOB_RECURSE room_headers CONFIGURE_DEPENDS
    RELATIVE ${PROJECT_SOURCE_DIR}/core/${room}/include ${PROJECT_SOURCE_DIR}/core/${room}/include/rtire/*.h)
  list(APPEND RTIRE_PUBLIC_HEADERS ${room_headers})
  list(APPEND RTIRE_CORE_INCLUDES ${PROJECT_SOURCE_DIR}/core/${room}/include)
endforeach()
add_library(rtire_header_check OBJECT)
foreach(h IN LISTS RTIRE_PUBLIC_HEADERS)
  string(MAKE_C_IDENTIFIER ${h} id)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/header_check/${id}.cpp "#include <${h}>\n")
  target_sources(rtire_header_check PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/header_check/${id}.cpp)
endforeach()
target_link_libraries(rtire_header_check PRIVATE rtire::core rtire_core_flags)
# ... and the headers of the laws and the runtime do not include the .tir parser (only io's do).
file(GLOB RTIRE_LAW_HEADERS RELATIVE ${PROJECT_SOURCE_DIR}/core/laws/include
  ${PROJECT_SOURCE_DIR}/core/laws/include/rtire/*.h ${PROJECT_SOURCE_DIR}/core/laws/include/rtire/laws/*.h)
set(RTIRE_RUNTIME_HEADERS rtire/tire.h rtire/corner.h rtire/kinematics.h rtire/transient.h
  rtire/model_blob.h ${RTIRE_LAW_HEADERS})
add_test(NAME HeaderDeps.RuntimeHeadersDoNotIncludeTheParser
  COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER}
    "-DINCLUDES=${RTIRE_CORE_INCLUDES};$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>"
    "-DHEADERS=${RTIRE_RUNTIME_HEADERS}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/header_check/no_parser_in_runtime_headers.cmake)
# ... and a runtime-only program links rtire::runtime alone: the runtime needs no reader.
add_executable(runtime_only rooms/runtime_only.cpp)
target_link_libraries(runtime_only PRIVATE rtire::runtime rtire_flags)
add_test(NAME Rooms.RuntimeOnlyProgramLinksWithoutIo COMMAND runtime_only)
# ... and the laws are enumerated only by the law list.
add_test(NAME Registry.OnlyTheRegistryDispatchesOnTheKind
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/header_check/kind_dispatch_in_registry.cmake)

# Roads: the OpenCRG reader against the C library's heights, the grid, the cams (issue 27).
rtire_add_test(test_roads roads/test_roads_crg.cpp roads/test_roads_envelope.cpp roads/test_roads_runtime.cpp
  roads/test_roads_tire_contact.cpp)
target_link_libraries(test_roads PRIVATE rtire_crg)
if(TARGET rtire_tools_lib)
  rtire_add_test(test_roads_tools roads/test_roads_tools.cpp)
  target_link_libraries(test_roads_tools PRIVATE rtire_tools_lib)
endif()

rtire_add_test(test_runtime
  support/test_alloc_guard.cpp
  runtime/test_kinematics.cpp
  runtime/test_tire.cpp
  runtime/test_corner.cpp
  runtime/test_geometry_regimes.cpp
  runtime/test_mf_runtime.cpp
  runtime/test_runtime_properties.cpp
  runtime/test_law_input.cpp)

# The rigid-ring comfort tyre (issue 29, docs/comfort.md): every preset (a few seconds).
rtire_add_test(test_comfort comfort/test_ring.cpp)
# The tools' SVG writer alone (tools/plot): legends and text extents, in milliseconds.
if(TARGET rtire_plot)
  rtire_add_test(test_plot tools/test_plot.cpp)
  target_link_libraries(test_plot PRIVATE rtire_plot)
endif()
if(TARGET rtire_tools_lib)
  rtire_add_test(test_replay
    replay/test_replay.cpp replay/test_road_replay.cpp)
  target_link_libraries(test_replay PRIVATE rtire_tools_lib)
endif()
rtire_add_test(test_mf
  mf/test_mf_tables.cpp
  mf/test_mf_files.cpp
  mf/test_mf_edges.cpp
  mf/test_mf_runtime.cpp)

if(TARGET rtire_tools_lib)
  rtire_add_test(test_rig
    rig/test_rig.cpp
    rig/test_rig_cleat.cpp
    rig/test_rig_ring.cpp)
  target_link_libraries(test_rig PRIVATE rtire_tools_lib)
  # The whole matrix over every public property file (about 25 s at -O2): on the native,
  # unsanitised hosts only (gcc, clang); the sanitizer and emulated builds run test_rig.
  if(NOT RTIRE_SANITIZE AND NOT CMAKE_CROSSCOMPILING)
    rtire_add_test(test_rig_files rig/test_rig_files.cpp)
    target_link_libraries(test_rig_files PRIVATE rtire_tools_lib)
  endif()
endif()

rtire_add_test(test_models
  models/test_laws_common.cpp
  models/test_param_magnitude.cpp
  models/test_brush.cpp
  models/test_fiala.cpp
  models/test_simple_laws.cpp
  models/test_laws_runtime.cpp)

# The C ABI: C code (capi/capi_host.c, compiled as strict C99) drives librtire.so; the C++ side
# compares with the C++ API, checks the layout in C and C++ (and that the shim's copy tables
# cover every field), misuse, state blobs and threads.
if(TARGET rtire_c_shared AND TARGET rtire_tools_lib)
  add_library(rtire_capi_host OBJECT capi/capi_host.c)
  set_target_properties(rtire_capi_host PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(rtire_capi_host PRIVATE -Wall -Wextra -pedantic -Werror)
  target_link_libraries(rtire_capi_host PRIVATE rtire::c)
  rtire_add_test(test_capi capi/test_capi.cpp capi/test_capi_road.cpp capi/test_capi_ring.cpp capi/library_heap_calls.cpp
    $<TARGET_OBJECTS:rtire_capi_host>)
  target_link_libraries(test_capi PRIVATE rtire::c rtire_tools_lib)
  # port/capi/abi_fields.h: the shim's copy tables, whose rows the layout tests check.
  target_include_directories(rtire_capi_host PRIVATE ${PROJECT_SOURCE_DIR}/port/capi)
  target_include_directories(test_capi PRIVATE ${PROJECT_SOURCE_DIR}/port/capi)
endif()
# The allocator the shared libraries resolve to is the executables' (not under ASan, which owns
# malloc and counts through its hooks): their dynamic symbols, in every preset that builds them.
if(TARGET test_capi AND RTIRE_SANITIZE STREQUAL "")
  set(interposing $<TARGET_FILE:test_capi>)
  if(TARGET fmu_check)
    set(interposing "${interposing},$<TARGET_FILE:fmu_check>")
  endif()
  add_test(NAME alloc_guard_exports COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DEXES=${interposing}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/capi/check_interposer_exports.cmake)
endif()
# The allocation probe (RTIRE_ALLOC_PROBES, gcc preset): the same measurement on the build of
# librtire that allocates must count its calls, exactly.
if(TARGET rtire_c_alloc_probe)
  rtire_add_test(test_capi_alloc_probe capi/test_capi_alloc_probe.cpp capi/library_heap_calls.cpp)
  target_link_libraries(test_capi_alloc_probe PRIVATE rtire_c_alloc_probe rtire_builtin)
endif()

# The STI tyre (port/sti): the exported names, and test_sti: the entry called from C++ (every
# double build: under ASan and qemu-aarch64 too) and, where a Fortran host exists, what the host
# (sti/sti_host.f90, gfortran) wrote, against the runtime and the Harty tables (fixture
# sti_output: the host runs first). The host only where CMake finds a Fortran compiler for this
# build (check_language): the gcc and clang presets (Debian's gfortran) and the aarch64 cross
# build (gfortran-aarch64-linux-gnu, which its toolchain file picks up; the host runs under
# qemu-aarch64 with the cross libgfortran). Not in other cross builds, nor under the sanitizers
# (a Fortran caller adds nothing ASan checks); there test_sti's StiHost.* tests skip with that
# reason.
if(TARGET rtire_sti)
  add_test(NAME sti_exports COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DSO=$<TARGET_FILE:rtire_sti>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/sti/check_exports.cmake)
  include(CheckLanguage)
  set(sti_fortran_build OFF)
  if(RTIRE_SANITIZE STREQUAL "" AND (NOT CMAKE_CROSSCOMPILING OR CMAKE_SYSTEM_PROCESSOR STREQUAL "aarch64"))
    set(sti_fortran_build ON)
    check_language(Fortran)
  endif()
  set(sti_out ${CMAKE_CURRENT_BINARY_DIR}/sti_out)
  file(MAKE_DIRECTORY ${sti_out})
  set(sti_car ${PROJECT_SOURCE_DIR}/data/tyres/harty_car.tir)
  set(sti_tg2 ${PROJECT_SOURCE_DIR}/data/tyres/harty_tg2.tir)
  set(sti_props "")
  set(sti_host 0)
  if(NOT CMAKE_Fortran_COMPILER AND sti_fortran_build)
    rtire_require_under_ci(CMAKE_Fortran_COMPILER "gfortran (the STI's Fortran host; aarch64: gfortran-aarch64-linux-gnu)")
    message(WARNING "no Fortran compiler (gfortran, gfortran-aarch64-linux-gnu: tools/setup-debian.sh): the "
                    "STI's Fortran host is not built and test_sti's StiHost.* tests skip")
  endif()
  if(CMAKE_Fortran_COMPILER)
    enable_language(Fortran)
    add_executable(sti_host sti/sti_host.f90)
    # The ROAD signature is the STI's: the host's flat road ignores most of it.
    target_compile_options(sti_host PRIVATE -Wall -Wno-unused-dummy-argument -Werror -std=f2008 -ffp-contract=off)
    target_link_libraries(sti_host PRIVATE rtire_sti)
    add_test(NAME sti_host_run COMMAND sti_host ${sti_out} ${sti_car} ${sti_tg2} ${RTIRE_SHARED_DATA_DEFAULT}/harty)
    set_tests_properties(sti_host_run PROPERTIES FIXTURES_SETUP sti_output)
    set(sti_props PROPERTIES FIXTURES_REQUIRED sti_output)
    set(sti_host 1)
  endif()
  add_executable(test_sti sti/test_sti.cpp support/alloc_guard.cpp)
  target_link_libraries(test_sti PRIVATE rtire_test_support GTest::gtest_main rtire_sti)
  target_compile_definitions(test_sti PRIVATE RTIRE_STI_OUT_DIR="${sti_out}" RTIRE_STI_HOST=${sti_host}
    RTIRE_STI_CAR_TIR="${sti_car}" RTIRE_STI_TG2_TIR="${sti_tg2}")
  gtest_discover_tests(test_sti DISCOVERY_TIMEOUT 120 DISCOVERY_MODE PRE_TEST ${sti_props})
  set_property(GLOBAL APPEND PROPERTY RTIRE_TEST_BINARIES "$<TARGET_FILE:test_sti>")
endif()

# The installed package used from outside (tests/downstream/run.sh): host builds only.
option(RTIRE_TEST_DOWNSTREAM "Test the installed package with the examples (needs cc, pkg-config, python3)" ON)
if(RTIRE_TEST_DOWNSTREAM AND TARGET rtire_c_shared AND TARGET rtire AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME downstream_install COMMAND bash ${PROJECT_SOURCE_DIR}/tests/downstream/run.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(downstream_install PROPERTIES TIMEOUT 900)
endif()

# Worst-case stack of a step through the C ABI, from GCC's call-graph info (docs/embedding.md).
if(TARGET rtire_c_shared AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT CMAKE_CROSSCOMPILING)
  add_test(NAME stack_usage_step COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/stack_usage.py ${CMAKE_BINARY_DIR}
           rtire_tyre_step rtire_tyre_step_slip rtire_tyre_step_road
           "rtire::Tire::Step(rtire::WheelInput const&, rtire::RoadContact&, rtire::StepOutput&)"
           --max 5544,2588,5914,5553 --chain)
  # Each bound is its root's measured depth + 10 %, rounded up (docs/embedding.md: wheel level
  # 5,040 (the rigid ring's path: RingAdvance, RingStep's block solves, then the Magic Formula),
  # slip level 2,352, on a road 5,376 and the C++ road step 5,048 (the envelope's working memory
  # is the tyre's RoadContact's, not the stack's); the laws alone, on the Model's prepared
  # parameters: Harty 480, MF 6.1 1,416, linear 488 bytes).
  add_test(NAME stack_usage_laws COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/stack_usage.py ${CMAKE_BINARY_DIR}
           "rtire::harty::Evaluate(rtire::harty::Prepared const&, rtire::SlipInput const&, rtire::Outputs)"
           "rtire::mf::Evaluate(rtire::mf::Prepared const&, rtire::SlipInput const&, rtire::mf::Options const&, rtire::Outputs)"
           "rtire::linear::Evaluate(rtire::linear::Params const&, rtire::SlipInput const&, rtire::Outputs)"
           --max 528,1558,537)
endif()

# The FMU (port/fmi): the importer's checks (tools/fmu_check) and the exported symbols.
if(TARGET fmu_check)
  find_package(tinyxml2 CONFIG REQUIRED)  # imported targets are per directory: again here
  rtire_add_test(test_fmu_model_description fmu/test_model_description.cpp
    ${PROJECT_SOURCE_DIR}/tools/fmu_check/model_description.cpp)
  target_include_directories(test_fmu_model_description PRIVATE ${PROJECT_SOURCE_DIR}/tools/fmu_check)
  target_link_libraries(test_fmu_model_description PRIVATE tinyxml2::tinyxml2)
  add_test(NAME fmu_check COMMAND fmu_check --fmu ${RTIRE_FMU_FILE}
    --work ${CMAKE_CURRENT_BINARY_DIR}/fmu_check_work)
  # The positive control of fmu_check's heap check: the FMU build that allocates in every
  # fmi2DoStep (port/fmi, RTIRE_ALLOC_PROBES) must be reported with exactly its 1,000 malloc and
  # 1,000 free (its static libstdc++'s operator new and delete) on every built-in tyre.
  if(TARGET rtire_fmu_alloc_probe)
    add_test(NAME fmu_check_alloc_probe COMMAND ${CMAKE_COMMAND}
      -DCHECK=$<TARGET_FILE:fmu_check> -DFMU=${RTIRE_FMU_FILE}
      -DBINARY=$<TARGET_FILE:rtire_fmu_alloc_probe> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fmu_probe_work
      -P ${CMAKE_CURRENT_SOURCE_DIR}/fmu/check_alloc_probe.cmake)
  endif()
endif()
# The independent importer (fmu/test_fmu_importer.py): an FMI 2.0 master in Python (ctypes and the
# standard library, from the standard's prototypes, not port/fmi/include) on every built-in tyre,
# against the C ABI (fmu/capi_driver.c) bit for bit, and on a road file the rtire tool writes
# (road_file, contact). The gcc preset only: the FMU's code is the
# same in clang's build, and its sanitizer build cannot be loaded into an unsanitized python3.
if(TARGET rtire_fmu AND TARGET rtire_c_shared AND TARGET rtire AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
   AND NOT CMAKE_CROSSCOMPILING AND RTIRE_SANITIZE STREQUAL "")
  add_executable(capi_driver fmu/capi_driver.c)
  set_target_properties(capi_driver PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(capi_driver PRIVATE -Wall -Wextra -pedantic -Werror)
  target_link_libraries(capi_driver PRIVATE rtire::c)
  find_package(Python3 COMPONENTS Interpreter)
  rtire_require_under_ci(Python3_Interpreter_FOUND "python3 (the independent FMU importer)")
  if(Python3_Interpreter_FOUND)
    add_test(NAME fmu_independent_importer
      COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
              ${CMAKE_CURRENT_SOURCE_DIR}/fmu/test_fmu_importer.py
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(fmu_independent_importer PROPERTIES TIMEOUT 120
      ENVIRONMENT "RTIRE_FMU=${RTIRE_FMU_FILE};RTIRE_CAPI_DRIVER=$<TARGET_FILE:capi_driver>;RTIRE_TOOL=$<TARGET_FILE:rtire>")
  endif()
endif()
if(TARGET rtire_fmu)
  add_test(NAME fmu_guid COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/port/fmi
    -DOUT=${CMAKE_CURRENT_BINARY_DIR}/fmu_guid -P ${PROJECT_SOURCE_DIR}/tools/fmu_check/check_guid.cmake)
  add_test(NAME fmu_exports COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DSO=$<TARGET_FILE:rtire_fmu>
    -P ${PROJECT_SOURCE_DIR}/tools/fmu_check/check_exports.cmake)
endif()
# The Python module (port/python, gcc preset only): pytest suites as ctests of this directory
# named in docs/verification.md. Without a dot: the gcc preset alone has them, and the doc check of
# the other presets checks only Suite.Test names.
if(TARGET rtire_python)
  include(python/python_tests.cmake)
endif()
if(TARGET rtire_tools_lib)
  rtire_add_test(test_vehicle
    vehicle/test_single_track.cpp
    vehicle/test_vehicle_file.cpp
    vehicle/test_quarter_car.cpp
    vehicle/test_two_track.cpp
    vehicle/test_drive_cmd.cpp
    vehicle/test_drive_ring.cpp
    vehicle/test_mounting.cpp
    vehicle/test_vehicle_references.cpp)
  target_link_libraries(test_vehicle PRIVATE rtire_tools_lib)
endif()
rtire_add_verification_doc_test(double)  # last: it lists every test binary added above
