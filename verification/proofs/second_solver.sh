#!/bin/sh
# Usage: second_solver.sh <tandem-prove> <cvc5> <proof> <scratch folder> [counterexample]
# The proof's obligations as SMT-LIB 2 (tandem-prove --smt2), each decided by cvc5: every
# one unsat (no counterexample: proved), or with `counterexample` (a negative control) at
# least one sat. Exits 0 if so, else 1, printing each obligation's answer.
set -u
prove=$1 cvc5=$2 proof=$3 dir=$4 expect=${5:-proved}
rm -rf "$dir" && mkdir -p "$dir" || exit 1
"$prove" --proof "$proof" --smt2 "$dir" > /dev/null || exit 1
sat=0 unsat=0 other=0
for f in "$dir"/*.smt2; do
  answer=$("$cvc5" --lang smt2 "$f" 2>&1 | head -1)
  echo "$(basename "$f"): $answer"
  case $answer in
    unsat) unsat=$((unsat + 1)) ;;
    sat) sat=$((sat + 1)) ;;
    *) other=$((other + 1)) ;;
  esac
done
[ "$other" -eq 0 ] || { echo "cvc5 did not decide $other obligation(s)" >&2; exit 1; }
if [ "$expect" = counterexample ]; then [ "$sat" -gt 0 ]; else [ "$sat" -eq 0 ] && [ "$unsat" -gt 0 ]; fi
