# rtire for Python (docs/python.md): the pybind11 extension rtire._rtire and the pure-Python
# package beside it (rtire/), assembled in BUILD/python/rtire (importable with
# PYTHONPATH=BUILD/python) and installed into PREFIX/${RTIRE_PYTHON_INSTALL_DIR}.
#
# Built by default only on the host GCC build of the double core without sanitizers (the gcc
# preset), when Debian's pybind11-dev and python3-numpy are found:
#  - float: the module is the double reference; its tests compare with the double C++ API;
#  - aarch64, Cortex-M: cross builds have no target Python to link against or run the tests in;
#  - asan: the sanitizer runtimes must be loaded before anything else, and python3 is not built
#    with them;
#  - clang: the same code compiled again costs about a minute of the CI budget for nothing the
#    gcc build does not test; -DRTIRE_BUILD_PYTHON=ON builds it there.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND RTIRE_REAL STREQUAL "double" AND NOT CMAKE_CROSSCOMPILING
   AND NOT RTIRE_SANITIZE AND NOT RTIRE_BUILD_FUZZ AND RTIRE_PORT STREQUAL "posix")
  set(_rtire_python_default ON)
else()
  set(_rtire_python_default OFF)
endif()
option(RTIRE_BUILD_PYTHON "Build the Python module rtire (pybind11, numpy)" ${_rtire_python_default})
if(NOT RTIRE_BUILD_PYTHON)
  return()
endif()
# Debian's interpreter, where python3-numpy, -distributed and -pytest install: a pyenv shim or
# virtual environment first on PATH may lack them. -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  rtire_require_under_ci(FALSE "the Python module's pybind11-dev, python3-dev or python3-numpy")
  message(STATUS "rtire: Python module not built (needs pybind11-dev, python3-dev and python3-numpy: tools/setup-debian.sh)")
  return()
endif()

set(RTIRE_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "the build tree's importable rtire package")
set(RTIRE_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "the interpreter the module is built for")
pybind11_add_module(rtire_python MODULE NO_EXTRAS module.cpp tyre.cpp tire.cpp drive.cpp)
set_target_properties(rtire_python PROPERTIES OUTPUT_NAME _rtire LIBRARY_OUTPUT_DIRECTORY ${RTIRE_PYTHON_DIR}/rtire)
target_compile_definitions(rtire_python PRIVATE RTIRE_VERSION_STRING="${PROJECT_VERSION}")
target_link_libraries(rtire_python PRIVATE rtire_tools_lib rtire_c_static rtire_flags)
# The static libraries' symbols stay inside the module (only PyInit__rtire is exported).
# Not --no-undefined: an extension takes the interpreter's symbols from the process loading it.
target_link_options(rtire_python PRIVATE -Wl,--exclude-libs,ALL)

# The pure-Python half, copied beside the extension so BUILD/python is the package's root.
set(_rtire_py_files __init__.py __init__.pyi study.py py.typed)
set(_rtire_py_outputs "")
foreach(f IN LISTS _rtire_py_files)
  add_custom_command(OUTPUT ${RTIRE_PYTHON_DIR}/rtire/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/rtire/${f} ${RTIRE_PYTHON_DIR}/rtire/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rtire/${f})
  list(APPEND _rtire_py_outputs ${RTIRE_PYTHON_DIR}/rtire/${f})
endforeach()
add_custom_target(rtire_python_package ALL DEPENDS ${_rtire_py_outputs})
add_dependencies(rtire_python rtire_python_package)

# Installed where Debian's python3 looks for packages under a prefix (PREFIX/lib/python3/dist-packages;
# for /usr/local and /usr it is on sys.path already, elsewhere add it to PYTHONPATH).
set(RTIRE_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "Python package directory under the install prefix")
install(TARGETS rtire_python LIBRARY DESTINATION ${RTIRE_PYTHON_INSTALL_DIR}/rtire COMPONENT python)
list(TRANSFORM _rtire_py_files PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/rtire/)
install(FILES ${_rtire_py_files} DESTINATION ${RTIRE_PYTHON_INSTALL_DIR}/rtire COMPONENT python)
