# rtire::port for bare-metal Cortex-M (toolchains/arm-none-eabi-*.cmake): start-up and vector
# table, semihosting, counters, the board's linker script, and the link rules that make any heap,
# exception or printf-family reference a link error.
set(RTIRE_BAREMETAL_LD ${CMAKE_CURRENT_SOURCE_DIR}/${RTIRE_BAREMETAL_BOARD}.ld)
if(NOT EXISTS ${RTIRE_BAREMETAL_LD})
  message(FATAL_ERROR "no linker script for board '${RTIRE_BAREMETAL_BOARD}' (${RTIRE_BAREMETAL_LD})")
endif()

add_library(rtire_port STATIC startup.cpp semihosting.cpp counters.cpp)
add_library(rtire::port ALIAS rtire_port)
set_target_properties(rtire_port PROPERTIES EXPORT_NAME port)
target_include_directories(rtire_port PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../include> $<INSTALL_INTERFACE:include>)
target_link_libraries(rtire_port PRIVATE $<BUILD_INTERFACE:rtire_core_flags>)

# The symbols no program may reference. Each is wrapped (--wrap=S sends every reference to
# __wrap_S) and no __wrap_S exists, so a reference from the core, Eigen, libstdc++ or the test
# code fails the link with "undefined reference to `__wrap_S'". Heap: the C allocators and their
# newlib reentrant forms, every operator new/delete (size_t is unsigned int: 'j'). Exceptions:
# the C++ ABI's throw and catch entry points. Output: the printf family (which also allocates).
set(RTIRE_FORBIDDEN_SYMBOLS
  malloc calloc realloc free memalign aligned_alloc posix_memalign valloc pvalloc
  _malloc_r _calloc_r _realloc_r _free_r _memalign_r
  _Znwj _Znaj _ZnwjRKSt9nothrow_t _ZnajRKSt9nothrow_t _ZnwjSt11align_val_t _ZnajSt11align_val_t
  _ZdlPv _ZdaPv _ZdlPvj _ZdaPvj _ZdlPvSt11align_val_t _ZdaPvSt11align_val_t
  __cxa_allocate_exception __cxa_free_exception __cxa_throw __cxa_rethrow
  __cxa_begin_catch __cxa_end_catch
  printf fprintf sprintf snprintf vprintf vfprintf vsprintf vsnprintf asprintf vasprintf
  iprintf fiprintf siprintf sniprintf puts fputs putchar
  _printf_r _fprintf_r _sprintf_r _snprintf_r _vfprintf_r _svfprintf_r _puts_r)
set(_wraps "")
foreach(s IN LISTS RTIRE_FORBIDDEN_SYMBOLS)
  list(APPEND _wraps "LINKER:--wrap=${s}")
endforeach()
# No C runtime start files (startup.cpp is the start-up), newlib-nano for memcpy and friends,
# no system call stubs: a reference to _sbrk, _write and the like is a link error as well.
# -u pulls startup.cpp (vector table, reset handler) out of the archive.
target_link_options(rtire_port INTERFACE
  -nostartfiles --specs=nano.specs
  "LINKER:-u,rtire_reset_handler"
  "LINKER:--gc-sections"
  "LINKER:-L,${CMAKE_CURRENT_SOURCE_DIR}"
  "LINKER:-T,${RTIRE_BAREMETAL_LD}"
  ${_wraps})
# Programs relink when a script changes (LINK_DEPENDS; tests/target/CMakeLists.txt).
set(RTIRE_BAREMETAL_LINK_DEPENDS ${RTIRE_BAREMETAL_LD} ${CMAKE_CURRENT_SOURCE_DIR}/cortex-m.ld
    CACHE INTERNAL "linker scripts of the bare-metal port")
