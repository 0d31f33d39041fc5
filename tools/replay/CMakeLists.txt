# rtire_replay: the one reader of replay logs (log_format.h), allocation-free, so every build has
# it: the tools' `rtire replay check` (rtire_replay_log, tools/CMakeLists.txt) and the target
# tests (tests/target, on bare metal and in the float build) read logs through it.
add_library(rtire_replay STATIC log_format.cpp hex_float.cpp)
target_include_directories(rtire_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rtire_replay PUBLIC rtire::core PRIVATE rtire_flags)
