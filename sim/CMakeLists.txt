add_subdirectory(plants)

add_executable(tandem-demo closed_loop_demo.cpp)
target_link_libraries(tandem-demo PRIVATE tandem_codegen tandem_plants)

add_executable(tandem-record record_run.cpp)
target_link_libraries(tandem-record PRIVATE tandem_codegen tandem_plants tandem_protocol tandem_board_setup
                      tandem_task_button_press tandem_robot_Fr3)

# The simulation of the paper's experiments on a Simbody Franka Research 3.
find_package(Simbody REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)
add_library(tandem_sim STATIC scenario.cpp controllers.cpp simulation.cpp metrics.cpp
            tank_account.cpp)
target_include_directories(tandem_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem_sim PUBLIC tandem_codegen tandem_firmware_host tandem_board_setup tandem_robot_Fr3 tandem_simbody_arm
                      nlohmann_json::nlohmann_json yaml-cpp)
target_compile_definitions(tandem_sim PUBLIC TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(tandem-sim tandem_sim.cpp)
target_link_libraries(tandem-sim PRIVATE tandem_sim)
add_subdirectory(lasa)
