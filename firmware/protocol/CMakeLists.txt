# The board <-> host link: frames, the byte-wise parser and the two messages. Built for
# both the firmware image and the host (no heap, no exceptions).
add_library(tandem_protocol STATIC src/crc32.cpp src/frame.cpp src/frame_parser.cpp src/messages.cpp
                                   src/siphash.cpp src/authenticated_frame.cpp src/session.cpp src/key_text.cpp)
target_include_directories(tandem_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem_protocol PUBLIC tandem_core tandem_net)
target_compile_options(tandem_protocol PRIVATE -fno-exceptions -fno-rtti)
