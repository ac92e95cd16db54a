# libFuzzer targets for the task-file and CSV parsers, the board's link (unauthenticated and
# authenticated), its network stack
# and the tick (clang only: TANDEM_FUZZ=ON).
foreach(target fuzz_task_file fuzz_demonstration_csv fuzz_link fuzz_session fuzz_net fuzz_tick)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE tandem_codegen)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
target_compile_definitions(fuzz_task_file PRIVATE TANDEM_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
target_link_libraries(fuzz_link PRIVATE tandem_link_server tandem_plants)
target_link_libraries(fuzz_session PRIVATE tandem_link_server tandem_plants)
target_link_libraries(fuzz_net PRIVATE tandem_net)
target_link_libraries(fuzz_tick PRIVATE tandem_board_setup tandem_task_button_press tandem_robot_Fr3)
