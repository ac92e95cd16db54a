# The firmware image for QEMU's mps2-an500 (cross build: toolchain/arm-none-eabi.cmake).
# Needs the host's tandem-codegen (TANDEM_CODEGEN_EXECUTABLE) to generate the task and the
# robot dynamics it links.
if(NOT TANDEM_CODEGEN_EXECUTABLE)
  message(FATAL_ERROR "set TANDEM_CODEGEN_EXECUTABLE to a host build's tandem-codegen")
endif()
set(TANDEM_CODEGEN_COMMAND ${TANDEM_CODEGEN_EXECUTABLE})
set(TANDEM_CORE_TARGET tandem_core)
include(${PROJECT_SOURCE_DIR}/codegen/TandemTask.cmake)
set(TANDEM_FIRMWARE_TASK button_press CACHE STRING "the task the image links (model/tasks/<name>)")
set(TANDEM_WATCHDOG_MS 20 CACHE STRING "watchdog time without a valid measurement (ms)")
tandem_add_task(${TANDEM_FIRMWARE_TASK} ${PROJECT_SOURCE_DIR}/model/tasks/${TANDEM_FIRMWARE_TASK}/task.yaml)
tandem_add_robot(Fr3 ${PROJECT_SOURCE_DIR}/model/robots/fr3.urdf ARMATURE 0.1)

add_library(tandem_board STATIC board/mps2_an500/startup.cpp board/mps2_an500/semihosting.cpp
            board/mps2_an500/lan9118.cpp board/mps2_an500/clock.cpp board/mps2_an500/fpu_mode.cpp)
target_include_directories(tandem_board PUBLIC board/mps2_an500)  # tandem/board/
target_link_libraries(tandem_board PUBLIC tandem_net)

# The board's network settings (the semihosting command line overrides ip, host_ip, port).
set(TANDEM_BOARD_MAC "0x02,0x54,0x4E,0x44,0x4D,0x02" CACHE STRING "the board's MAC address (six bytes, C syntax)")
set(TANDEM_BOARD_IP "10.0.0.2" CACHE STRING "the board's IPv4 address")
set(TANDEM_HOST_IP "10.0.0.1" CACHE STRING "the only host the board takes measurements from (0.0.0.0: any)")
set(TANDEM_BOARD_PORT 7700 CACHE STRING "the board's UDP port")
function(tandem_ipv4_literal out text)
  string(REGEX MATCH "^([0-9]+)\\.([0-9]+)\\.([0-9]+)\\.([0-9]+)$" match "${text}")
  if(NOT match)
    message(FATAL_ERROR "not an IPv4 address: '${text}'")
  endif()
  set(${out} "tandem::net::ipv4(${CMAKE_MATCH_1},${CMAKE_MATCH_2},${CMAKE_MATCH_3},${CMAKE_MATCH_4})" PARENT_SCOPE)
endfunction()
tandem_ipv4_literal(board_ip ${TANDEM_BOARD_IP})
tandem_ipv4_literal(host_ip ${TANDEM_HOST_IP})

set(heap_wraps malloc calloc realloc free _malloc_r _calloc_r _realloc_r _free_r)
list(TRANSFORM heap_wraps PREPEND "-Wl,--wrap=")
set(board_link_options -T${CMAKE_CURRENT_SOURCE_DIR}/board/mps2_an500/mps2_an500.ld ${heap_wraps})

# An image: the link server and the controller on a generated task and FR3. A RELEASE image
# has no unauthenticated link and no test key (TANDEM_RELEASE_IMAGE; app/main.cpp).
function(tandem_add_image target task)
  cmake_parse_arguments(PARSE_ARGV 2 image "RELEASE" "" "")
  add_executable(${target} app/main.cpp)
  if(image_RELEASE)
    target_compile_definitions(${target} PRIVATE TANDEM_RELEASE_IMAGE)
  endif()
  target_compile_definitions(${target} PRIVATE TANDEM_TASK_NAME=${task} TANDEM_TASK_HEADER="tandem/tasks/${task}_task.hpp"
                             TANDEM_WATCHDOG_MS=${TANDEM_WATCHDOG_MS} "TANDEM_BOARD_MAC=${TANDEM_BOARD_MAC}"
                             "TANDEM_BOARD_IP=${board_ip}" "TANDEM_HOST_IP=${host_ip}" TANDEM_BOARD_PORT=${TANDEM_BOARD_PORT})
  target_link_libraries(${target} PRIVATE tandem_board tandem_link_server tandem_board_setup tandem_protocol
                        tandem_task_${task} tandem_robot_Fr3)
  target_link_options(${target} PRIVATE ${board_link_options} -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${target}.map)
  set_target_properties(${target} PROPERTIES SUFFIX .elf)
endfunction()
tandem_add_image(tandem-firmware ${TANDEM_FIRMWARE_TASK})
tandem_add_image(tandem-firmware-release ${TANDEM_FIRMWARE_TASK} RELEASE)

# The negative test: a release build that includes the test key must not compile.
add_executable(tandem-release-key-probe EXCLUDE_FROM_ALL app/release_key_probe.cpp)
target_compile_definitions(tandem-release-key-probe PRIVATE TANDEM_RELEASE_IMAGE)
target_link_libraries(tandem-release-key-probe PRIVATE tandem_board tandem_protocol)
target_link_options(tandem-release-key-probe PRIVATE ${board_link_options})

