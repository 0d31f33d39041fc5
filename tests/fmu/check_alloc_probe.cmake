# fmu_check_alloc_probe: fmu_check on the FMU build that allocates in every fmi2DoStep
# (RTIRE_ALLOC_PROBE in port/fmi/rtire_fmu.cpp). Passes only when fmu_check fails and reports,
# for every built-in tyre, exactly the probe's heap calls between fmi2ExitInitializationMode and
# fmi2Terminate (1,000 fmi2DoStep: malloc 1000, free 1000) and no other failed check.
# cmake -DCHECK=fmu_check -DFMU=rtire_tyre.fmu -DBINARY=rtire_tyre_alloc_probe.so -DWORK=dir -P ...
execute_process(COMMAND ${CHECK} --fmu ${FMU} --binary ${BINARY} --work ${WORK}
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
message("${out}${err}")
if(rc EQUAL 0)
  message(FATAL_ERROR "fmu_check passed on the allocation probe: its heap check saw nothing")
endif()
string(REGEX MATCHALL "FAIL  [^\n]*" failures "${out}")
string(REGEX MATCHALL "FAIL  builtin:[a-z0-9_]+: no heap call from fmi2ExitInitializationMode to fmi2Terminate [^\n]*: 2000 calls: malloc 1000, free 1000\n" expected "${out}")
list(LENGTH failures n_failures)
list(LENGTH expected n_expected)
string(REGEX MATCH "heap check on ([0-9]+) built-in tyres" tyres "${out}")
if(NOT tyres OR NOT n_expected EQUAL CMAKE_MATCH_1 OR NOT n_expected EQUAL n_failures)
  message(FATAL_ERROR "expected only the heap check's failures with 2000 calls (malloc 1000, "
          "free 1000) on each of the ${CMAKE_MATCH_1} tyres; ${n_failures} failures, ${n_expected} of "
          "them as expected")
endif()
message("fmu_check_alloc_probe: ${n_expected} tyres, each malloc 1000, free 1000 seen")
