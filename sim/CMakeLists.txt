add_library(tandem_sim_plants INTERFACE)
target_include_directories(tandem_sim_plants INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem_sim_plants INTERFACE tandem_core)

add_executable(tandem-demo closed_loop_demo.cpp)
target_link_libraries(tandem-demo PRIVATE tandem_codegen tandem_sim_plants)

add_executable(tandem-record record_run.cpp)
target_include_directories(tandem-record PRIVATE ${PROJECT_SOURCE_DIR}/firmware/app)
target_link_libraries(tandem-record PRIVATE tandem_codegen tandem_sim_plants tandem_protocol
                      tandem_task_button_press tandem_robot_Fr3)
