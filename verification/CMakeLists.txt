# The passivity suite. Its programs are built optimized, without coverage instrumentation,
# in every configuration: the CI campaign is hundreds of plant runs.
set_property(DIRECTORY PROPERTY COMPILE_OPTIONS -Wall -Wextra -Wpedantic -Werror -ffp-contract=${TANDEM_FP_CONTRACT} -O2)

add_subdirectory(proofs)
