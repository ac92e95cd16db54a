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
# One target: its own corpus folder and artifacts; its summary lines in $work/<name>.log.
fuzz_one() {
  local name=$1 seeds=$2
  mkdir -p "$work/$name" "$work/$name.artifacts"
  local seed_dir=tests/fuzz/corpus/$seeds
  [ "$seeds" = session ] && seed_dir=$work/session_seed
  build/fuzz/tests/fuzz/$name -max_total_time="$seconds" -print_final_stats=1 \
    -artifact_prefix="$work/$name.artifacts/" -max_len=4096 "$work/$name" "$seed_dir" 2>&1 |
    grep -E "^(#[0-9]+.*DONE|stat::number_of_executed_units|==ERROR|SUMMARY)" > "$work/$name.log" || true
}
# As many targets at a time as the machine has cores (each is one process).
targets=(fuzz_task_file:task fuzz_demonstration_csv:csv fuzz_link:link fuzz_session:session fuzz_net:net fuzz_tick:tick)
jobs=$(nproc)
failed=0
for ((i = 0; i < ${#targets[@]}; i += jobs)); do
  batch=("${targets[@]:i:jobs}")
  for target in "${batch[@]}"; do
    IFS=: read -r name seeds <<< "$target"
    echo "== $name for ${seconds}s"
    fuzz_one "$name" "$seeds" &
  done
  wait
  for target in "${batch[@]}"; do
    name=${target%%:*}
    sed "s/^/$name: /" "$work/$name.log"
    # Any artifact (crash-, leak-, timeout-, oom-...) is a failing input.
    if [ -n "$(ls -A "$work/$name.artifacts")" ]; then
      echo "fuzz: $name found a failing input:" >&2
      mkdir -p build/fuzz/failing && cp "$work/$name.artifacts"/* build/fuzz/failing/
      ls build/fuzz/failing >&2
      failed=1
    fi
  done
done
[ "$failed" -eq 0 ] || exit 1
echo "fuzz: no failures"
