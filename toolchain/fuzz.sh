#!/usr/bin/env bash
# Builds the libFuzzer targets of the parsers, the link (both framings), the network stack and the tick (clang,
# ASan, UBSan; the tick's, the link's and the tables' under floating-point traps) and runs each
# for a while on the corpus in tests/fuzz/corpus. Fails if any input crashes, traps or trips a
# sanitizer.
# Usage: toolchain/fuzz.sh [seconds per target, default 30]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz -j "$(nproc)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The authenticated link's seed is made by its target (a session under the test key).
mkdir -p "$work/session_seed"
TANDEM_FUZZ_SEED="$work/session_seed/genuine" build/fuzz/tests/fuzz/fuzz_session
for target in fuzz_task_file:task fuzz_demonstration_csv:csv fuzz_link:link fuzz_session:session fuzz_net:net fuzz_tick:tick; do
  IFS=: read -r name seeds <<< "$target"
  mkdir -p "$work/$name"
  echo "== $name for ${seconds}s"
  build/fuzz/tests/fuzz/$name -max_total_time="$seconds" -print_final_stats=1 -artifact_prefix="$work/" \
    -max_len=4096 "$work/$name" "$(if [ "$seeds" = session ]; then echo "$work/session_seed"; else echo "tests/fuzz/corpus/$seeds"; fi)" 2>&1 | grep -E "^(#[0-9]+.*DONE|stat::number_of_executed_units|==ERROR|SUMMARY)" || true
  if ls "$work"/crash-* "$work"/leak-* "$work"/timeout-* > /dev/null 2>&1; then
    echo "fuzz: $name found a failing input:" >&2
    ls "$work"/crash-* "$work"/leak-* "$work"/timeout-* 2>/dev/null >&2
    exit 1
  fi
done
echo "fuzz: no failures"
