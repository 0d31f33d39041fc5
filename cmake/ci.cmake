# One definition of CI for the build: the environment variable CI equal to "true" (the same test
# as tests/support/shared_data.cpp's UnderCi and the scripts' [ "${CI:-}" = true ]).
# rtire_require_under_ci(FOUND WHAT): under CI=true a missing tool that a guard or a suite needs
# stops the configure (its tests would otherwise vanish from CI without a failure); in a user's
# clone it is only the status message the caller already prints.
function(rtire_require_under_ci found what)
  if("$ENV{CI}" STREQUAL "true" AND NOT ${found})
    message(FATAL_ERROR "CI=true and ${what} is missing: its tests would vanish "
                        "(tools/setup-debian.sh installs it)")
  endif()
endfunction()
