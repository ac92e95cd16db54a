add_subdirectory(plants)

# Figures: gnuplot run without a shell (tandem-sim, tandem-lasa).
add_library(tandem_gnuplot STATIC gnuplot.cpp)
target_include_directories(tandem_gnuplot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem_gnuplot PRIVATE tandem_output)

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
            tank_account.cpp replay_page.cpp scenario_run.cpp)
target_include_directories(tandem_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem_sim PUBLIC tandem_codegen tandem_firmware_host tandem_board_setup tandem_robot_Fr3 tandem_simbody_arm
                      nlohmann_json::nlohmann_json yaml-cpp PRIVATE tandem_gnuplot)
target_compile_definitions(tandem_sim PUBLIC TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The replay page's template (sim/replay): the page and its npm libraries, pinned in
# package-lock.json and installed by toolchain/setup.sh, bundled into one HTML file.
find_program(NODE_EXECUTABLE node)
set(replay_dir ${CMAKE_CURRENT_SOURCE_DIR}/replay)
if(NOT NODE_EXECUTABLE OR NOT EXISTS ${replay_dir}/node_modules/esbuild/package.json)
  message(FATAL_ERROR "sim/replay: Node.js or its npm packages are missing (toolchain/setup.sh installs them)")
endif()
set(replay_template ${CMAKE_CURRENT_BINARY_DIR}/replay/replay_page.html)
file(GLOB replay_sources CONFIGURE_DEPENDS ${replay_dir}/src/*)
add_custom_command(OUTPUT ${replay_template}
                   COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/replay
                   COMMAND ${NODE_EXECUTABLE} ${replay_dir}/build.mjs ${replay_template}
                   DEPENDS ${replay_sources} ${replay_dir}/build.mjs ${replay_dir}/package-lock.json
                   COMMENT "Bundling the replay page (sim/replay)")
add_custom_target(tandem_replay_page DEPENDS ${replay_template})
add_dependencies(tandem_sim tandem_replay_page)
target_compile_definitions(tandem_sim PUBLIC TANDEM_REPLAY_TEMPLATE="${replay_template}")

add_executable(tandem-sim tandem_sim.cpp)
target_link_libraries(tandem-sim PRIVATE tandem_sim)
add_subdirectory(lasa)
