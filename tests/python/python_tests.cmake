# The Python module's tests (pytest, Debian python3-pytest), run by ctest on the build tree's
# package (BUILD/python); included by tests/CMakeLists.txt where port/python builds the module
# (the gcc preset). Each ctest runs the pytest functions its -k expression selects.
add_executable(python_reference ${CMAKE_CURRENT_LIST_DIR}/python_reference.cpp)
target_link_libraries(python_reference PRIVATE rtire::core rtire::builtin rtire_flags)

set(_rtire_pytest_env
  PYTHONPATH=${RTIRE_PYTHON_DIR}
  RTIRE_PYTHON_REFERENCE=$<TARGET_FILE:python_reference>
  RTIRE_LIB=$<TARGET_FILE:rtire_c_shared>
  RTIRE_TOOL=$<TARGET_FILE:rtire>
  RTIRE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  RTIRE_CMAKE=${CMAKE_COMMAND}
  RTIRE_BUILD_DIR=${CMAKE_BINARY_DIR})
# -p no:cacheprovider: pytest writes nothing into the source tree.
function(rtire_add_pytest name file select)
  add_test(NAME ${name}
    COMMAND ${RTIRE_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_LIST_DIR}/${file} -k "${select}"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${_rtire_pytest_env}" TIMEOUT 120)
endfunction()
rtire_add_pytest(python_module_evaluate test_module.py "evaluate_equals")
rtire_add_pytest(python_module_broadcasting test_module.py "broadcast or nonfinite or gil")
rtire_add_pytest(python_module_tire test_module.py "tire_run or tire_save or tire_wheel")
rtire_add_pytest(python_module_errors test_module.py "load_errors or configuration_errors")
rtire_add_pytest(python_module_drive_rig test_module.py "drive or rig")
rtire_add_pytest(python_module_install test_module.py "install")
rtire_add_pytest(python_study_equals_serial test_study.py "equals_the_serial_run")
rtire_add_pytest(python_study_killed_worker test_study.py "killed")
rtire_add_pytest(python_study_failures test_study.py "failed_runs")
