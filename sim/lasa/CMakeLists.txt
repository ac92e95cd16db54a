# The LASA benchmark's baselines (SEDS, LPV-DS), built optimized in every configuration:
# their learning is thousands of NLopt evaluations over thousands of samples.
set_property(DIRECTORY PROPERTY COMPILE_OPTIONS -Wall -Wextra -Wpedantic -Werror -O2)
find_package(NLopt CONFIG REQUIRED PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/nlopt_cxx NO_DEFAULT_PATH)
add_library(tandem_lasa STATIC gmm.cpp mixture_ds.cpp seds_objective.cpp seds.cpp stable_least_squares.cpp pc_gmm.cpp lpv_ds.cpp)
target_include_directories(tandem_lasa PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# DSDP (Debian's libdsdp-dev): the semidefinite programs of LPV-DS's A-step.
find_path(DSDP_INCLUDE_DIR dsdp/dsdp5.h REQUIRED)
find_library(DSDP_LIBRARY dsdp REQUIRED)
target_link_libraries(tandem_lasa PUBLIC Eigen3::Eigen NLopt::nlopt_cxx PRIVATE ${DSDP_LIBRARY})
target_include_directories(tandem_lasa SYSTEM PRIVATE ${DSDP_INCLUDE_DIR})
find_package(nlohmann_json REQUIRED)
target_sources(tandem_lasa PRIVATE shape_split.cpp vpf_field.cpp evaluation.cpp streamlines.cpp benchmark.cpp report.cpp)
target_link_libraries(tandem_lasa PUBLIC tandem_codegen nlohmann_json::nlohmann_json)

find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
add_executable(tandem-lasa tandem_lasa.cpp)
target_link_libraries(tandem-lasa PRIVATE tandem_lasa tandem_gnuplot CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(tandem-lasa PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
