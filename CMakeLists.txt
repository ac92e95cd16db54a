cmake_minimum_required(VERSION 3.25)
project(Tandem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TANDEM_COVERAGE "Instrument for coverage (gcov)" OFF)
option(TANDEM_BENCHMARKS "Build the Google Benchmark programs" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Werror)
# Same floating-point results on host and target (no fused multiply-add contraction).
add_compile_options(-ffp-contract=off)
if(TANDEM_COVERAGE)
  add_compile_options(--coverage -O0 -fno-inline)
  add_link_options(--coverage)
endif()

find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)

enable_testing()

add_subdirectory(firmware/core)
add_subdirectory(codegen)
add_subdirectory(sim)
add_subdirectory(tests)
