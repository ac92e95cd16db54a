# The passivity suite. Its programs are built optimized, without coverage instrumentation,
# in every configuration: the CI campaign is hundreds of plant runs.
set_property(DIRECTORY PROPERTY COMPILE_OPTIONS -Wall -Wextra -Wpedantic -Werror -ffp-contract=${TANDEM_FP_CONTRACT} -O2)

add_subdirectory(proofs)

find_package(SUNDIALS 6 REQUIRED COMPONENTS cvode)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
add_library(tandem_verification STATIC environment.cpp run_config.cpp draw_coverage.cpp cvode_run.cpp demonstration_library.cpp
                                       simbody_run.cpp cvode_plant.cpp fp_traps.cpp campaign.cpp)
target_include_directories(tandem_verification PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The plants it shares with the simulation (not the simulation itself), the board's set-up.
# SUNDIALS first: Simbody's SimTKmath exports CVODE symbols of its own (an older copy), and
# the dynamic linker takes each symbol from the first library that has it (linked after
# SimTKmath, SUNLinSol_Dense returned NULL).
target_link_libraries(tandem_verification PUBLIC SUNDIALS::cvode tandem_codegen tandem_plants tandem_simbody_arm
                                                 tandem_board_setup tandem_robot_Fr3 nlohmann_json::nlohmann_json)
target_compile_definitions(tandem_verification PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(tandem-verify tandem_verify.cpp)
target_link_libraries(tandem-verify PRIVATE tandem_verification nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(tandem-verify PRIVATE TANDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Its functions in the dynamic symbol table: a floating-point trap's report names the function.
set_target_properties(tandem-verify PROPERTIES ENABLE_EXPORTS ON)
# The traps' own check: each exception reported under TrappedController, none outside it.
add_executable(tandem-fp-trap-probe fp_trap_probe.cpp)
target_link_libraries(tandem-fp-trap-probe PRIVATE tandem_verification)
set_target_properties(tandem-fp-trap-probe PROPERTIES ENABLE_EXPORTS ON)
foreach(fault invalid overflow divide)
  add_test(NAME verification.fp-traps.${fault} COMMAND tandem-fp-trap-probe ${fault} trapped)
  add_test(NAME verification.fp-traps.${fault}.untrapped COMMAND tandem-fp-trap-probe ${fault} untrapped)
  set_tests_properties(verification.fp-traps.${fault}.untrapped PROPERTIES PASS_REGULAR_EXPRESSION "no trap"
                       LABELS release)
endforeach()
set_tests_properties(verification.fp-traps.invalid PROPERTIES
                     PASS_REGULAR_EXPRESSION "floating-point trap in run 7: invalid operation .* at .*tandem-fp-trap-probe\\+0x"
                     LABELS release)
set_tests_properties(verification.fp-traps.overflow PROPERTIES
                     PASS_REGULAR_EXPRESSION "floating-point trap in run 7: overflow at" LABELS release)
set_tests_properties(verification.fp-traps.divide PROPERTIES
                     PASS_REGULAR_EXPRESSION "floating-point trap in run 7: division by zero at" LABELS release)

# The campaign in CTest (the README has the full campaigns and their commands). On the
# physical port (the default): 300 randomized CVODE runs (two shards in parallel), 120 of the
# polishing sweep and 100 of the depleting sweep (most reach zeta = 0), 12 Simbody FR3 runs,
# 6 of its polishing sweep and 6 in the flashed configuration (leaf budget 4) must pass every check (storage per interval and cumulatively,
# tank bounds); a smaller error-port campaign likewise on its own port. The negative controls
# must fail, each in at least the share of its 50 runs given (its detection rate). Every campaign
# but the negative controls runs the tick under floating-point traps (--fp-traps).
set(campaign ${CMAKE_CURRENT_BINARY_DIR}/campaign)
# The draws cover the parameter tables (every key varies or is said fixed, with the reason).
add_test(NAME verification.draws COMMAND tandem-verify --draws 300)
foreach(shard 0 1)
  add_test(NAME verification.cvode.shard${shard}
           COMMAND tandem-verify --plant cvode --runs 300 --seed 1 --shard ${shard}/2 --check all --fp-traps
                   --out ${campaign}/cvode_${shard}.jsonl)
endforeach()
add_test(NAME verification.cvode.polishing
         COMMAND tandem-verify --plant cvode --runs 120 --seed 5 --sweep polishing --check all --fp-traps --min-depleted 0.5
                 --out ${campaign}/cvode_polishing.jsonl)
add_test(NAME verification.cvode.depleting
         COMMAND tandem-verify --plant cvode --runs 100 --seed 11 --sweep depleting --check all --fp-traps --min-depleted 0.5
                 --out ${campaign}/cvode_depleting.jsonl)
add_test(NAME verification.cvode.error-port
         COMMAND tandem-verify --plant cvode --runs 100 --seed 1 --port error --check all --fp-traps
                 --out ${campaign}/cvode_error.jsonl)
add_test(NAME verification.cvode.error-port.depleting
         COMMAND tandem-verify --plant cvode --runs 100 --seed 11 --port error --sweep depleting --check all --fp-traps
                 --min-depleted 0.5 --out ${campaign}/cvode_error_depleting.jsonl)
add_test(NAME verification.simbody COMMAND tandem-verify --plant simbody --runs 12 --seed 1 --check all --fp-traps
                                           --out ${campaign}/simbody.jsonl)
add_test(NAME verification.simbody.polishing
         COMMAND tandem-verify --plant simbody --runs 6 --seed 5 --sweep polishing --check all --fp-traps
                 --out ${campaign}/simbody_polishing.jsonl)
# The flashed configuration: the FR3 set up as the board sets it up (fr3_setup.hpp), with the
# kd search's leaf budget of 4 (the other campaigns search exactly).
add_test(NAME verification.simbody.flashed
         COMMAND tandem-verify --plant simbody --runs 6 --seed 21 --leaf-budget 4 --check all --fp-traps
                 --out ${campaign}/simbody_flashed.jsonl)
add_test(NAME verification.simbody.error-port
         COMMAND tandem-verify --plant simbody --runs 10 --seed 1 --port error --check all --fp-traps
                 --out ${campaign}/simbody_error.jsonl)
# Negative controls. The error port's tank checked on the physical port, and no tank, on the
# polishing sweep; no tank on the error port and the sampled continuous rule on the depleting
# sweep; the sampled-power books on the standard sweep.
add_test(NAME verification.negative-control.error-port-on-physical
         COMMAND tandem-verify --plant cvode --runs 50 --seed 3 --sweep polishing --port error --check-port physical
                 --check all --expect violations --min-violating 0.5
                 --out ${campaign}/negative_error_port_on_physical.jsonl)
add_test(NAME verification.negative-control.disabled
         COMMAND tandem-verify --plant cvode --runs 50 --seed 3 --sweep polishing --tank disabled --check storage
                 --expect violations --min-violating 0.5 --out ${campaign}/negative_disabled.jsonl)
add_test(NAME verification.negative-control.disabled.error-port
         COMMAND tandem-verify --plant cvode --runs 50 --seed 3 --sweep depleting --port error --tank disabled
                 --check storage --expect violations --min-violating 0.5
                 --out ${campaign}/negative_disabled_error_port.jsonl)
add_test(NAME verification.negative-control.sampled-continuous
         COMMAND tandem-verify --plant cvode --runs 50 --seed 3 --sweep depleting --tank sampled-continuous
                 --check all --expect violations --min-violating 0.5
                 --out ${campaign}/negative_sampled-continuous.jsonl)
# The physical port's books by the sampled power (the rule before the held command's work),
# with no allowance for what the held torque does between samples.
add_test(NAME verification.negative-control.sampled-power
         COMMAND tandem-verify --plant cvode --runs 50 --seed 3 --booking sampled-power --check storage
                 --expect violations --min-violating 0.5 --out ${campaign}/negative_sampled-power.jsonl)
set(campaign_tests verification.cvode.shard0 verification.cvode.shard1 verification.cvode.polishing
    verification.cvode.depleting verification.cvode.error-port verification.cvode.error-port.depleting
    verification.simbody verification.simbody.polishing verification.simbody.flashed verification.simbody.error-port
    verification.negative-control.error-port-on-physical verification.negative-control.disabled
    verification.negative-control.disabled.error-port verification.negative-control.sampled-continuous
    verification.negative-control.sampled-power)
set(campaign_files "")
foreach(t IN ITEMS cvode_0 cvode_1 cvode_polishing cvode_depleting cvode_error cvode_error_depleting simbody
        simbody_polishing simbody_flashed simbody_error negative_error_port_on_physical negative_disabled
        negative_disabled_error_port negative_sampled-continuous negative_sampled-power)
  list(APPEND campaign_files ${campaign}/${t}.jsonl)
endforeach()
add_test(NAME verification.report
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/report.py --tandem-verify $<TARGET_FILE:tandem-verify>
                 ${campaign}/report ${campaign_files})
set_tests_properties(verification.report PROPERTIES DEPENDS "${campaign_tests}")
add_test(NAME verification.shards-merge
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_shards.sh $<TARGET_FILE:tandem-verify> ${campaign}/shards)
# A campaign on a one-node Slurm (verification/cluster): 4 array tasks merged equal one
# process, run for run; a shard killed while it runs is named by the merge and recovered by
# resubmitting it alone; a shard of another campaign and a duplicate are refused.
add_test(NAME verification.cluster
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cluster/test_cluster.sh $<TARGET_FILE:tandem-verify> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/cluster)
set_tests_properties(verification.cluster PROPERTIES TIMEOUT 1500)

# The campaigns run in the release build (label `release`; toolchain/test.sh): the core they
# link is optimized there, and they add nothing to the core's coverage, which the unit tests
# measure.
set_tests_properties(${campaign_tests} verification.report verification.shards-merge verification.draws
                     verification.cluster PROPERTIES LABELS release)
# The longest first (COST: about their seconds here; tests/CMakeLists.txt).
set_tests_properties(verification.simbody PROPERTIES COST 70)
set_tests_properties(verification.simbody.error-port PROPERTIES COST 60)
set_tests_properties(verification.cluster PROPERTIES COST 55)
set_tests_properties(verification.simbody.polishing verification.simbody.flashed PROPERTIES COST 45)
set_tests_properties(verification.cvode.shard0 verification.cvode.shard1 verification.cvode.polishing
                     PROPERTIES COST 35)
set_tests_properties(verification.cvode.error-port verification.cvode.error-port.depleting
                     verification.cvode.depleting PROPERTIES COST 20)
