# A C host of rtire's C ABI, built against an installed rtire: find_package(rtire) -> rtire::c.
#   cmake -S examples/c_host -B build/c_host -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build/c_host
cmake_minimum_required(VERSION 3.16)
project(rtire_c_host LANGUAGES C)
find_package(rtire 0.1 REQUIRED)
add_executable(c_host main.c)
set_target_properties(c_host PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(c_host PRIVATE -Wall -Wextra -pedantic -Werror)
target_link_libraries(c_host PRIVATE rtire::c m)
