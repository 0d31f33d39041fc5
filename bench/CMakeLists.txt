# Benchmarks (Google Benchmark). See bench/README.md.
find_package(benchmark REQUIRED)
add_executable(bench_runtime bench_runtime.cpp)
target_link_libraries(bench_runtime PRIVATE rtire::core benchmark::benchmark_main rtire_flags)
find_package(Threads REQUIRED)

# Input sets, timer and tyre loading shared by every bench program (bench-only: may allocate).
add_library(rtire_bench_support STATIC inputs.cpp timer.cpp)
target_include_directories(rtire_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtire_bench_support PUBLIC rtire::core rtire::port rtire_flags Threads::Threads)
target_compile_definitions(rtire_bench_support PRIVATE RTIRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Per-call throughput and latency of every law (and the tyre step): bench_laws.cpp.
add_executable(bench_laws bench_laws.cpp)
target_link_libraries(bench_laws PRIVATE rtire_bench_support benchmark::benchmark)

# Driver for bench/instructions.sh (callgrind instruction counts); no Google Benchmark.
add_executable(count_driver count_driver.cpp)
target_link_libraries(count_driver PRIVATE rtire_bench_support rtire_cli11)
target_include_directories(count_driver PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/capi_convert.h
if(TARGET rtire_c_shared)
  target_link_libraries(count_driver PRIVATE rtire::c)  # the C ABI's modes (c-wheel, c-slip)
endif()
if(TARGET rtire_sti)
  target_link_libraries(count_driver PRIVATE rtire_sti)  # the STI entry's mode (sti-normal)
  target_include_directories(count_driver PRIVATE ${PROJECT_SOURCE_DIR}/port/include)
  target_compile_definitions(count_driver PRIVATE RTIRE_BENCH_STI)
endif()

# Fixed-rate HIL loop on two pinned cores (SCHED_FIFO/mlockall when allowed): hil_loop.cpp.
add_executable(hil_loop hil_loop.cpp)
target_link_libraries(hil_loop PRIVATE rtire_bench_support rtire_cli11)

# Smoke tests (ctest): each bench program runs briefly and exits 0. They check that the programs
# build and run, never a timing (timings belong in the benchmarks, not in tests).
if(RTIRE_BUILD_TESTS)
  add_test(NAME bench_smoke_laws COMMAND bench_laws
    --benchmark_filter=law/harty/car/mild/throughput|step_wheel/harty/car/mild/throughput
    --benchmark_min_time=0.01)
  add_test(NAME bench_smoke_count_driver COMMAND count_driver --per-call 2)
  add_test(NAME bench_smoke_hil_loop COMMAND hil_loop --rates 1000 --tyres 4 --seconds 0.05 --no-rt)
  # Instruction-count regression guard: deterministic counts (callgrind), not timings. The limits
  # in instruction_limits.csv are GCC's at RelWithDebInfo, so only that build checks them. The
  # tests exist in that build whether or not valgrind is installed: the scripts find it when they
  # run, skip (exit 77) without it in a user's clone and fail without it under CI=true, so a
  # missing valgrind never makes the guard vanish from CI.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT CMAKE_CROSSCOMPILING
     AND CMAKE_BUILD_TYPE STREQUAL "RelWithDebInfo")
    add_test(NAME bench_instruction_limits
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/instructions.sh ${CMAKE_BINARY_DIR}
              ${CMAKE_CURRENT_BINARY_DIR}/instructions.csv)
    set_tests_properties(bench_instruction_limits PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77
      ENVIRONMENT "RTIRE_IR_LIMITS=${CMAKE_CURRENT_SOURCE_DIR}/instruction_limits.csv;RTIRE_IR_COMPARE_CSV=${CMAKE_CURRENT_SOURCE_DIR}/results/instructions.csv")
    # The HIL period's worst instruction count (16 tyres at 10 kHz): the bound an isolated core holds.
    add_test(NAME bench_hil_period_instructions
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/hil_instructions.sh ${CMAKE_BINARY_DIR})
    set_tests_properties(bench_hil_period_instructions PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77
      ENVIRONMENT "RTIRE_HIL_MAX_IR=${CMAKE_CURRENT_SOURCE_DIR}/hil_period_limits.csv")
endif()
endif()

# The Magic Formula's own benchmark (mf branch): MF 6.1/6.2 combined slip, loaded-radius solve.
add_executable(bench_mf bench_mf.cpp)
target_link_libraries(bench_mf PRIVATE rtire_bench_support benchmark::benchmark)
target_compile_definitions(bench_mf PRIVATE RTIRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Tyre.evaluate against the C++ loop over the same points (bench/python_evaluate.py, which loads
# the loop's shared library with ctypes), where the Python module is built. The smoke test runs it
# on 2000 points: it checks the output bits agree; its ratio at that size is not the claim
# (docs/python.md has the 10^6-point figures).
if(TARGET rtire_python)
  add_library(evaluate_loop MODULE evaluate_loop.cpp)
  set_target_properties(evaluate_loop PROPERTIES PREFIX lib)
  target_link_libraries(evaluate_loop PRIVATE rtire::core rtire::builtin rtire_flags)
  target_link_options(evaluate_loop PRIVATE ${RTIRE_LINK_NO_UNDEFINED})
  if(RTIRE_BUILD_TESTS)
    add_test(NAME bench_smoke_python_evaluate
      COMMAND ${RTIRE_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_evaluate.py --build ${CMAKE_BINARY_DIR}
              --points 2000 --repeats 1 --bits-only)
  endif()
endif()
