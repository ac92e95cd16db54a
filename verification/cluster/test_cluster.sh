#!/usr/bin/env bash
# The cluster test (CTest verification.cluster): a one-node Slurm on this machine
# (one_node_slurm.sh), a small CVODE campaign submitted as 4 array tasks and merged by the
# dependent job (submit.py); the merged records must equal a single-process run of the same
# campaign, run for run. Then a second campaign with one shard killed on purpose while it
# runs (scancel, as a preemption would): the merge must name its runs as missing and fail;
# `submit.py --resume` resubmits that shard alone, and the merge then completes and equals
# the single-process run. The daemons are stopped at the end by their process ids.
# Usage: verification/cluster/test_cluster.sh TANDEM_VERIFY REPO WORK_DIR
set -euo pipefail
verify=$1 source=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
work=$(cd "$work" && pwd)
slurm=$work/slurm
trap '"$here/one_node_slurm.sh" stop "$slurm"' EXIT
"$here/one_node_slurm.sh" start "$slurm"
# shellcheck disable=SC1091
source "$slurm/env"

fail() { echo "FAIL $*" >&2; exit 1; }

# Waits until the jobs have left the queue (a guard against a hung cluster, not a time bound
# on the work: 10 minutes).
wait_jobs() {
  for _ in $(seq 1200); do
    [ -z "$(squeue -h -j "$1" -o %i 2> /dev/null)" ] && return 0
    sleep 0.5
  done
  squeue -j "$1" >&2
  fail "jobs $1 still queued after 10 minutes"
}
exit_code() { scontrol show job "$1" | grep -o ' ExitCode=[0-9:]*' | cut -d= -f2; }
# The job ids submit.py printed: "... as array job A, the merge as job M".
jobs_of() { sed -n 's/.*array job \([0-9]*\), the merge as job \([0-9]*\)$/\1 \2/p' "$1"; }

# The merged records against a single-process run, run for run (the wall time aside).
same_records() {
  python3 - "$1" "$2" <<'PY'
import json, sys
def runs(path):
    out = {}
    for line in open(path):
        r = json.loads(line); r.pop("wall_seconds"); out[r["run"]] = r
    return out
merged, whole = runs(sys.argv[1]), runs(sys.argv[2])
if sorted(merged) != sorted(whole):
    sys.exit(f"FAIL the merge holds runs {sorted(merged)}, the single process {sorted(whole)}")
differ = [i for i in whole if merged[i] != whole[i]]
if differ:
    sys.exit(f"FAIL runs {differ} differ between the merge and the single process")
print(f"ok   the merged {len(merged)} records equal the single-process run's, run for run")
PY
}

echo "== a campaign as 4 array tasks and its merge"
campaign=(--plant cvode --runs 12 --seed 7 --check all)
python3 "$here/submit.py" --tandem-verify "$verify" --source "$source" --out "$work/a" --shards 4 \
  -- "${campaign[@]}" | tee "$work/a.submit"
read -r array merge < <(jobs_of "$work/a.submit")
[ -n "$merge" ] || fail "submit.py printed no job ids"
wait_jobs "$array,$merge"
[ "$(exit_code "$merge")" = 0:0 ] || { cat "$work"/a/logs/merge-*.log >&2; fail "the merge job exited $(exit_code "$merge")"; }
for i in 0 1 2 3; do
  [ -s "$work/a/shards/shard-$i-of-4.jsonl" ] || fail "shard $i wrote no file"
done
grep -q "12 runs complete" "$work"/a/logs/merge-job-"$merge".log || fail "the merge did not report 12 complete runs"
[ -s "$work/a/report/report.md" ] || fail "no report"
"$verify" --source "$source" "${campaign[@]}" --out "$work/a_whole.jsonl" 2> /dev/null
same_records "$work/a/report/runs.jsonl" "$work/a_whole.jsonl"

echo "== a shard killed while it runs, named by the merge, and resubmitted"
campaign=(--plant cvode --runs 48 --seed 8 --check all)
python3 "$here/submit.py" --tandem-verify "$verify" --source "$source" --out "$work/b" --shards 4 \
  -- "${campaign[@]}" | tee "$work/b.submit"
