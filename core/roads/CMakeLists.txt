# rtire::roads: the surfaces under a tyre (plane, OpenCRG-model grid, host road) and the
# enveloping contact (tandem elliptical cams). Pure like the rest of core: no heap, no
# exceptions, no I/O, no platform libm. Its own target so a float or bare-metal build can check
# it alone (cmake --build --preset float --target rtire_roads); rtire_core links it PUBLIC.
# It uses rmath's header-only kernels (core/src/rmath_inline.h), so it needs no link to
# rtire_core and the dependency points one way: core -> roads.
add_library(rtire_roads
  src/plane.cpp
  src/grid.cpp
  src/surface.cpp
  src/envelope.cpp
  src/contact.cpp
)
add_library(rtire::roads ALIAS rtire_roads)
set_target_properties(rtire_roads PROPERTIES EXPORT_NAME roads)
target_include_directories(rtire_roads
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
target_link_libraries(rtire_roads PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:rtire_core_flags>)
target_compile_definitions(rtire_roads PUBLIC EIGEN_RUNTIME_NO_MALLOC
  $<$<STREQUAL:${RTIRE_REAL},float>:RTIRE_REAL_IS_FLOAT>)
target_compile_features(rtire_roads PUBLIC cxx_std_17)
