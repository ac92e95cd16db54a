# The task tables (kd-tree, arc lengths) and the demonstration reader: plain C++ on the core,
# built by the host's generator and by the target's tests (with exceptions there: they throw
# on bad input).
add_library(tandem_task_tables STATIC src/task_tables.cpp src/demonstration_csv.cpp src/demonstration_limits.cpp)
target_include_directories(tandem_task_tables PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                     $<INSTALL_INTERFACE:include>)
target_link_libraries(tandem_task_tables PUBLIC tandem_core)
set_target_properties(tandem_task_tables PROPERTIES EXPORT_NAME task_tables)
if(CMAKE_CROSSCOMPILING)
  target_compile_options(tandem_task_tables PRIVATE -fexceptions)
  return()
endif()

# Files written whole or not at all, exact double literals, files read whole (every tool
# that reads or writes files).
add_library(tandem_output STATIC src/output.cpp src/files.cpp)
target_include_directories(tandem_output PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                $<INSTALL_INTERFACE:include>)
set_target_properties(tandem_output PROPERTIES EXPORT_NAME output)

# Host library: reads and validates models, builds the task tables, emits them as C++.
find_package(yaml-cpp REQUIRED)
find_package(OpenSSL REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
add_library(tandem_codegen STATIC
  src/contact_expectation.cpp
  src/emit_robot.cpp
  src/emit_task.cpp
  src/lasa.cpp
  src/robot_description.cpp
  src/task_file.cpp
)
add_library(Tandem::codegen ALIAS tandem_codegen)
target_include_directories(tandem_codegen PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                 $<INSTALL_INTERFACE:include>)
set_target_properties(tandem_codegen PROPERTIES EXPORT_NAME codegen)
target_link_libraries(tandem_codegen PUBLIC tandem_core tandem_task_tables tandem_output PRIVATE yaml-cpp OpenSSL::Crypto PkgConfig::MATIO PkgConfig::URDFDOM)

add_executable(tandem-codegen tandem_codegen_main.cpp)
target_link_libraries(tandem-codegen PRIVATE tandem_codegen)

# In this build, tandem_add_task uses the targets by their own names; or another build's
# generator (TANDEM_CODEGEN_EXECUTABLE: the sanitizer build generates with the release
# build's instead of building an instrumented one to run once).
set(TANDEM_CODEGEN_EXECUTABLE "" CACHE FILEPATH "a tandem-codegen to generate the tasks with (default: this build's)")
if(TANDEM_CODEGEN_EXECUTABLE)
  set(TANDEM_CODEGEN_COMMAND ${TANDEM_CODEGEN_EXECUTABLE} CACHE INTERNAL "" FORCE)
else()
  set(TANDEM_CODEGEN_COMMAND tandem-codegen CACHE INTERNAL "" FORCE)
endif()
set(TANDEM_CORE_TARGET tandem_core CACHE INTERNAL "")
include(TandemTask.cmake)
