# The plants the simulation, the passivity suite and the tests share, and their one closed loop
# (tandem/plants/closed_loop.hpp).
# tandem_plants: the analytic ones, header-only (the gantry arms, a rigid serial robot on a
# robot model's terms); every build has them (the target's tests and the fuzzers too).
add_library(tandem_plants INTERFACE)
target_include_directories(tandem_plants INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem_plants INTERFACE tandem_core)
if(CMAKE_CROSSCOMPILING OR TANDEM_FUZZ)
  return()
endif()

# tandem_simbody_arm: a URDF robot as a Simbody multibody system (the FR3 of the scenarios and
# of the suite; the tests' reference dynamics use its chain).
find_package(Simbody REQUIRED)
add_library(tandem_simbody_arm STATIC src/simbody_chain.cpp src/simbody_arm.cpp)
target_link_libraries(tandem_simbody_arm PUBLIC tandem_plants tandem_codegen SimTKsimbody)
# Debian's Simbody is built without NDEBUG and its headers' inline code depends on it.
target_compile_options(tandem_simbody_arm PRIVATE -UNDEBUG)
