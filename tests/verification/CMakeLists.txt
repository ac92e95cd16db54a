# The passivity suite's CVODE plant against closed forms and its other method (CTest label
# `release`, with the campaigns that use it).
add_executable(tandem_verification_tests main.cpp test_cvode_plant.cpp)
target_link_libraries(tandem_verification_tests PRIVATE tandem_verification tandem_test_support)
tandem_cpputest_program(tandem_verification_tests)
add_test(NAME verification.CvodePlant COMMAND tandem_verification_tests -v -g CvodePlant)
set_tests_properties(verification.CvodePlant PROPERTIES LABELS release)
