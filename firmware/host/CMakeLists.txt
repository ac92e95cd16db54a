# The host's side of the link to a board: QEMU running the image with its Ethernet on a
# datagram socket, a plain UDP socket for a board on a network, a fault injector.
add_library(tandem_firmware_host STATIC src/qemu_board.cpp src/udp_socket.cpp src/fault_injector.cpp
            src/recording.cpp src/key_file.cpp)
target_include_directories(tandem_firmware_host PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem_firmware_host PUBLIC tandem_protocol tandem_net tandem_link_server PRIVATE tandem_output)

add_executable(tandem-replay replay_main.cpp)
target_link_libraries(tandem-replay PRIVATE tandem_firmware_host tandem_board_setup tandem_output tandem_task_button_press
                      tandem_robot_Fr3)

# The board's link server on a host UDP socket (the loopback tests reach it as a real board).
add_executable(tandem-link-server link_server_main.cpp)
target_include_directories(tandem-link-server PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # src/wait_readable.hpp
target_link_libraries(tandem-link-server PRIVATE tandem_firmware_host tandem_link_server tandem_board_setup tandem_task_button_press
                      tandem_robot_Fr3)
