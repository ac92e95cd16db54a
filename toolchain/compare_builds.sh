#!/usr/bin/env bash
# Behaviour unchanged? Runs the same scenarios, passivity campaigns and gantry demonstrations
# with two host-release builds (e.g. a worktree of the commit before a refactoring and this
# one) and compares their outputs: CSVs byte for byte, summary.json and the campaigns' JSON
# lines without their wall-time fields. Prints "same" or "DIFF" per file; exits 1 on a DIFF.
# Usage: toolchain/compare_builds.sh BASE_BUILD NEW_BUILD OUT_DIR
#   e.g. git worktree add /tmp/base HEAD~1 && (cd /tmp/base && cmake --preset host-release &&
#        cmake --build build/host-release -j2 --target tandem-sim tandem-verify tandem-demo)
#        toolchain/compare_builds.sh /tmp/base/build/host-release build/host-release /tmp/compare
set -uo pipefail
[ $# -eq 3 ] || { echo "usage: $0 BASE_BUILD NEW_BUILD OUT_DIR" >&2; exit 2; }
src=$(cd "$(dirname "$0")/.." && pwd)
base=$(cd "$1" && pwd); new=$(cd "$2" && pwd); out=$3
rm -rf "$out"; mkdir -p "$out/base" "$out/new"
run() {  # which build
  local b=$1 o=$2
  for sc in obstacle_avoidance button_press leaf_polishing kinesthetic_button; do
    echo "== $o: $sc"
    "$b/sim/tandem-sim" --scenario "$src/sim/scenarios/$sc.yaml" --out "$o/$sc" --no-figures > "$o/$sc.log" 2>&1 ||
      echo "$sc failed (see $o/$sc.log)"
  done
  echo "== $o: campaigns"
  "$b/verification/tandem-verify" --plant cvode --runs 60 --seed 1 --check all --out "$o/cvode.jsonl" > /dev/null 2>&1
  "$b/verification/tandem-verify" --plant cvode --runs 30 --seed 11 --sweep depleting --check all \
    --out "$o/cvode_depleting.jsonl" > /dev/null 2>&1
  "$b/verification/tandem-verify" --plant cvode --runs 30 --seed 1 --port error --check all \
    --out "$o/cvode_error.jsonl" > /dev/null 2>&1
  "$b/verification/tandem-verify" --plant simbody --runs 4 --seed 1 --check all --out "$o/simbody.jsonl" > /dev/null 2>&1
  for rule in disabled sampled-continuous; do
    "$b/verification/tandem-verify" --plant cvode --runs 30 --seed 3 --sweep depleting --tank $rule --check all \
      --expect violations --out "$o/negative_$rule.jsonl" > /dev/null 2>&1
  done
  echo "== $o: gantry demonstrations"
  mkdir -p "$o/demo/reach" "$o/demo/loop"  # (an older tandem-demo does not create --out)
  "$b/sim/tandem-demo" --demo "$src/model/tasks/sample_reach/demonstration.csv" --out "$o/demo/reach" \
    --duration 10 > /dev/null 2>&1
  "$b/sim/tandem-demo" --demo "$src/model/tasks/sample_loop/demonstration.csv" --closed --out "$o/demo/loop" \
    --duration 10 > /dev/null 2>&1
}
run "$base" "$out/base" & run "$new" "$out/new" & wait
strip() {  # a file without its wall-time fields
  /usr/bin/python3 - "$1" <<'PY'
import json, sys
path = sys.argv[1]
def clean(d):
    if isinstance(d, dict):
        return {k: clean(v) for k, v in d.items()
                if not any(w in k for w in ("wall", "real_time_factor", "runs_per_s", "recorded_demonstration", "taught_demonstration"))}
    return d
if path.endswith(".jsonl"):
    for line in open(path):
        print(json.dumps(clean(json.loads(line)), sort_keys=True))
else:
    print(json.dumps(clean(json.load(open(path))), sort_keys=True))
PY
}
status=0
for f in $(cd "$out/new" && find . -type f \( -name "*.csv" -o -name "*.jsonl" -o -name "*.json" \) | sort); do
  if [ ! -f "$out/base/$f" ]; then echo "DIFF $f (not in the base's output)"; status=1; continue; fi
  case $f in
    *.csv) cmp -s "$out/base/$f" "$out/new/$f" ;;
    *) [ "$(strip "$out/base/$f" | md5sum)" = "$(strip "$out/new/$f" | md5sum)" ] ;;
  esac && echo "same $f" || { echo "DIFF $f"; status=1; }
done
exit $status
