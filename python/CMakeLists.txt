# The Python module `tandem` (pybind11): the native part _tandem and the package beside it in
# the build tree (PYTHONPATH=<build>/python imports it), installed with the project.
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimization, so the module computes what the libraries compute.
pybind11_add_module(_tandem MODULE NO_EXTRAS src/module.cpp src/demonstrations.cpp src/tasks.cpp
                    src/controller.cpp src/simulation.cpp src/verification.cpp src/lasa.cpp)
# SUNDIALS first, as for tandem-verify (verification/CMakeLists.txt): Simbody's SimTKmath
# carries an older copy of CVODE's symbols, and the first library that has a symbol gives it.
find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode)
target_link_libraries(_tandem PRIVATE SUNDIALS::cvode tandem_verification tandem_sim tandem_lasa
                      tandem_firmware_host tandem_board_setup tandem_robot_Fr3 tandem_plants)
target_compile_definitions(_tandem PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(_tandem PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tandem
                                         CXX_VISIBILITY_PRESET hidden)

set(package_files __init__.py sim.py verification.py lasa.py)
foreach(f IN LISTS package_files)
  configure_file(tandem/${f} ${CMAKE_CURRENT_BINARY_DIR}/tandem/${f} COPYONLY)
endforeach()

set(TANDEM_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "Where `cmake --install` puts the package")
install(TARGETS _tandem LIBRARY DESTINATION ${TANDEM_PYTHON_INSTALL_DIR}/tandem)
list(TRANSFORM package_files PREPEND tandem/)
install(FILES ${package_files} DESTINATION ${TANDEM_PYTHON_INSTALL_DIR}/tandem)

# pytest (Debian's) on the module, and the examples (label release: the optimized build's
# tools are their oracles, and the firmware image for the replay).
add_test(NAME python.Tests
         COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set_tests_properties(python.Tests PROPERTIES LABELS release COST 15 TIMEOUT 1200
                     ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};TANDEM_BUILD_DIR=${CMAKE_BINARY_DIR};TANDEM_FIRMWARE_IMAGE=${TANDEM_FIRMWARE_BUILD_DIR}/firmware/tandem-firmware.elf;MPLBACKEND=Agg")
# The Python path's overhead against the C++ loop (a benchmark: it reports, asserts nothing
# on time; python/README.md has the figures).
add_test(NAME python.Benchmark
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/batch_tick.py --rounds 2
                 --recording ${PROJECT_BINARY_DIR}/tests/button_press_2s.tlog --out ${CMAKE_CURRENT_BINARY_DIR}/benchmark)
set_tests_properties(python.Benchmark PROPERTIES LABELS release FIXTURES_REQUIRED recording
                     ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};MPLBACKEND=Agg")