read -r array merge < <(jobs_of "$work/b.submit")
# Shard 2 runs once a CPU is free (two at a time here): kill it as soon as it runs.
killed=no
for _ in $(seq 2400); do
  state=$(squeue -h -j "${array}_2" -o %T 2> /dev/null || true)
  if [ "$state" = RUNNING ] && [ -e "$work/b/shards/shard-2-of-4.jsonl.partial" ]; then
    scancel "${array}_2"
    killed=yes
    break
  fi
  [ -e "$work/b/shards/shard-2-of-4.jsonl" ] && break
  sleep 0.05
done
[ "$killed" = yes ] || fail "shard 2 finished (or never ran) before it could be killed"
wait_jobs "$array,$merge"
[ ! -e "$work/b/shards/shard-2-of-4.jsonl" ] || fail "the killed shard left a shard file"
log=$work/b/logs/merge-job-$merge.log
cat "$log"
[ "$(exit_code "$merge")" = 1:0 ] || fail "the merge of an incomplete campaign exited $(exit_code "$merge"), not 1"
grep -q "12 of 48 runs missing: runs 2, 6, 10, 14, 18, 22, 26, 30, 34, 38, 42, 46; shards 2 of 4" "$log" ||
  fail "the merge did not name the killed shard's runs"
[ ! -e "$work/b/report/report.md" ] || fail "the merge wrote a report for an incomplete campaign"
echo "ok   the merge names the killed shard's 12 runs and writes no report"

python3 "$here/submit.py" --resume "$work/b" | tee "$work/b.resume"
grep -q "submitted shards 2 of 4" "$work/b.resume" || fail "--resume did not resubmit shard 2 alone"
read -r array merge < <(jobs_of "$work/b.resume")
wait_jobs "$array,$merge"
[ "$(exit_code "$merge")" = 0:0 ] || { cat "$work"/b/logs/merge-job-"$merge".log >&2; fail "the merge after --resume exited $(exit_code "$merge")"; }
grep -q "48 runs complete" "$work/b/logs/merge-job-$merge.log" || fail "the merge after --resume is not complete"
"$verify" --source "$source" "${campaign[@]}" --out "$work/b_whole.jsonl" 2> /dev/null
same_records "$work/b/report/runs.jsonl" "$work/b_whole.jsonl"
python3 "$here/submit.py" --resume "$work/b" | grep -q "nothing to resubmit" || fail "--resume of a complete campaign"

echo "== submit.py refuses what is not a campaign (tandem-verify reads the arguments: --describe)"
for bad in "--shard 0/2" "--plant nope"; do
  # shellcheck disable=SC2086
  if python3 "$here/submit.py" --tandem-verify "$verify" --source "$source" --out "$work/refused" --shards 2 \
    -- --runs 4 $bad 2> "$work/refused.err"; then
    fail "submit.py accepted $bad"
  fi
  grep -q -- "${bad%% *}" "$work/refused.err" || fail "submit.py's refusal of $bad does not name it"
done
[ ! -e "$work/refused" ] || fail "a refused campaign left a folder"
echo "ok   --shard and an unknown plant are refused, naming them, before anything is submitted"

echo "== the merge refuses what is not one campaign"
# A shard of another seed in the campaign's folder: mixed parameters, named.
cp "$work/a/shards/shard-1-of-4.jsonl" "$work/b/shards/shard-1-of-4.jsonl"
if python3 "$source/verification/report.py" --campaign "$work/b/campaign.json" "$work/b/report2" 2> "$work/mixed.err" > /dev/null; then
  fail "the merge accepted a shard of another campaign"
fi
grep -q "mixed campaign parameters: run 1 .*campaign_seed 7 (the campaign's 8)" "$work/mixed.err" ||
  { cat "$work/mixed.err" "$work/b/report2"/* 2>/dev/null >&2; fail "the mixed shard was not named"; }
echo "ok   a shard of another campaign is refused: $(head -c 160 "$work/mixed.err")"
# The same shard twice: a duplicate.
if python3 "$source/verification/report.py" --campaign "$work/a/campaign.json" "$work/a/report3" \
  "$work/a/shards/shard-0-of-4.jsonl" "$work/a/shards/shard-0-of-4.jsonl" 2> "$work/dup.err" > /dev/null; then
  fail "the merge accepted a duplicate"
fi
grep -q "appears twice" "$work/dup.err" || fail "the duplicate was not named"
echo "ok   a duplicated shard is refused"
echo "cluster test: all checks passed"
