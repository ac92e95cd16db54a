#!/usr/bin/env bash
# The test command: set-up; coverage build; the firmware images (heap-free link, stack
# budget, self-check under QEMU equal to the host); all tests, the host's and those that run
# the image under QEMU (the core's unit tests on the target, the link, the replay of a
# recorded run) in the coverage build, but for the passivity campaigns and the simulation
# scenarios (CTest label `release`), which run in a release build of their programs; the
# unit tests again under ASan and UBSan (build/host-sanitize); the coverage report and its gate; the instructions per tick on the
# emulated M7 over a 10 s recorded run; the libFuzzer targets for 30 s each.
# Fails if firmware/core line coverage is below 95 % or branch coverage below 85 %, if the
# image links a heap, exceeds its stack budget or disagrees with the host, or if fuzzing
# finds a failing input, or if a sanitizer reports.
# Usage: toolchain/test.sh    (report: build/host-coverage/coverage/index.html)
set -euo pipefail
cd "$(dirname "$0")/.."

toolchain/setup.sh
jobs=$(nproc)
cmake --preset host-coverage > /dev/null
cmake --build --preset host-coverage -j "$jobs"

# The firmware images (the QEMU tests in CTest run them).
toolchain/firmware.sh build/host-coverage

find build/host-coverage -name '*.gcda' -delete
ctest --preset host-coverage -j "$jobs" --label-exclude release

# The passivity campaigns and the scenarios, optimized: only their programs are built.
cmake --preset host-release > /dev/null
cmake --build --preset host-release -j "$jobs" --target tandem-verify tandem-sim tandem-codegen
ctest --preset host-release -j "$jobs" --label-regex release

# The unit tests under AddressSanitizer and UndefinedBehaviorSanitizer: any report fails the
# test that made it (and two planted defects must be reported).
cmake --preset host-sanitize > /dev/null
cmake --build --preset host-sanitize -j "$jobs" --target tandem_unit_tests tandem_sanitizer_probe
ctest --preset host-sanitize -j "$jobs"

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

# Instructions per tick on the emulated Cortex-M7 (figures in build/firmware/figures).
toolchain/firmware.sh build/host-coverage --cost

# The parsers and the link under libFuzzer, briefly.
toolchain/fuzz.sh 30
