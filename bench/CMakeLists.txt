# Benchmarks (Google Benchmark). See bench/README.md.
find_package(benchmark REQUIRED)
add_executable(bench_runtime bench_runtime.cpp)
target_link_libraries(bench_runtime PRIVATE rtire::core benchmark::benchmark_main rtire_flags)
