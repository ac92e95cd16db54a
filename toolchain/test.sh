#!/usr/bin/env bash
# The test command: set-up; coverage build; lint (clang-format on every tracked C++ file,
# clang-tidy on the core: toolchain/lint.sh);
# the firmware images (heap-free link, stack budget, FPU mode, no fused multiply-add,
# self-check under QEMU equal to the host); all tests, the host's and those that run the
# image under QEMU (the core's unit tests on the target, the link, the replay of a recorded
# run) in the coverage build, but for the passivity campaigns and the simulation scenarios
# (CTest label `release`), which run in a release build of their programs; the unit tests
# again under ASan and UBSan (build/host-sanitize); the coverage report and its gate; the
# instructions per tick on the emulated M7 over a 10 s recorded run; the libFuzzer targets
# for 20 s each.
# Fails if a C++ file is not formatted as .clang-format says or clang-tidy finds something
# in the core, if firmware/core line
# coverage is below 95 % or branch coverage below 85 %, if the image links a heap, exceeds
# its stack budget, computes in another FPU mode or with fused multiply-adds, or disagrees
# with the host, if fuzzing finds a failing input, or if a sanitizer reports.
# Usage: toolchain/test.sh    (report: build/host-coverage/coverage/index.html)
set -euo pipefail
cd "$(dirname "$0")/.."

stage() { echo "== test.sh at $((SECONDS / 60)) min $((SECONDS % 60)) s: $*"; }

toolchain/setup.sh
jobs=$(nproc)
stage "coverage build (the programs of the tests CTest runs there)"
cmake --preset host-coverage > /dev/null
cmake --build --preset host-coverage -j "$jobs" --target tandem_unit_tests tandem_tick_allocations \
  tandem_host_self_check tandem_firmware_tests tandem-record tandem-replay tandem_lasa_tests tandem-lasa \
  tandem-prove tandem-codegen

stage "lint: clang-format on every tracked C++ file, clang-tidy on the core (toolchain/lint.sh)"
toolchain/lint.sh build/host-coverage

stage "release build of the passivity campaigns and the scenarios (label release; its tandem-sim teaches the firmware build)"
cmake --preset host-release > /dev/null
cmake --build --preset host-release -j "$jobs" --target tandem-verify tandem-fp-trap-probe tandem-sim tandem-codegen \
  tandem_sim_tests

stage "firmware images (the QEMU tests in CTest run them)"
TANDEM_SIM=$PWD/build/host-release/sim/tandem-sim toolchain/firmware.sh build/host-coverage

stage "CTest in the coverage build"
find build/host-coverage -name '*.gcda' -delete
ctest --preset host-coverage -j "$jobs" --label-exclude release

stage "the passivity campaigns and the scenarios, optimized (label release)"
ctest --preset host-release -j "$jobs" --label-regex release

# Any sanitizer report fails the test that made it (and two planted defects must be reported).
stage "the unit tests under AddressSanitizer and UndefinedBehaviorSanitizer"
cmake --preset host-sanitize > /dev/null
# (all unit test programs but the robot dynamics' against KDL and Simbody: CMakePresets.json)
cmake --build --preset host-sanitize -j "$jobs" --target tandem_core_tests tandem_codegen_tests \
  tandem_protocol_tests tandem_link_tests tandem_sanitizer_probe
ctest --preset host-sanitize -j "$jobs"

stage "coverage report"

out=build/host-coverage/coverage
mkdir -p "$out"
# The core's sources only (filter), from the test programs' and the core's objects: a tool
# built but not run here would add never-executed copies of the core's template
# instantiations.
gcovr --root . --filter 'firmware/core/' \
  --exclude-unreachable-branches --exclude-throw-branches \
  --html-details "$out/index.html" --json-summary "$out/summary.json" \
  --fail-under-line 95 --fail-under-branch 85 --print-summary \
  build/host-coverage/tests build/host-coverage/firmware/core
echo "coverage report: $out/index.html"

stage "instructions per tick on the emulated Cortex-M7 (figures in build/firmware/figures)"
TANDEM_SIM=$PWD/build/host-release/sim/tandem-sim toolchain/firmware.sh build/host-coverage --cost

stage "the parsers and the link under libFuzzer, briefly"
toolchain/fuzz.sh 20
stage "done"
