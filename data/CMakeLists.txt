# rtire::builtin: the project's own property files (data/tyres/*.tir) compiled in as text, for
# `builtin:NAME` in the tools, the C ABI and the FMU. Data only: no code beyond a lookup.
file(GLOB RTIRE_BUILTIN_TIRS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tyres/*.tir)
set(RTIRE_BUILTIN_CPP ${CMAKE_CURRENT_BINARY_DIR}/builtin_tyres_data.cpp)
set(_entries "")
foreach(f IN LISTS RTIRE_BUILTIN_TIRS)
  get_filename_component(stem ${f} NAME_WE)
  file(READ ${f} body)
  string(APPEND _entries "    {\"${stem}\", R\"rtire_tir(${body})rtire_tir\"},\n")
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/builtin_tyres_data.cpp.in ${RTIRE_BUILTIN_CPP} @ONLY)

add_library(rtire_builtin STATIC ${RTIRE_BUILTIN_CPP})
add_library(rtire::builtin ALIAS rtire_builtin)
set_target_properties(rtire_builtin PROPERTIES EXPORT_NAME builtin POSITION_INDEPENDENT_CODE ON)
target_include_directories(rtire_builtin PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rtire_builtin PRIVATE $<BUILD_INTERFACE:rtire_flags>)
target_compile_features(rtire_builtin PUBLIC cxx_std_17)
