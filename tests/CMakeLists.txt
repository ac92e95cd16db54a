pkg_check_modules(CPPUTEST REQUIRED IMPORTED_TARGET cpputest)

# A CppUTest program. Its files are compiled together in batches (the unity build), and
# CppUTest's leak detector defines `new` as a macro: each file starts without it, so that it
# cannot reach the standard and Eigen headers a later file of the batch includes.
function(tandem_cpputest_program target)
  target_link_libraries(${target} PRIVATE PkgConfig::CPPUTEST)
  set_target_properties(${target} PROPERTIES UNITY_BUILD_CODE_BEFORE_INCLUDE "#undef new")
endfunction()

add_library(tandem_test_support INTERFACE)
target_include_directories(tandem_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tandem_test_support INTERFACE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

find_package(orocos_kdl REQUIRED)
find_package(OpenSSL REQUIRED)  # an independent SipHash (unit.SipHashOpenSsl)
find_package(Simbody REQUIRED)

# The unit tests: one program per library under test, each linking only what that library
# needs; the groups are registered once each in unit/groups.cmake. Each test is labelled
# with its program (the sanitizer build leaves out `robot`, whose oracles are KDL and
# Simbody; the generated dynamics it checks run under the sanitizers in `core`).
#   tandem_unit_test_program(PROGRAM [SUPPORT file...] LINK target...)
# SUPPORT: the program's shared test code. A program's files are built -fno-exceptions but
# for its main and the EXCEPTIONS groups' (-fexceptions, each compiled alone), and together
# in batches (CMake's unity build: file-local names must differ between a program's files).
function(tandem_unit_test_program program)
  cmake_parse_arguments(arg "" "" "SUPPORT;LINK" ${ARGN})
  set(name tandem_${program}_tests)
  add_executable(${name} unit/main.cpp ${arg_SUPPORT})
  target_link_libraries(${name} PRIVATE tandem_test_support ${arg_LINK})
  tandem_cpputest_program(${name})
  target_compile_options(${name} PRIVATE -fno-exceptions)
  set_source_files_properties(unit/main.cpp TARGET_DIRECTORY ${name} PROPERTIES COMPILE_OPTIONS -fexceptions)
  # ... and every group its binary has is registered (CppUTest's -lg lists them).
  add_test(NAME unit.${program}.EveryGroupHasATest
           COMMAND sh -c "for g in $($<TARGET_FILE:${name}> -lg); do case ' $<JOIN:$<TARGET_PROPERTY:${name},TANDEM_GROUPS>, > ' in \
*\" $g \"*) ;; *) echo \"test group $g of ${name} is not registered (tests/unit/groups.cmake)\"; exit 1;; esac; done")
  set_tests_properties(unit.${program}.EveryGroupHasATest PROPERTIES LABELS ${program})
  add_dependencies(tandem_unit_tests ${name})
endfunction()

function(tandem_unit_group group program)
  cmake_parse_arguments(arg "ON_TARGET;EXCEPTIONS" "" "" ${ARGN})
  set(name tandem_${program}_tests)
  list(TRANSFORM arg_UNPARSED_ARGUMENTS PREPEND unit/ OUTPUT_VARIABLE sources)
  target_sources(${name} PRIVATE ${sources})
  if(arg_EXCEPTIONS)
    set_source_files_properties(${sources} TARGET_DIRECTORY ${name} PROPERTIES COMPILE_OPTIONS -fexceptions)
  endif()
  set_property(TARGET ${name} APPEND PROPERTY TANDEM_GROUPS ${group})
  add_test(NAME unit.${group} COMMAND ${name} -sg ${group})
  set_tests_properties(unit.${group} PROPERTIES LABELS ${program})
endfunction()

add_custom_target(tandem_unit_tests)  # all of them
set(generated_tasks tandem_task_button_press tandem_task_leaf_polish tandem_task_lasa_leaf_2)
tandem_unit_test_program(core LINK tandem_core tandem_task_tables tandem_plants tandem_robot_Fr3 ${generated_tasks})
tandem_unit_test_program(codegen LINK tandem_codegen tandem_plants yaml-cpp ${generated_tasks})
target_compile_definitions(tandem_codegen_tests PRIVATE TANDEM_GENERATED_DIR="${PROJECT_BINARY_DIR}/model/tandem_tasks"
                                                        TANDEM_TESTS_USE_YAML)
tandem_unit_test_program(robot SUPPORT support/fr3_terms.cpp
                         LINK tandem_codegen tandem_plants tandem_robot_Fr3 tandem_simbody_arm ${orocos_kdl_LIBRARIES})
tandem_unit_test_program(protocol LINK tandem_protocol OpenSSL::Crypto)
tandem_unit_test_program(link SUPPORT support/in_process_board.cpp
                         LINK tandem_link_server tandem_board_setup tandem_firmware_host tandem_protocol tandem_task_tables
                              tandem_plants)
# toolchain/lint.sh runs clang-tidy on it (a host file that instantiates the tick): it keeps
# a compile command of its own.
set_source_files_properties(support/in_process_board.cpp TARGET_DIRECTORY tandem_link_tests
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
include(${CMAKE_CURRENT_SOURCE_DIR}/unit/groups.cmake)
if(TANDEM_COVERAGE)  # a tenth of the random property sweep there (test_controller_properties.cpp)
  target_compile_definitions(tandem_core_tests PRIVATE TANDEM_COVERAGE_BUILD)
  # One object per file: a batch would hold the tick for several robots, and gcov's report
  # of such an object leaves out the branches of the lines the instantiations share, which
  # gcovr (5.2) then counts as not taken.
  set_target_properties(tandem_core_tests PROPERTIES UNITY_BUILD OFF)
endif()
# Debian's Simbody is built without NDEBUG and its headers' inline code depends on it: a
# file that includes them and defines NDEBUG crashes inside Simbody (seen in realizeTopology).
set_source_files_properties(unit/test_robot_dynamics_simbody.cpp TARGET_DIRECTORY tandem_robot_tests
                            PROPERTIES COMPILE_OPTIONS "-fexceptions;-UNDEBUG")

# Counts heap allocations during ticks through replaced operator new and malloc; no
# CppUTest here, because CppUTest replaces operator new itself.
add_executable(tandem_tick_allocations alloc/tick_allocations.cpp)
target_link_libraries(tandem_tick_allocations PRIVATE tandem_test_support tandem_core tandem_task_tables tandem_plants)
target_compile_options(tandem_tick_allocations PRIVATE -fno-exceptions)
add_test(NAME alloc.TickAllocations COMMAND tandem_tick_allocations)

if(TANDEM_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The installed package works for another project (find_package(Tandem)).
# (An instrumented build's libraries need the consumer linked with --coverage.)
set(consumer_link_flags "")
if(TANDEM_COVERAGE)
  set(consumer_link_flags --coverage)
endif()
add_test(NAME install.FindPackage
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/run.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 "${consumer_link_flags}")

# The firmware's self-check on the host (toolchain/firmware.sh compares it with the image).
add_executable(tandem_host_self_check firmware/host_self_check.cpp)
target_link_libraries(tandem_host_self_check PRIVATE tandem_self_check)
target_link_libraries(tandem_host_self_check PRIVATE tandem_task_button_press tandem_robot_Fr3)
target_compile_options(tandem_host_self_check PRIVATE -fno-exceptions)

# Tests of the firmware image under QEMU: they need the cross build (cmake --preset firmware,
# which toolchain/test.sh builds before running CTest) in TANDEM_FIRMWARE_BUILD_DIR.
set(TANDEM_FIRMWARE_BUILD_DIR ${PROJECT_SOURCE_DIR}/build/firmware CACHE PATH "the firmware preset's build folder")
set(firmware_image ${TANDEM_FIRMWARE_BUILD_DIR}/firmware/tandem-firmware.elf)
set(qemu_run qemu-system-arm -M mps2-an500 -display none -monitor none -serial none -chardev stdio,id=semi
             -semihosting-config enable=on,target=native,chardev=semi -kernel)
# The core's unit tests, built for the Cortex-M7 against the project's harness.
add_test(NAME target.UnitTests COMMAND ${qemu_run} ${TANDEM_FIRMWARE_BUILD_DIR}/tests/target/tandem-target-tests.elf)
set_tests_properties(target.UnitTests PROPERTIES PASS_REGULAR_EXPRESSION "OK \\([0-9]+ tests" TIMEOUT 600)
# ... and the harness reports failures: two planted ones, exit code 2.
list(JOIN qemu_run " " qemu_line)
add_test(NAME target.HarnessFails
         COMMAND sh -c "out=$(${qemu_line} ${TANDEM_FIRMWARE_BUILD_DIR}/tests/target/tandem-harness-probe.elf); code=$?; \
echo \"$out\"; [ $code -eq 2 ] && echo \"$out\" | grep -q 'Errors (2 failures, 3 tests'")
# The self-check image under QEMU prints what the same check prints on the host.
add_test(NAME firmware.SelfCheckEqualsHost
         COMMAND sh -c "target=$(${qemu_line} ${TANDEM_FIRMWARE_BUILD_DIR}/firmware/tandem-self-check.elf | tr -d '\\r'); \
host=$($<TARGET_FILE:tandem_host_self_check>); echo \"$target\"; [ -n \"$host\" ] && [ \"$target\" = \"$host\" ]")
set_tests_properties(firmware.SelfCheckEqualsHost PROPERTIES LABELS release)  # the optimized host check
# The link's costs on the M7 (instructions under -icount): a forged frame, the worst datagram
# and the authentication's added cost per exchange within their budgets.
add_test(NAME firmware.LinkCost COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/firmware/check_link_cost.py
         ${TANDEM_FIRMWARE_BUILD_DIR}/firmware/tandem-link-cost.elf)
# The image itself refuses a setting out of its range (the host refuses them before QEMU
# starts, so the image is started here directly): it names the setting and exits with 2.
add_test(NAME firmware.ImageRefusesSettingsOutOfRange
         COMMAND sh -c "for s in watchdog_ms=0 watchdog_ms=4294967295 watchdog_ms=1001 port=70000 port=0 min_tick_us=1001 max_age_us=x; do \
out=$(timeout 60 ${qemu_line} ${firmware_image} -append \"tandem $s auth=off\" 2>&1); code=$?; \
key=\${s%%=*}; echo \"$s: exit $code: $out\"; \
[ $code -eq 2 ] && echo \"$out\" | grep -q \"setting $key out of range\" || exit 1; done")
# Link, protocol, network and watchdog over QEMU's emulated Ethernet; the link server on a
# loopback UDP socket.
add_executable(tandem_firmware_tests firmware/main.cpp firmware/test_firmware_link.cpp firmware/test_loopback_link.cpp)
target_link_libraries(tandem_firmware_tests PRIVATE tandem_board_setup)
target_compile_definitions(tandem_firmware_tests PRIVATE TANDEM_FIRMWARE_IMAGE="${firmware_image}"
                           TANDEM_FIRMWARE_RELEASE_IMAGE="${TANDEM_FIRMWARE_BUILD_DIR}/firmware/tandem-firmware-release.elf"
                           TANDEM_LINK_SERVER="$<TARGET_FILE:tandem-link-server>")
target_link_libraries(tandem_firmware_tests PRIVATE tandem_firmware_host)
tandem_cpputest_program(tandem_firmware_tests)
add_dependencies(tandem_firmware_tests tandem-link-server)
add_test(NAME firmware.Link COMMAND tandem_firmware_tests -sg FirmwareLink)
add_test(NAME firmware.LoopbackLink COMMAND tandem_firmware_tests -sg LoopbackLink)
set_tests_properties(firmware.Link firmware.LoopbackLink PROPERTIES TIMEOUT 300)
# A recorded button_press run replayed to the image: commands equal the host core's, the
# optimized one (label release: the image is compiled optimized too).
add_test(NAME firmware.Record COMMAND tandem-record --seconds 2 --out ${CMAKE_CURRENT_BINARY_DIR}/button_press_2s.tlog)
set_tests_properties(firmware.Record PROPERTIES FIXTURES_SETUP recording)
add_test(NAME firmware.ReplayEqualsHostCore
         COMMAND tandem-replay --image ${firmware_image} --recording ${CMAKE_CURRENT_BINARY_DIR}/button_press_2s.tlog
                 --ticks 2000 --tolerance 0 --pcap ${CMAKE_CURRENT_BINARY_DIR}/replay.pcap)
set_tests_properties(firmware.ReplayEqualsHostCore PROPERTIES FIXTURES_REQUIRED recording FIXTURES_SETUP pcap
                     TIMEOUT 600)
# Its frames on the wire, decoded by scapy (Debian's python3-scapy, hence Debian's python3):
# checksums, lengths, addresses, the ARP exchange, one protocol frame per datagram.
add_test(NAME firmware.PcapChecksByScapy
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/firmware/check_pcap.py ${CMAKE_CURRENT_BINARY_DIR}/replay.pcap 2000)
set_tests_properties(firmware.PcapChecksByScapy PROPERTIES FIXTURES_REQUIRED pcap)
set_tests_properties(firmware.Record firmware.ReplayEqualsHostCore firmware.PcapChecksByScapy PROPERTIES LABELS release)

# The simulation scenarios, shortened (sim/; the firmware comparison needs the cross build).
add_subdirectory(sim)

# The passivity suite's plant (verification/).
add_subdirectory(verification)

# The LASA benchmark (lasa/).
add_subdirectory(lasa)

# The longest first: CTest orders a fresh build's tests by COST (about their seconds here),
# later runs by the times it recorded, so that no long test starts last.
set_tests_properties(unit.ClosedLoop PROPERTIES COST 30)
set_tests_properties(unit.TankPort PROPERTIES COST 20)
set_tests_properties(target.UnitTests PROPERTIES COST 15)
set_tests_properties(install.FindPackage PROPERTIES COST 10)

# In the sanitizer build, the unit tests run under ASan and UBSan; these planted defects
# show that the sanitizers are on and that a report fails the program.
if(TANDEM_SANITIZE)
  add_executable(tandem_sanitizer_probe sanitize/probe.cpp)
  # UBSan's own bounds checks off here, so that the read past the end reaches ASan.
  target_compile_options(tandem_sanitizer_probe PRIVATE -fno-sanitize=bounds,object-size)
  add_test(NAME sanitize.OutOfBoundsReported COMMAND tandem_sanitizer_probe bounds)
  set_tests_properties(sanitize.OutOfBoundsReported PROPERTIES
                       PASS_REGULAR_EXPRESSION "AddressSanitizer: heap-buffer-overflow")
  add_test(NAME sanitize.OverflowReported COMMAND tandem_sanitizer_probe overflow)
  set_tests_properties(sanitize.OverflowReported PROPERTIES
                       PASS_REGULAR_EXPRESSION "runtime error: signed integer overflow")
endif()

# tandem-codegen on a demonstration with one cell at 1e308 m: the error names the file, the
# line and the column, and the output folder stays empty.
add_test(NAME codegen.AbsurdDemonstrationWritesNothing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/codegen/rejects_absurd.sh $<TARGET_FILE:tandem-codegen>
                 ${CMAKE_CURRENT_SOURCE_DIR}/codegen/absurd_task.yaml ${CMAKE_CURRENT_BINARY_DIR}/codegen_absurd)
