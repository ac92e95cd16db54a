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
tandem_add_task(${TANDEM_FIRMWARE_TASK} ${PROJECT_SOURCE_DIR}/model/tasks/${TANDEM_FIRMWARE_TASK}/task.yaml)
tandem_add_robot(Fr3 ${PROJECT_SOURCE_DIR}/model/robots/fr3.urdf)

add_library(tandem_board STATIC board/mps2_an500/startup.cpp board/mps2_an500/semihosting.cpp)
target_include_directories(tandem_board PUBLIC board/mps2_an500)

add_executable(tandem-firmware app/main.cpp)
target_link_libraries(tandem-firmware PRIVATE tandem_board tandem_task_${TANDEM_FIRMWARE_TASK} tandem_robot_Fr3)
set(heap_wraps malloc calloc realloc free _malloc_r _calloc_r _realloc_r _free_r)
list(TRANSFORM heap_wraps PREPEND "-Wl,--wrap=")
target_link_options(tandem-firmware PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/board/mps2_an500/mps2_an500.ld
                    ${heap_wraps} -Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/tandem-firmware.map)
set_target_properties(tandem-firmware PROPERTIES SUFFIX .elf)

# The negative test: the same link rules on a program that allocates must fail.
add_executable(tandem-firmware-heap-probe EXCLUDE_FROM_ALL app/heap_probe.cpp)
target_link_libraries(tandem-firmware-heap-probe PRIVATE tandem_board)
target_link_options(tandem-firmware-heap-probe PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/board/mps2_an500/mps2_an500.ld
                    ${heap_wraps})
