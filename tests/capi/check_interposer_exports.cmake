# ctest alloc_guard_exports: the executables whose allocation guard must see the heap calls of the
# shared libraries they load (test_capi: librtire.so; fmu_check: the FMU) export the interposed
# malloc, calloc, realloc, free and operator new/delete as dynamic symbols, so those libraries'
# references resolve to them and not to libc's or libstdc++'s.
# cmake -DNM=<nm> -DEXES=<exe>,<exe> -P check_interposer_exports.cmake
string(REPLACE "," ";" exes "${EXES}")
set(needed malloc calloc realloc free _Znwm _ZdlPv _Znam _ZdaPv)
foreach(exe IN LISTS exes)
  execute_process(COMMAND ${NM} -D --defined-only ${exe} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NM} -D --defined-only ${exe} failed (${rc})")
  endif()
  set(missing "")
  foreach(sym IN LISTS needed)
    if(NOT out MATCHES "[0-9a-fA-F]+ [TW] ${sym}\n")
      list(APPEND missing ${sym})
    endif()
  endforeach()
  if(missing)
    message(FATAL_ERROR "${exe} does not export ${missing}: a shared library's heap calls would "
                        "bypass its allocation guard")
  endif()
  message(STATUS "${exe} exports the interposed ${needed}")
endforeach()
