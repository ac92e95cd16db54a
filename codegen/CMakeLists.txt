# Host library: reads and validates models, builds the task tables.
add_library(tandem_codegen STATIC
  src/demonstration_csv.cpp
  src/task_tables.cpp
)
add_library(Tandem::codegen ALIAS tandem_codegen)
target_include_directories(tandem_codegen PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(tandem_codegen PUBLIC tandem_core)
