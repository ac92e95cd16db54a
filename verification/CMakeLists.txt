# The passivity suite. Its programs are built optimized, without coverage instrumentation,
# in every configuration: the CI campaign is hundreds of plant runs.
set_property(DIRECTORY PROPERTY COMPILE_OPTIONS -Wall -Wextra -Wpedantic -Werror -ffp-contract=${TANDEM_FP_CONTRACT} -O2)

add_subdirectory(proofs)

find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
add_library(tandem_verification STATIC environment.cpp run_config.cpp passivity_run.cpp simbody_run.cpp
                                       plants/cvode_plant.cpp)
target_include_directories(tandem_verification PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tandem_verification PUBLIC tandem_codegen SUNDIALS::cvode tandem_sim)

add_executable(tandem-verify tandem_verify.cpp)
target_link_libraries(tandem-verify PRIVATE tandem_verification nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(tandem-verify PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The campaign in CTest: 500 randomized CVODE runs (two shards in parallel) must pass every
# check (storage per interval and cumulatively, tank bounds); 20 Simbody FR3 runs must keep
# the tank's bounds (their storage figures are reported: see README.md); the negative
# controls must fail.
set(campaign ${CMAKE_CURRENT_BINARY_DIR}/campaign)
foreach(shard 0 1)
  add_test(NAME verification.cvode.shard${shard}
           COMMAND tandem-verify --plant cvode --runs 500 --seed 1 --shard ${shard}/2 --check all
                   --out ${campaign}/cvode_${shard}.jsonl)
endforeach()
# Tanks that start nearly empty: every check must pass and at least 15 % of the runs must
# reach zeta = 0 (the standard sweep drains the tank in about 3 % of its runs).
add_test(NAME verification.cvode.depleting
         COMMAND tandem-verify --plant cvode --runs 100 --seed 11 --sweep depleting --check all --min-depleted 0.15
                 --out ${campaign}/cvode_depleting.jsonl)
add_test(NAME verification.simbody COMMAND tandem-verify --plant simbody --runs 20 --seed 1 --check all
                                           --out ${campaign}/simbody.jsonl)
add_test(NAME verification.simbody.no-torque-limits
         COMMAND tandem-verify --plant simbody --runs 20 --seed 1 --check all --no-torque-limits
                 --out ${campaign}/simbody_no_torque_limits.jsonl)
foreach(rule disabled sampled-continuous)
  add_test(NAME verification.negative-control.${rule}
           COMMAND tandem-verify --plant cvode --runs 150 --seed 3 --tank ${rule} --check all --expect violations
                   --out ${campaign}/negative_${rule}.jsonl)
endforeach()
add_test(NAME verification.report
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/report.py --tandem-verify $<TARGET_FILE:tandem-verify>
                 ${campaign}/report ${campaign}/cvode_0.jsonl
                 ${campaign}/cvode_1.jsonl ${campaign}/simbody.jsonl ${campaign}/simbody_no_torque_limits.jsonl
                 ${campaign}/negative_disabled.jsonl
                 ${campaign}/negative_sampled-continuous.jsonl)
set_tests_properties(verification.report PROPERTIES DEPENDS
  "verification.cvode.shard0;verification.cvode.shard1;verification.simbody;verification.simbody.no-torque-limits;verification.negative-control.disabled;verification.negative-control.sampled-continuous")
add_test(NAME verification.shards-merge
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_shards.sh $<TARGET_FILE:tandem-verify> ${campaign}/shards)
