#!/bin/sh
# Usage: tank_step_rounding.sh <gappa> <tank_step_rounding.g> <rounding_bounds.hpp> [halve]
# Runs Gappa on the tank step's proof with the bound kTankStepRounding of the header (with
# `halve`: half of it, which Gappa must fail to prove: the bound is not loose by 2).
# Exits 0 if Gappa proves the bound (with `halve`: if it fails to), else 1.
set -u
gappa=$1 proof=$2 header=$3 mode=${4:-}
bound=$(sed -n 's/^constexpr double kTankStepRounding = \(0x1p-[0-9]*\);$/\1/p' "$header")
[ -n "$bound" ] || { echo "no kTankStepRounding = 0x1p-N in $header" >&2; exit 1; }
if [ "$mode" = halve ]; then
  exponent=${bound#0x1p-}
  bound=0x1p-$((exponent + 1))
fi
out=$(sed "s/BOUND/$bound/g" "$proof" | "$gappa" 2>&1)
status=$?
echo "gappa, |error| <= $bound: exit $status${out:+: $out}"
if [ "$mode" = halve ]; then [ "$status" -ne 0 ]; else [ "$status" -eq 0 ]; fi
