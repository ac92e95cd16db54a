#!/usr/bin/env bash
# The main job: set-up, Release build, the closed loop of the core against the gantry
# plant on the two sample demonstrations, and their figures.
# Usage: toolchain/main-job.sh    (results: build/demo/{reach,loop}/*.csv, *.png, summary.json)
set -euo pipefail
cd "$(dirname "$0")/.."

toolchain/setup.sh
cmake --preset host-release > /dev/null
cmake --build --preset host-release -j "$(nproc)"

for run in "reach:model/tasks/sample_reach/demonstration.csv:10:" \
           "loop:model/tasks/sample_loop/demonstration.csv:20:--closed"; do
  IFS=: read -r name demo duration flag <<< "$run"
  out=build/demo/$name
  mkdir -p "$out"
  echo "== $name: $demo"
  # shellcheck disable=SC2086  # $flag is empty or one flag
  build/host-release/sim/tandem-demo --demo "$demo" --out "$out" --duration "$duration" $flag
  gnuplot -e "dir='$out'" toolchain/plot_closed_loop_demo.gp
  echo "figures: $out/field.png $out/timeseries.png"
done
