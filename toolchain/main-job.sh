#!/usr/bin/env bash
# The main job: set-up, Release build, the firmware images (the build teaches the button
# task in simulation, sim/scenarios/kinesthetic_button.yaml, and links the taught task into
# tandem-firmware-taught), generation of the taught button task, and the paper's
# button-press experiment (Figs. 6-7) on the Simbody Franka Research 3 with the taught image
# in the loop under QEMU; then its figures and summary. Also the core's
# closed loop against the gantry plant on the sample demonstrations (build/demo).
# Usage: toolchain/main-job.sh [seconds]   (default: the scenario's 60 s; the image in the
#        loop over QEMU's emulated Ethernet runs it in about 30 s, real-time factor about 2)
# Results: build/sim/button_press_firmware/{trajectory.csv,summary.json,path.png,timeseries.png}
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-}

toolchain/setup.sh
cmake --preset host-release > /dev/null
cmake --build --preset host-release -j "$(nproc)"

echo "== the firmware images (the build records the taught demonstration)"
toolchain/firmware.sh build/host-release
taught=build/firmware/firmware/taught/recorded_demonstration.csv

echo "== generate the taught button task (tables and kd-tree as C++; the build does the same for the image)"
mkdir -p build/generated/button_press
build/host-release/codegen/tandem-codegen --task model/tasks/button_press/task.yaml --demonstration "$taught" \
  --name button_press --out build/generated/button_press

out=build/sim/button_press_firmware
echo "== button press with take-overs, taught image in the loop under QEMU (UDP over its Ethernet) -> $out"
args=(--scenario sim/scenarios/button_press.yaml --controller firmware --demonstration "$taught"
      --image build/firmware/firmware/tandem-firmware-taught.elf --out "$out")
if [ -n "$seconds" ]; then args+=(--seconds "$seconds"); fi
build/host-release/sim/tandem-sim "${args[@]}"

for run in "reach:model/tasks/sample_reach/demonstration.csv:10:" \
           "loop:model/tasks/sample_loop/demonstration.csv:20:--closed"; do
  IFS=: read -r name demo duration flag <<< "$run"
  demo_out=build/demo/$name
  mkdir -p "$demo_out"
  echo "== gantry demonstration $name: $demo"
  # shellcheck disable=SC2086  # $flag is empty or one flag
  build/host-release/sim/tandem-demo --demo "$demo" --out "$demo_out" --duration "$duration" $flag
  gnuplot -e "dir='$demo_out'" sim/plot_closed_loop_demo.gp
done
echo "main job: $out/summary.json, $out/path.png, $out/timeseries.png"
