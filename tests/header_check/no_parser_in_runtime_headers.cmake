# ctest HeaderDeps.RuntimeHeadersDoNotIncludeTheParser: the runtime's public headers (tire.h,
# corner.h, kinematics.h, transient.h, model.h, law.h, law_list.h, model_blob.h and each law's header) must not pull in the .tir parser (rtire/tir.h, its
# Document, ~95 KiB on a 32-bit target) or the parameter reader: an embedder who ships a pre-built Model links and
# compiles neither. Runs the compiler's dependency scan (-M) on each header.
# Usage: cmake -DCXX=compiler -DINCLUDES="dir;dir" -DHEADERS="rtire/tire.h;..." -P this.cmake
set(flags -std=c++17 -M -x c++)
foreach(dir IN LISTS INCLUDES)
  list(APPEND flags -I${dir})
endforeach()
set(failed "")
foreach(h IN LISTS HEADERS)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/header_deps_probe.cpp "#include <${h}>\n")
  execute_process(COMMAND ${CXX} ${flags} ${CMAKE_CURRENT_BINARY_DIR}/header_deps_probe.cpp
                  OUTPUT_VARIABLE deps ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${h}: the dependency scan failed: ${err}")
  endif()
  foreach(banned rtire/tir.h rtire/param_reader.h)
    string(FIND "${deps}" "${banned}" at)
    if(NOT at EQUAL -1)
      string(APPEND failed "  ${h} includes ${banned}\n")
    endif()
  endforeach()
  message(STATUS "${h}: neither rtire/tir.h nor rtire/param_reader.h")
endforeach()
if(failed)
  message(FATAL_ERROR "runtime headers pulling in the parser:\n${failed}")
endif()
