# The controller core: no heap, no exceptions, no RTTI, no recursion in the tick.
add_library(tandem_core STATIC
  src/authority_arbitrator.cpp
  src/controller_params.cpp
  src/demonstration.cpp
  src/elementary.cpp
  src/energy_tank.cpp
  src/impedance_controller.cpp
  src/kd_tree.cpp
  src/motion_generator.cpp
  src/placement.cpp
  src/reference_integrator.cpp
  src/so3.cpp
  src/spatial_spring.cpp
)
add_library(Tandem::core ALIAS tandem_core)
target_include_directories(tandem_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
set_target_properties(tandem_core PROPERTIES EXPORT_NAME core)
target_link_libraries(tandem_core PUBLIC Eigen3::Eigen)
# Identical arithmetic on host and target: no vectorization differences.
target_compile_definitions(tandem_core PUBLIC EIGEN_DONT_VECTORIZE EIGEN_MPL2_ONLY)
target_compile_options(tandem_core PRIVATE -fno-exceptions -fno-rtti)
