# Another project using an installed Tandem: find_package, a generated task, a tick.
cmake_minimum_required(VERSION 3.25)
project(TandemConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(Tandem 0.1 REQUIRED)
tandem_add_task(button_press ${TASK_FILE})
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE tandem_task_button_press)
