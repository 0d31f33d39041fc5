# rtire::core: portable and pure. No heap, no exceptions, no I/O, no mutable globals, no clock.
# The roads (core/roads/: surfaces and the enveloping contact) are their own target.
add_subdirectory(roads)
add_library(rtire_core
  src/status.cpp
  src/rmath.cpp
  src/tir.cpp
  src/param_reader.cpp
  src/model.cpp
  src/models.cpp
  src/model_blob.cpp
  src/models/harty.cpp
  src/kinematics.cpp
  src/transient.cpp
  src/tire.cpp
  src/corner.cpp
  src/models/mf.cpp
  src/models/mf_eval.cpp
  src/models/mf_check.cpp
  src/models/linear.cpp
  src/models/hsri.cpp
  src/models/fiala.cpp
  src/models/foundation.cpp
  src/models/brush.cpp
)
add_library(rtire::core ALIAS rtire_core)
set_target_properties(rtire_core PROPERTIES EXPORT_NAME core)
target_include_directories(rtire_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Eigen's config is PUBLIC so every TU (including a host simulator's) sees the same layout.
target_link_libraries(rtire_core PUBLIC Eigen3::Eigen rtire_roads PRIVATE $<BUILD_INTERFACE:rtire_core_flags>)
target_compile_definitions(rtire_core PUBLIC EIGEN_RUNTIME_NO_MALLOC
  $<$<STREQUAL:${RTIRE_REAL},float>:RTIRE_REAL_IS_FLOAT>)
target_compile_features(rtire_core PUBLIC cxx_std_17)
