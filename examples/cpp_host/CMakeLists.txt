# A C++ host of rtire's C++ API, built against an installed rtire: find_package(rtire) ->
# rtire::core (the tyre runtime and laws), rtire::port (file reading), rtire::builtin.
#   cmake -S examples/cpp_host -B build/cpp_host -DCMAKE_PREFIX_PATH=PREFIX && cmake --build build/cpp_host
cmake_minimum_required(VERSION 3.16)
project(rtire_cpp_host LANGUAGES CXX)
find_package(rtire 0.1 REQUIRED)
add_executable(cpp_host main.cpp)
target_compile_features(cpp_host PRIVATE cxx_std_17)
target_compile_options(cpp_host PRIVATE -Wall -Wextra -Werror)
target_link_libraries(cpp_host PRIVATE rtire::core rtire::port rtire::builtin)
