find_package(benchmark REQUIRED)
add_executable(tandem_bench_kd_tree bench_kd_tree.cpp)
target_link_libraries(tandem_bench_kd_tree PRIVATE tandem_core benchmark::benchmark)
add_executable(tandem_bench_tick bench_tick.cpp)
target_link_libraries(tandem_bench_tick PRIVATE tandem_test_support tandem_core tandem_task_tables tandem_plants
                                                benchmark::benchmark)
add_executable(tandem_bench_dynamics bench_dynamics.cpp)
target_link_libraries(tandem_bench_dynamics PRIVATE tandem_test_support tandem_codegen tandem_plants tandem_robot_Fr3 ${orocos_kdl_LIBRARIES}
                                                   benchmark::benchmark)
