# z3 ships no CMake package on Debian 12.
find_library(Z3_LIBRARY z3 REQUIRED)
find_path(Z3_INCLUDE_DIR z3++.h REQUIRED)
find_package(CLI11 CONFIG REQUIRED)

add_executable(tandem-prove prove.cpp)
target_include_directories(tandem-prove SYSTEM PRIVATE ${Z3_INCLUDE_DIR})
target_link_libraries(tandem-prove PRIVATE tandem_core ${Z3_LIBRARY} CLI11::CLI11)

foreach(proof tank-bounds tank-tick-bounds held-work-books held-work-admission-real latch-holds tank-inflow-sign
              authority-bounds authority-filter-real tank-bounds-continuous-rule held-admission-sampled-rule)
  add_test(NAME verification.proof.${proof} COMMAND tandem-prove --proof ${proof})
endforeach()
add_test(NAME verification.proof.models-match-code COMMAND tandem-prove --cross-check 2000)
# Mutation tests: a kernel with a planted defect (tank_step.hpp, held_work.hpp) must be refuted.
add_test(NAME verification.proof.mutation.zeta-decided-apart COMMAND tandem-prove --proof tank-bounds --mutation 1)
add_test(NAME verification.proof.mutation.no-cap COMMAND tandem-prove --proof tank-bounds --mutation 2)
add_test(NAME verification.proof.mutation.admitted-apart COMMAND tandem-prove --proof held-work-books --mutation 3)

# Every obligation again by a second solver, cvc5, on z3's SMT-LIB 2 export of it.
find_program(CVC5_EXECUTABLE cvc5 REQUIRED)
foreach(proof tank-bounds tank-tick-bounds held-work-books held-work-admission-real latch-holds tank-inflow-sign
              authority-bounds authority-filter-real)
  add_test(NAME verification.proof.cvc5.${proof}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/second_solver.sh $<TARGET_FILE:tandem-prove> ${CVC5_EXECUTABLE}
                   ${proof} ${CMAKE_CURRENT_BINARY_DIR}/smt2/${proof})
endforeach()
foreach(proof tank-bounds-continuous-rule held-admission-sampled-rule)
  add_test(NAME verification.proof.cvc5.${proof}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/second_solver.sh $<TARGET_FILE:tandem-prove> ${CVC5_EXECUTABLE}
                   ${proof} ${CMAKE_CURRENT_BINARY_DIR}/smt2/${proof} counterexample)
endforeach()

# The tank step's rounding bound (verification/tandem/verification/rounding_bounds.hpp) by Gappa, and not half of it.
find_program(GAPPA_EXECUTABLE gappa REQUIRED)
set(rounding ${CMAKE_CURRENT_SOURCE_DIR}/tank_step_rounding.sh ${GAPPA_EXECUTABLE}
    ${CMAKE_CURRENT_SOURCE_DIR}/tank_step_rounding.g ${PROJECT_SOURCE_DIR}/verification/tandem/verification/rounding_bounds.hpp)
add_test(NAME verification.proof.tank-step-rounding COMMAND sh ${rounding})
add_test(NAME verification.proof.tank-step-rounding-not-halved COMMAND sh ${rounding} halve)

# The longest first (COST: about their seconds here; tests/CMakeLists.txt).
set_tests_properties(verification.proof.mutation.zeta-decided-apart PROPERTIES COST 50)
set_tests_properties(verification.proof.tank-bounds verification.proof.mutation.no-cap
                     verification.proof.tank-tick-bounds PROPERTIES COST 25)
set_tests_properties(verification.proof.latch-holds verification.proof.cvc5.tank-tick-bounds PROPERTIES COST 10)
