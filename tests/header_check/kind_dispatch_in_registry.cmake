# ctest Registry.OnlyTheRegistryDispatchesOnTheKind (docs/conventions.md, "Adding a law"): the
# laws are enumerated in one place, the law list (core/laws/include/rtire/law_list.h), and every
# enumeration of them is generated from it. So no source names a law's kind as an enumerator
# (ModelKind::kHarty, ...; only ModelKind::kNone is written out), and no source outside the
# registry's generated dispatch switches over the laws with `case KindOf<...>` labels, except
# the fitter's two per-law tables (tools/fit/stages.cpp: which parameters each law fits;
# tools/fit/tir_writer.cpp: how each law's file is written), which are the fitter's knowledge.
# Usage: cmake -DROOT=source_dir -P this.cmake
cmake_policy(SET CMP0057 NEW)  # if(IN_LIST)
set(switch_allowed tools/fit/stages.cpp tools/fit/tir_writer.cpp)
file(GLOB_RECURSE sources RELATIVE ${ROOT}
  ${ROOT}/core/*.h ${ROOT}/core/*.cpp ${ROOT}/port/*.h ${ROOT}/port/*.cpp ${ROOT}/port/*.c
  ${ROOT}/tools/*.h ${ROOT}/tools/*.cpp ${ROOT}/bench/*.h ${ROOT}/bench/*.cpp
  ${ROOT}/tests/*.h ${ROOT}/tests/*.cpp
  ${ROOT}/examples/*.h ${ROOT}/examples/*.cpp ${ROOT}/examples/*.c)
set(named "")
set(switched "")
set(scanned 0)
foreach(f IN LISTS sources)
  math(EXPR scanned "${scanned} + 1")
  file(STRINGS ${ROOT}/${f} hits REGEX "ModelKind::k[A-MO-Z]|ModelKind::kN[a-np-z]")
  if(hits)
    list(APPEND named "${f}")
  endif()
  if(NOT f IN_LIST switch_allowed)
    file(STRINGS ${ROOT}/${f} hits REGEX "case +(rtire::)?KindOf<")
    if(hits)
      list(APPEND switched "${f}")
    endif()
  endif()
endforeach()
if(scanned LESS 100)
  message(FATAL_ERROR "scanned only ${scanned} sources under ${ROOT}: wrong ROOT?")
endif()
if(named)
  message(FATAL_ERROR "a law's kind named outside the law list (write KindOf<ns::Params>()): ${named}")
endif()
if(switched)
  message(FATAL_ERROR "a switch over the laws outside the registry: ${switched}")
endif()
message(STATUS "${scanned} sources scanned: no law kind named outside the law list; "
               "switches over the laws only in the registry and ${switch_allowed}")
