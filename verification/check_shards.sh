#!/usr/bin/env bash
# Shards merge: a campaign split 0/2 + 1/2 gives the same runs as the whole (wall time aside).
# Usage: verification/check_shards.sh TANDEM_VERIFY OUT_DIR
set -euo pipefail
verify=$1 out=$2
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
"$verify" --plant cvode --runs 8 --seed 7 --shard 0/2 --check tank --out "$out/shard0.jsonl" 2>/dev/null
"$verify" --plant cvode --runs 8 --seed 7 --shard 1/2 --check tank --out "$out/shard1.jsonl" 2>/dev/null
"$verify" --plant cvode --runs 8 --seed 7 --check tank --out "$out/whole.jsonl" 2>/dev/null
python3 - "$out" <<'PY'
import json, sys
out = sys.argv[1]
def runs(*names):
    rs = {}
    for n in names:
        for line in open(f"{out}/{n}"):
            r = json.loads(line); r.pop("wall_seconds"); rs[r["run"]] = r
    return rs
merged, whole = runs("shard0.jsonl", "shard1.jsonl"), runs("whole.jsonl")
assert sorted(merged) == list(range(8)), f"shards hold runs {sorted(merged)}"
assert merged == whole, "the shards' runs differ from the whole campaign's"
print("8 runs: the two shards' records equal the whole campaign's")
PY
python3 "$here/report.py" "$out/report" "$out/shard0.jsonl" "$out/shard1.jsonl" > /dev/null
test -s "$out/report/report.md"
