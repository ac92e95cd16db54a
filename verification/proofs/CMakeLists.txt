# z3 ships no CMake package on Debian 12.
find_library(Z3_LIBRARY z3 REQUIRED)
find_path(Z3_INCLUDE_DIR z3++.h REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_executable(tandem-prove prove.cpp)
target_include_directories(tandem-prove SYSTEM PRIVATE ${Z3_INCLUDE_DIR})
target_link_libraries(tandem-prove PRIVATE tandem_core ${Z3_LIBRARY} CLI11::CLI11)

foreach(proof tank-bounds tank-tick-bounds latch-holds tank-inflow-sign authority-bounds authority-filter-real tank-bounds-continuous-rule)
  add_test(NAME verification.proof.${proof} COMMAND tandem-prove --proof ${proof})
endforeach()
add_test(NAME verification.proof.models-match-code COMMAND tandem-prove --cross-check 2000)
