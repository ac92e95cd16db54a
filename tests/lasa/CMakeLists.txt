# The LASA benchmark: its metrics, and the three methods on Line (reads ../shared/data/lasa);
# then the benchmark itself on a few shapes.
# Every test here runs in the release build (label `release`; toolchain/test.sh): the
# benchmark learns and reproduces with the core optimized, and it adds nothing to the core's
# coverage, which the unit tests measure.
set_property(DIRECTORY PROPERTY LABELS release)
add_executable(tandem_lasa_tests main.cpp test_baselines.cpp test_evaluation.cpp test_seds_objective.cpp
                                 test_stable_least_squares.cpp test_pc_gmm.cpp)
target_link_libraries(tandem_lasa_tests PRIVATE tandem_lasa tandem_codegen)
tandem_cpputest_program(tandem_lasa_tests)
target_compile_definitions(tandem_lasa_tests PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME lasa.Line COMMAND tandem_lasa_tests -v -g LasaLine)
add_test(NAME lasa.Metrics COMMAND tandem_lasa_tests -v -g LasaMetrics)
add_test(NAME lasa.SedsObjective COMMAND tandem_lasa_tests -v -g SedsObjective -g BicElbow)
add_test(NAME lasa.StableLeastSquares COMMAND tandem_lasa_tests -v -g StableLeastSquares)
add_test(NAME lasa.PcGmm COMMAND tandem_lasa_tests -v -g PcGmm)
add_test(NAME lasa.Benchmark
         COMMAND ${CMAKE_COMMAND} -E env python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_benchmark.py
                 $<TARGET_FILE:tandem-lasa> ${CMAKE_CURRENT_BINARY_DIR}/benchmark)
# The longest first on a fresh build (COST: about its seconds here; tests/CMakeLists.txt).
set_tests_properties(lasa.Benchmark PROPERTIES TIMEOUT 900 COST 45)
