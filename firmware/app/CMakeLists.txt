# The board's application pieces that the host builds too (header-only): the controller's
# board settings, the link server, the self-check. The images themselves are in
# firmware/CMakeLists.txt (cross build).
add_library(tandem_board_setup INTERFACE)  # fr3_setup.hpp
target_include_directories(tandem_board_setup INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem_board_setup INTERFACE tandem_core)

add_library(tandem_link_server INTERFACE)  # link_server.hpp, link_settings.hpp
target_include_directories(tandem_link_server INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem_link_server INTERFACE tandem_protocol)

add_library(tandem_self_check INTERFACE)  # self_check.hpp
target_include_directories(tandem_self_check INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem_self_check INTERFACE tandem_core)
