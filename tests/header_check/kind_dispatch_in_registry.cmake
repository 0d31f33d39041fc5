# ctest Registry.OnlyTheRegistryDispatchesOnTheKind (docs/conventions.md, "Adding a law"): a
# law's knowledge lives in its module, so no source outside the registry (core/src/models.cpp,
# core/src/models/visit_law.h), the rig's law traits (tools/rig/law_traits.cpp) and the fitter's
# two per-law tables (tools/fit/stages.cpp: which parameters each law fits; tools/fit/tir_writer.cpp:
# how each law's file is written) has a `case ModelKind::` label.
# Usage: cmake -DROOT=source_dir -P this.cmake
cmake_policy(SET CMP0057 NEW)  # if(IN_LIST)
set(allowed core/src/models.cpp core/src/models/visit_law.h tools/rig/law_traits.cpp
  tools/fit/stages.cpp tools/fit/tir_writer.cpp)
file(GLOB_RECURSE sources RELATIVE ${ROOT}
  ${ROOT}/core/*.h ${ROOT}/core/*.cpp ${ROOT}/port/*.h ${ROOT}/port/*.cpp ${ROOT}/port/*.c
  ${ROOT}/tools/*.h ${ROOT}/tools/*.cpp ${ROOT}/bench/*.h ${ROOT}/bench/*.cpp
  ${ROOT}/examples/*.h ${ROOT}/examples/*.cpp ${ROOT}/examples/*.c)
set(found "")
set(scanned 0)
foreach(f IN LISTS sources)
  math(EXPR scanned "${scanned} + 1")
  if(f IN_LIST allowed)
    continue()
  endif()
  file(STRINGS ${ROOT}/${f} hits REGEX "case ModelKind::")
  if(hits)
    list(APPEND found "${f}")
  endif()
endforeach()
if(scanned LESS 50)
  message(FATAL_ERROR "scanned only ${scanned} sources under ${ROOT}: wrong ROOT?")
endif()
if(found)
  message(FATAL_ERROR "dispatch on ModelKind outside the registry: ${found}")
endif()
message(STATUS "${scanned} sources scanned: the kind is dispatched on only in ${allowed}")
