# libFuzzer targets (RTIRE_BUILD_FUZZ, the asan preset): see tests/fuzz/README.md. Each target
# links the fuzzer's main; tests/fuzz/run.sh runs them.
add_library(rtire_fuzz_support STATIC fuzz_common.cpp)
# support/step_record.h: the tests' StepOutput and StepDiagnostics in one value (header only).
target_include_directories(rtire_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(rtire_fuzz_support PUBLIC rtire_tools_lib rtire::core rtire::crg rtire_flags)

foreach(t tir eval_csv replay_log step crg)
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE rtire_fuzz_support rtire_flags)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()

# Every in-tree input (seeds and the regression inputs of past findings) replayed once through
# its target, under the preset's sanitizers.
foreach(t tir eval_csv replay_log step crg)
  file(GLOB inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t}/*)
  add_test(NAME fuzz_corpus_${t} COMMAND fuzz_${t} ${inputs})
endforeach()
