# ctest: fails when an object of the core's libraries (librtire_math.a, ...) has an undefined libm symbol outside the
# allow-list of exactly rounded operations (IEEE-754 requires sqrt, fmod, rounding and the
# bit-level functions to give one result everywhere); every other elementary function must come
# from rtire::rmath, because platform libms differ in the last bits (rmath.h).
# Usage: cmake -DNM=<nm> -DLIB=<lib.a>[|<lib.a>...] -P check_libm_symbols.cmake
cmake_minimum_required(VERSION 3.25)
if(NOT NM OR NOT LIB)
  message(FATAL_ERROR "usage: -DNM=<nm> -DLIB=<lib.a>[|<lib.a>...]")
endif()
string(REPLACE "|" ";" LIB "${LIB}")
execute_process(COMMAND ${NM} -A -u ${LIB} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR out STREQUAL "")
  message(FATAL_ERROR "${NM} -A -u ${LIB} failed (${rc})")
endif()
# The libm functions that are not correctly rounded in glibc, musl or newlib (C11 7.12), in their
# double, float and long double forms, and glibc's internal __*_finite aliases.
set(inexact
  acos asin atan atan2 cos sin tan sincos acosh asinh atanh cosh sinh tanh
  exp exp2 exp10 expm1 log log10 log1p log2 logb pow cbrt hypot
  erf erfc lgamma tgamma j0 j1 jn y0 y1 yn)
# Correctly rounded or exact, hence the same everywhere (allowed):
#   sqrt fmod remainder nearbyint rint lrint llrint round lround llround floor ceil trunc fabs
#   copysign fmin fmax frexp ldexp scalbn modf fma
string(REPLACE "\n" ";" lines "${out}")
set(bad "")
set(count 0)
foreach(line IN LISTS lines)
  if(NOT line MATCHES "^([^ ]+): +U ([A-Za-z0-9_@.]+)$")
    continue()
  endif()
  math(EXPR count "${count} + 1")
  set(where "${CMAKE_MATCH_1}")
  set(sym "${CMAKE_MATCH_2}")
  string(REGEX REPLACE "@.*$" "" sym "${sym}")
  string(REGEX REPLACE "^__(.*)_finite$" "\\1" base "${sym}")
  foreach(f IN LISTS inexact)
    if(base STREQUAL "${f}" OR base STREQUAL "${f}f" OR base STREQUAL "${f}l")
      string(APPEND bad "  ${where}: ${sym}\n")
    endif()
  endforeach()
endforeach()
if(count EQUAL 0)
  message(FATAL_ERROR "no undefined symbols parsed from ${NM} output: the check would be vacuous")
endif()
if(NOT bad STREQUAL "")
  message(FATAL_ERROR "core objects call platform libm functions (use rtire::rmath):\n${bad}")
endif()
message(STATUS "libm check: ${count} undefined symbols in ${LIB}, none from the inexact libm set")
