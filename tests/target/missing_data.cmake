# The target_reference test when ../shared/data was absent at configure time: a skip, or a
# failure under CI=true (missing reference data is a failure in CI).
if("$ENV{CI}" STREQUAL "true")
  message(FATAL_ERROR "reference data absent (${DATA}) and CI=true: reconfigure with the data")
endif()
message("SKIP: reference data absent (${DATA}); configure again with ../shared/data present")
