#!/usr/bin/env bash
# Builds the firmware images (Cortex-M7, QEMU mps2-an500) with the host build's
# tandem-codegen: tandem-firmware on the button task's sample demonstration, and
# tandem-firmware-taught on the demonstration the build teaches in simulation (a host
# tandem-sim runs sim/scenarios/kinesthetic_button.yaml; TANDEM_SIM names it, default the
# host build's); checks that a program that allocates cannot link; prints the image's
# sizes and its static worst-case stack (the build fails above the budgets); checks that
# the board refuses an FPU mode other than round-to-nearest without flush-to-zero and that
# no image computes with fused multiply-adds (toolchain/scan_fused_multiply_add.py); runs
# the self-check under QEMU against the same check built for the host.
# With --cost: also replays a recorded 10-second button_press run to the image under
# `-icount` and writes the executed instructions per tick (median, maximum; CSV, JSON, PNG)
# and the parts of a tick (tandem-cost.elf) to build/firmware/figures/; and, without -icount,
# the link's exchanges per second and round trips (a histogram).
# Usage: toolchain/firmware.sh <host build dir> [--cost]
set -euo pipefail
cd "$(dirname "$0")/.."
host=${1:-build/host-release}
cost=${2:-}
# The taught image's demonstration is recorded by a tandem-sim: TANDEM_SIM, or the host build's.
sim=${TANDEM_SIM:-}
if [ -z "$sim" ]; then
  cmake --build "$host" --target tandem-sim > /dev/null
  sim=$PWD/$host/sim/tandem-sim
fi
cmake --preset firmware -DTANDEM_CODEGEN_EXECUTABLE="$PWD/$host/codegen/tandem-codegen" \
  -DTANDEM_SIM_EXECUTABLE="$sim" > /dev/null
cmake --build --preset firmware -j "$(nproc)"
image=build/firmware/firmware/tandem-firmware.elf
echo "== images (bytes): task button_press on the sample demonstration, on the taught one, and the release image:"
arm-none-eabi-size "$image" build/firmware/firmware/tandem-firmware-taught.elf build/firmware/firmware/tandem-firmware-release.elf
echo "== static worst-case stack (build/firmware/firmware/stack_usage.txt):"
cat build/firmware/firmware/stack_usage.txt

echo "== a program that allocates must not link:"
if cmake --build --preset firmware --target tandem-firmware-heap-probe > build/firmware/heap_probe.log 2>&1; then
  echo "firmware: the heap probe linked; the heap-free link rule does not hold" >&2
  exit 1
fi
grep -m1 -E "__wrap_malloc|must not use a heap" build/firmware/heap_probe.log

echo "== a release image cannot take the test key (the build refuses it):"
if cmake --build --preset firmware --target tandem-release-key-probe > build/firmware/release_key_probe.log 2>&1; then
  echo "firmware: a release build compiled the test key in" >&2
  exit 1
fi
grep -m1 -o "the test key is for development builds[^\"]*" build/firmware/release_key_probe.log

echo "== the FPU's mode, checked at reset: a probe left in each other mode must stop (exit 4):"
run_probe() {
  timeout 60 qemu-system-arm -M mps2-an500 -display none -monitor none -serial none \
    -chardev stdio,id=semi -semihosting-config enable=on,target=native,chardev=semi \
    -kernel build/firmware/firmware/tandem-fpu-mode-probe.elf -append "$1" > build/firmware/fpu_mode_probe.log 2>&1
}
run_probe "" || { cat build/firmware/fpu_mode_probe.log >&2; echo "firmware: the probe failed in the default mode" >&2; exit 1; }
for mode in flush_to_zero=1 rounding=1 rounding=2 rounding=3; do
  status=0
  run_probe "$mode" || status=$?
  if [ "$status" != 4 ]; then
    cat build/firmware/fpu_mode_probe.log >&2
    echo "firmware: the FPU-mode check let '$mode' through (exit $status, expected 4)" >&2
    exit 1
  fi
  echo "$mode: stopped ($(grep -m1 FPSCR build/firmware/fpu_mode_probe.log | tr -d '\r'))"
done

echo "== no fused multiply-add (the core is built without contraction; a core source built with it must be seen):"
arm-none-eabi-g++ -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb -fno-exceptions -fno-rtti -O3 \
  -std=c++17 -ffp-contract=fast -I firmware/core -I /usr/include/eigen3 -c firmware/core/src/spatial_spring.cpp \
  -o build/firmware/spatial_spring_contracted.o
python3 toolchain/scan_fused_multiply_add.py \
  --whole "$image" --whole build/firmware/firmware/tandem-firmware-taught.elf \
  --whole build/firmware/firmware/tandem-cost.elf \
  --core build/firmware/firmware/tandem-self-check.elf --core build/firmware/tests/target/tandem-target-tests.elf \
  --expect-fused build/firmware/spatial_spring_contracted.o

echo "== self-check under QEMU:"
target_out=$(timeout 300 qemu-system-arm -M mps2-an500 -display none -monitor none -serial none \
  -chardev stdio,id=semi -semihosting-config enable=on,target=native,chardev=semi \
  -kernel build/firmware/firmware/tandem-self-check.elf | tr -d '\r')
echo "$target_out"
cmake --build "$host" --target tandem_host_self_check > /dev/null
host_out=$("$host/tests/tandem_host_self_check")
if [ "$target_out" != "$host_out" ]; then
  echo "firmware: target and host differ; host printed:" >&2
  echo "$host_out" >&2
  exit 1
fi
echo "firmware: the self-check under QEMU and on the host agree"

if [ "$cost" = "--cost" ]; then
  out=build/firmware/figures
  mkdir -p "$out"
  cmake --build "$host" --target tandem-record tandem-replay > /dev/null
  "$host/sim/tandem-record" --seconds 10 --out "$out/button_press_10s.tlog"
  echo "== instructions per tick on the emulated M7 (10 s of button_press, -icount shift=7):"
  "$host/firmware/host/tandem-replay" --image "$image" --recording "$out/button_press_10s.tlog" --count \
    --csv "$out/tick_cost.csv" --summary "$out/tick_cost.json"
  gnuplot -e "dir='$out'" firmware/host/plot_tick_cost.gp
  echo "== the link's costs on the M7 (instructions under -icount; budgets checked):"
  python3 tests/firmware/check_link_cost.py build/firmware/firmware/tandem-link-cost.elf --out "$out/link_cost.txt"
  echo "== exchanges per second and round trips on the emulated Ethernet (no -icount; a benchmark, not a test):"
  "$host/firmware/host/tandem-replay" --image "$image" --recording "$out/button_press_10s.tlog" \
    --csv "$out/link_round_trip.csv" --summary "$out/link_round_trip.json"
  gnuplot -e "dir='$out'" firmware/host/plot_link_round_trip.gp
  echo "== the parts of a tick (worst of 200 ticks far from the path, instructions):"
  timeout 300 qemu-system-arm -M mps2-an500 -display none -monitor none -serial none \
    -chardev stdio,id=semi -semihosting-config enable=on,target=native,chardev=semi \
    -icount shift=7,align=off,sleep=on -kernel build/firmware/firmware/tandem-cost.elf | tr -d '\r' | tee "$out/tick_parts.txt"
  echo "figures: $out/tick_cost.{png,csv,json}, $out/link_round_trip.{png,csv,json}, $out/tick_parts.txt"
fi
