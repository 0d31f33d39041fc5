# ctest FitExample.CommandWritesACheckedTirAndReport: `rtire fit` on the shipped example data
# writes a .tir, fit.md, fit.html and the overlays; `rtire tir check` accepts the .tir and
# `rtire report` renders it.
# Usage: cmake -DRTIRE=<rtire> -DDATA=<tdx> -DOUT=<dir> -P run_example.cmake
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${RTIRE} fit --model mf61 --data ${DATA} -o ${OUT}/fit.tir --report ${OUT}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rtire fit exited ${rc}")
endif()
foreach(f fit.tir fit.md fit.html fit_bin1.svg)
  if(NOT EXISTS ${OUT}/${f})
    message(FATAL_ERROR "rtire fit did not write ${OUT}/${f}")
  endif()
endforeach()
file(READ ${OUT}/fit.html html)
if(NOT html MATCHES "<svg" OR html MATCHES "src=\"http")
  message(FATAL_ERROR "fit.html is not self-contained with inline SVG")
endif()
execute_process(COMMAND ${RTIRE} tir check ${OUT}/fit.tir RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "rtire tir check of the fitted file exited ${rc}")
endif()
execute_process(COMMAND ${RTIRE} report --tir ${OUT}/fit.tir --out ${OUT}/report RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${OUT}/report/report.html)
  message(FATAL_ERROR "rtire report of the fitted file exited ${rc}: ${out}${err}")
endif()