# The button task as the paper made it, taught kinesthetically: with a host build's tandem-sim
# (TANDEM_SIM_EXECUTABLE) the build runs the teaching scenario (seeded, deterministic), and
# the image tandem-firmware-taught links the button task on what it recorded
# (taught/recorded_demonstration.csv, at its own start and goal).
set(TANDEM_SIM_EXECUTABLE "" CACHE FILEPATH "a host build's tandem-sim: the taught button image")
if(TANDEM_SIM_EXECUTABLE)
  set(teaching ${PROJECT_SOURCE_DIR}/sim/scenarios/kinesthetic_button.yaml)
  set(taught ${CMAKE_CURRENT_BINARY_DIR}/taught)
  add_custom_command(
    OUTPUT ${taught}/recorded_demonstration.csv
    COMMAND ${TANDEM_SIM_EXECUTABLE} --scenario ${teaching} --out ${taught} --no-figures > ${taught}.log
    DEPENDS ${TANDEM_SIM_EXECUTABLE} ${teaching} ${PROJECT_SOURCE_DIR}/model/tasks/button_press/task.yaml
            ${PROJECT_SOURCE_DIR}/model/tasks/button_press/demonstration.csv
    COMMENT "Teaching the button press in simulation (${teaching})")
  tandem_add_task(button_press_taught ${PROJECT_SOURCE_DIR}/model/tasks/button_press/task.yaml
                  DEMONSTRATION ${taught}/recorded_demonstration.csv)
  tandem_add_image(tandem-firmware-taught button_press_taught)
endif()

# The self-check image: the controller on a synthetic motion, compared with a host build.
add_executable(tandem-self-check app/self_check_main.cpp)
target_link_libraries(tandem-self-check PRIVATE tandem_board tandem_self_check tandem_task_button_press tandem_robot_Fr3)
target_link_options(tandem-self-check PRIVATE ${board_link_options})
set_target_properties(tandem-self-check PROPERTIES SUFFIX .elf)

# The FPU-mode check's negative test (toolchain/firmware.sh runs it in each mode).
add_executable(tandem-fpu-mode-probe app/fpu_mode_probe.cpp)
target_link_libraries(tandem-fpu-mode-probe PRIVATE tandem_board)
target_link_options(tandem-fpu-mode-probe PRIVATE ${board_link_options})
set_target_properties(tandem-fpu-mode-probe PROPERTIES SUFFIX .elf)

# The negative test: the same link rules on a program that allocates must fail.
add_executable(tandem-firmware-heap-probe EXCLUDE_FROM_ALL app/heap_probe.cpp)
target_link_libraries(tandem-firmware-heap-probe PRIVATE tandem_board)
target_link_options(tandem-firmware-heap-probe PRIVATE ${board_link_options})

# The cost breakdown (parts of a tick, instructions under -icount): toolchain/firmware.sh --cost.
add_executable(tandem-cost app/cost_main.cpp)
target_compile_definitions(tandem-cost PRIVATE TANDEM_TASK_NAME=${TANDEM_FIRMWARE_TASK}
                           TANDEM_TASK_HEADER="tandem/tasks/${TANDEM_FIRMWARE_TASK}_task.hpp")
target_link_libraries(tandem-cost PRIVATE tandem_board tandem_board_setup tandem_task_${TANDEM_FIRMWARE_TASK} tandem_robot_Fr3)
target_link_options(tandem-cost PRIVATE ${board_link_options})
set_target_properties(tandem-cost PROPERTIES SUFFIX .elf)

# The link's costs (instructions under -icount): firmware.LinkCost checks the budgets.
add_executable(tandem-link-cost app/link_cost_main.cpp)
target_compile_definitions(tandem-link-cost PRIVATE TANDEM_TASK_NAME=${TANDEM_FIRMWARE_TASK}
                           TANDEM_TASK_HEADER="tandem/tasks/${TANDEM_FIRMWARE_TASK}_task.hpp")
target_link_libraries(tandem-link-cost PRIVATE tandem_board tandem_link_server tandem_board_setup tandem_protocol
                      tandem_task_${TANDEM_FIRMWARE_TASK} tandem_robot_Fr3)
target_link_options(tandem-link-cost PRIVATE ${board_link_options})
set_target_properties(tandem-link-cost PROPERTIES SUFFIX .elf)

# Static worst-case stack of the tick and of the main loop (with an interrupt on top), from
# the objects' call graphs; the build fails above the budgets (the linker reserves 64 KiB).
set(TANDEM_STACK_BUDGET_TICK 10240 CACHE STRING "worst-case stack of one tick (bytes)")
set(TANDEM_STACK_BUDGET_LOOP 12288 CACHE STRING "worst-case stack of the main loop with an interrupt (bytes)")
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_custom_command(TARGET tandem-firmware POST_BUILD
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/toolchain/stack_usage.py
          --elf $<TARGET_FILE:tandem-firmware>
          --objects ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/tandem-firmware.dir
          --objects ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/tandem_board.dir
          --objects ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/tandem_task_${TANDEM_FIRMWARE_TASK}.dir
          --objects ${PROJECT_BINARY_DIR}/firmware/core --objects ${PROJECT_BINARY_DIR}/firmware/protocol
          --objects ${PROJECT_BINARY_DIR}/firmware/net
          --root "void tandem::tick<tandem::robots::Fr3>=${TANDEM_STACK_BUDGET_TICK}"
          --root "firmware_main+isr=${TANDEM_STACK_BUDGET_LOOP}"
          --isr SysTick_Handler --isr Ethernet_Handler
          --report ${CMAKE_CURRENT_BINARY_DIR}/stack_usage.txt
  COMMENT "Static worst-case stack (budgets: tick ${TANDEM_STACK_BUDGET_TICK} B, main loop ${TANDEM_STACK_BUDGET_LOOP} B)"
  VERBATIM)
