# The host's side of the firmware link: QEMU running the image, frames over its UART socket.
add_library(tandem_firmware_host STATIC src/qemu_board.cpp src/recording.cpp)
target_include_directories(tandem_firmware_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem_firmware_host PUBLIC tandem_protocol)

add_executable(tandem-replay replay_main.cpp)
target_include_directories(tandem-replay PRIVATE ${PROJECT_SOURCE_DIR}/firmware/app)
target_link_libraries(tandem-replay PRIVATE tandem_firmware_host tandem_codegen tandem_task_button_press tandem_robot_Fr3)
