#!/usr/bin/env bash
# Builds the firmware image (Cortex-M7, QEMU mps2-an500), checks that a program that
# allocates cannot link, runs the image's self-check under QEMU and compares its output
# with the same self-check built for the host.
# Usage: toolchain/firmware.sh <host build dir>   (it provides tandem-codegen and the host check)
set -euo pipefail
cd "$(dirname "$0")/.."
host=${1:-build/host-release}
cmake --preset firmware -DTANDEM_CODEGEN_EXECUTABLE="$PWD/$host/codegen/tandem-codegen" > /dev/null
cmake --build --preset firmware -j "$(nproc)"
image=build/firmware/firmware/tandem-self-check.elf
echo "== image (bytes):"
arm-none-eabi-size "$image"

echo "== a program that allocates must not link:"
if cmake --build --preset firmware --target tandem-firmware-heap-probe > build/firmware/heap_probe.log 2>&1; then
  echo "firmware: the heap probe linked; the heap-free link rule does not hold" >&2
  exit 1
fi
grep -m1 -E "__wrap_malloc|must not use a heap" build/firmware/heap_probe.log

echo "== self-check under QEMU:"
target_out=$(timeout 300 qemu-system-arm -M mps2-an500 -nographic -monitor none -serial none \
  -chardev stdio,id=semi -semihosting-config enable=on,target=native,chardev=semi -kernel "$image" | tr -d '\r')
echo "$target_out"
cmake --build "$host" --target tandem_host_self_check > /dev/null
host_out=$("$host/tests/tandem_host_self_check")
if [ "$target_out" != "$host_out" ]; then
  echo "firmware: target and host differ; host printed:" >&2
  echo "$host_out" >&2
  exit 1
fi
echo "firmware: the image under QEMU and the host agree"
