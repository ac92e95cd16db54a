# The unit tests on the target: the host's test sources of the groups registered ON_TARGET,
# built against the project's own CppUTest-compatible harness, run under QEMU (registered as
# a host CTest test).
set(target_test_sources "")
function(tandem_unit_group group program)
  cmake_parse_arguments(arg "ON_TARGET;EXCEPTIONS" "" "" ${ARGN})
  if(arg_ON_TARGET)
    list(TRANSFORM arg_UNPARSED_ARGUMENTS PREPEND ../unit/ OUTPUT_VARIABLE sources)
    set(target_test_sources ${target_test_sources} ${sources} PARENT_SCOPE)
  endif()
endfunction()
include(${CMAKE_CURRENT_SOURCE_DIR}/../unit/groups.cmake)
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
