# The core's unit tests on the target (all but those that read files): the host's test sources, built against the project's
# own CppUTest-compatible harness, run under QEMU (registered as a host CTest test).
set(target_test_sources
  ../unit/test_placement.cpp ../unit/test_kd_tree.cpp ../unit/test_motion_generator.cpp
  ../unit/test_authority_arbitrator.cpp ../unit/test_energy_tank.cpp ../unit/test_spatial_spring.cpp
  ../unit/test_impedance_controller.cpp ../unit/test_reference_integrator.cpp ../unit/test_task_space.cpp
  ../unit/test_controller.cpp ../unit/test_controller_properties.cpp
  ../unit/test_protocol.cpp ../unit/test_siphash.cpp ../unit/test_authenticated_frame.cpp
  ../unit/test_session.cpp ../unit/test_link_settings.cpp ../unit/test_link_server.cpp ../unit/test_authenticated_link.cpp ../unit/test_net.cpp ../unit/test_elementary.cpp)
add_executable(tandem-target-tests harness.cpp ${target_test_sources})
# The harness's header first, so that <CppUTest/TestHarness.h> is this one.
target_include_directories(tandem-target-tests BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(tandem-target-tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)  # support/
# _DEFAULT_SOURCE: newlib's M_PI, as glibc gives it on the host.
target_compile_definitions(tandem-target-tests PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" _DEFAULT_SOURCE)
target_link_libraries(tandem-target-tests PRIVATE tandem_board tandem_link_server tandem_board_setup tandem_protocol
                      tandem_core tandem_task_tables tandem_plants tandem_robot_Fr3)
# (-Wno-psabi: GCC's notes that std::vector's argument passing changed in GCC 7.1.)
target_compile_options(tandem-target-tests PRIVATE -Wno-psabi)
target_link_options(tandem-target-tests PRIVATE -T${PROJECT_SOURCE_DIR}/firmware/board/mps2_an500/mps2_an500.ld
                    -Wl,--defsym=TANDEM_TEST_HEAP=1 -u _printf_float)
set_target_properties(tandem-target-tests PROPERTIES SUFFIX .elf)

# The harness's own negative test: an image whose tests fail on purpose.
add_executable(tandem-harness-probe harness.cpp harness_probe.cpp)
target_include_directories(tandem-harness-probe BEFORE PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem-harness-probe PRIVATE tandem_board)
target_link_options(tandem-harness-probe PRIVATE -T${PROJECT_SOURCE_DIR}/firmware/board/mps2_an500/mps2_an500.ld
                    -Wl,--defsym=TANDEM_TEST_HEAP=1 -u _printf_float)
set_target_properties(tandem-harness-probe PROPERTIES SUFFIX .elf)
