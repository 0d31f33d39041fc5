# rtire::roads: the surfaces under a tyre (plane, OpenCRG-model grid, host road) and the
# enveloping contact (tandem elliptical cams). Pure like the rest of core: no heap, no
# exceptions, no I/O, no platform libm. It needs only rtire::math (rmath's inline kernels), so a
# float or bare-metal build can check it alone (cmake --build --preset float --target rtire_roads).
# It is a room of core (core/CMakeLists.txt), with its own folder layout (include/, src/).
add_library(rtire_roads
  src/plane.cpp
  src/grid.cpp
  src/surface.cpp
  src/envelope.cpp
  src/contact.cpp
)
add_library(rtire::roads ALIAS rtire_roads)
set_target_properties(rtire_roads PROPERTIES EXPORT_NAME roads)
target_include_directories(rtire_roads PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rtire_roads PUBLIC rtire_math
  PRIVATE $<BUILD_INTERFACE:rtire_core_internal> $<BUILD_INTERFACE:rtire_core_flags>)
target_compile_features(rtire_roads PUBLIC cxx_std_17)
