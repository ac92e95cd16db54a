cmake_minimum_required(VERSION 3.25)
project(Tandem VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TANDEM_COVERAGE "Instrument for coverage (gcov)" OFF)
option(TANDEM_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TANDEM_SANITIZE "Instrument with AddressSanitizer and UndefinedBehaviorSanitizer (the unit tests)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic -Werror)
# Same floating-point results on host and target (no fused multiply-add contraction).
set(TANDEM_FP_CONTRACT off CACHE STRING "-ffp-contract= (off: host and target compute the same bits)")
add_compile_options(-ffp-contract=${TANDEM_FP_CONTRACT})
if(TANDEM_COVERAGE)  # -g1 (after Debug's -g, so it wins): line tables, no variable tracking,
  # a tenth less compile time; debug a failing test in a plain Debug build
  add_compile_options(--coverage -O0 -fno-inline -g1)
  add_link_options(--coverage)
endif()
if(TANDEM_SANITIZE)  # any report fails the test that made it; -g1 (after RelWithDebInfo's -g, so it
  # wins): line tables for the reports, no variable tracking (which -g spends minutes on in the
  # generated dynamics); -O1 (after its -O2): ASan's recommended level, which builds the unit
  # tests in two thirds of -O2's time and runs them in 20 s (-O0: 4 minutes). At -O3
  # (Release) GCC 12 warns falsely inside Simbody's headers.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1 -O1)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED CONFIG)

if(CMAKE_CROSSCOMPILING)  # the firmware image: the core, a generated task, the FR3 dynamics
  # Per-function stack use and call graphs for the static worst-case stack (toolchain/stack_usage.py).
  add_compile_options(-ffunction-sections -fdata-sections -fstack-usage -fcallgraph-info=su)
  add_subdirectory(firmware/core)
  add_subdirectory(firmware/net)
  add_subdirectory(firmware/protocol)
  add_subdirectory(firmware/app)
  add_subdirectory(codegen)  # the task tables (the target's tests)
  add_subdirectory(sim/plants)  # the analytic plants (the target's tests)
  add_subdirectory(firmware)
  add_subdirectory(tests/target)
  return()
endif()

find_package(PkgConfig REQUIRED)
# Debian's interpreter for the Python tools and the module (its numpy, matplotlib, pytest,
# scapy and yaml), not another one first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()

enable_testing()

option(TANDEM_FUZZ "Build only the libFuzzer targets and what they test (clang)" OFF)
if(TANDEM_FUZZ)
  # The libraries under test are instrumented too.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(firmware/core)
  add_subdirectory(firmware/net)
  add_subdirectory(firmware/protocol)
  add_subdirectory(firmware/app)
  add_subdirectory(codegen)
  add_subdirectory(model)  # the tick's target runs the FR3 on the button task
  add_subdirectory(sim/plants)
  add_subdirectory(tests/fuzz)
  return()
endif()

option(TANDEM_PYTHON "Build the Python module tandem (pybind11; python/)" ON)
if(TANDEM_PYTHON)  # the libraries link into a shared module
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_subdirectory(firmware/core)
add_subdirectory(firmware/net)
add_subdirectory(firmware/protocol)
add_subdirectory(firmware/app)
add_subdirectory(firmware/host)
add_subdirectory(codegen)
add_subdirectory(model)
# The programs and tests from here on compile each target's files together in batches of
# eight (CMake's unity build: half the build's time; file-local names must differ within a
# target, CONTRIBUTING.md). The core, the link and code generation above keep one object per
# file, as the board builds them.
option(TANDEM_UNITY_BUILD "Compile the programs' and tests' files together in batches" ON)
set(CMAKE_UNITY_BUILD ${TANDEM_UNITY_BUILD})
add_subdirectory(sim)
add_subdirectory(verification)
add_subdirectory(tests)
if(TANDEM_PYTHON)
  add_subdirectory(python)
endif()

# `cmake --install` gives a package that find_package(Tandem) finds: the core, the
# generator (library and command) and tandem_add_task.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set_target_properties(tandem-codegen PROPERTIES EXPORT_NAME tandem-codegen)
install(TARGETS tandem_core tandem_task_tables tandem_output tandem_codegen tandem-codegen EXPORT TandemTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY firmware/core/tandem codegen/tandem DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})  # tandem/, tandem/codegen/
set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/Tandem)
install(EXPORT TandemTargets NAMESPACE Tandem:: DESTINATION ${config_dir})
configure_package_config_file(cmake/TandemConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/TandemConfig.cmake
                              INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/TandemConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/TandemConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/TandemConfigVersion.cmake
              codegen/TandemTask.cmake DESTINATION ${config_dir})
