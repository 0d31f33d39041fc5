# ctest: every test named in docs/verification.md's claims table exists in this build's gtest
# binaries or among the directory's ctest tests (-DCTESTS), and every bound a row states is in the
# sources of the tests it names, ctest-only rows included (check_verification_bounds.py). A table row is
# "| claim | figure | `Suite.Test` ... | bound | measured |"; every `Suite.Test` in the third cell
# must be a test of one of the binaries or a ctest test (parameterised tests match
# without their instantiation prefix and parameter). Rows of FloatBuild.* tests are checked by the
# float build only, every other row by the double build.
# Usage: cmake -DDOC=<md> -DROOT=<repository> -DMODE=double|float -DBINARIES=<a,b,...> [-DEMULATOR=<cmd,arg,...>]
#              [-DCTESTS=<a,b,...>] [-DABSENT_PREFIX=<suite prefix not built here>] -P <this>
cmake_minimum_required(VERSION 3.25)
if(NOT DOC OR NOT ROOT OR NOT MODE OR NOT BINARIES)
  message(FATAL_ERROR "usage: -DDOC=<md> -DROOT=<repository> -DMODE=double|float -DBINARIES=<list>")
endif()
string(REPLACE "," ";" BINARIES "${BINARIES}")
string(REPLACE "," ";" EMULATOR "${EMULATOR}")
set(known "")
foreach(bin IN LISTS BINARIES)
  execute_process(COMMAND ${EMULATOR} ${bin} --gtest_list_tests OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${bin} --gtest_list_tests failed (${rc})")
  endif()
  string(REPLACE "\n" ";" lines "${out}")
  set(suite "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^([A-Za-z0-9_/]+)\\.")
      set(suite "${CMAKE_MATCH_1}")
      string(REGEX REPLACE "^.*/" "" suite "${suite}")  # AllTables/HartyTable -> HartyTable
    elseif(line MATCHES "^  ([A-Za-z0-9_]+)")
      list(APPEND known "${suite}.${CMAKE_MATCH_1}")  # ReproducesEveryRow/sweep_alpha -> ReproducesEveryRow
    endif()
  endforeach()
endforeach()
string(REPLACE "," ";" CTESTS "${CTESTS}")
list(APPEND known ${CTESTS})  # ctest's own tests of this directory (scripts, not gtest)
list(REMOVE_DUPLICATES known)
file(STRINGS ${DOC} rows ENCODING UTF-8 REGEX "^\\|")
set(checked 0)
set(missing "")
foreach(row IN LISTS rows)
  string(REPLACE "\\|" "" row "${row}")  # an escaped | inside a cell
  string(REPLACE ";" "," row "${row}")    # list separators inside a cell
  string(REPLACE "|" ";" cells "${row}")
  list(LENGTH cells n)
  if(n LESS 6)
    continue()
  endif()
  list(GET cells 3 tests)
  string(REGEX MATCHALL "`[A-Za-z0-9_]+\\.[A-Za-z0-9_]+`" names "${tests}")
  foreach(q IN LISTS names)
    string(REPLACE "`" "" name "${q}")
    if(ABSENT_PREFIX AND name MATCHES "^${ABSENT_PREFIX}")
      continue()  # a part this build does not have (tests/CMakeLists.txt says which)
    endif()
    if(name MATCHES "^FloatBuild\\.")
      if(NOT MODE STREQUAL "float")
        continue()
      endif()
    elseif(MODE STREQUAL "float")
      continue()
    endif()
    math(EXPR checked "${checked} + 1")
    if(NOT name IN_LIST known)
      string(APPEND missing "  ${name}\n")
    endif()
  endforeach()
endforeach()
if(checked EQUAL 0)
  message(FATAL_ERROR "no test names found in ${DOC} for the ${MODE} build")
endif()
if(NOT missing STREQUAL "")
  message(FATAL_ERROR "${DOC} names tests that do not exist in this build:\n${missing}")
endif()
message(STATUS "${DOC}: ${checked} test names checked (${MODE} build), all exist")
# The bounds: each row's "asserted bound" figures are in the sources of the tests it names, the
# ctest-only rows' in their add_test command and the files it runs (check_verification_bounds.py).
execute_process(COMMAND python3 ${CMAKE_CURRENT_LIST_DIR}/check_verification_bounds.py ${DOC} ${ROOT}
                OUTPUT_VARIABLE bounds_out ERROR_VARIABLE bounds_err RESULT_VARIABLE bounds_rc)
if(NOT bounds_rc EQUAL 0)
  message(FATAL_ERROR "${bounds_out}${bounds_err}")
endif()
message(STATUS "${bounds_out}")
