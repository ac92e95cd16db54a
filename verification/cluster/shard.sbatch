#!/usr/bin/env bash
#SBATCH --job-name=tandem-passivity
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
# One shard of a passivity campaign, as one task of an array job (verification/cluster/
# submit.py submits it): tandem-verify runs the campaign's indices equal to the task's id
# modulo the shard count, and writes them atomically (a .partial file, renamed when the shard
# is done: a shard that dies leaves no shard file, and the merge names its runs as missing).
# Its arguments are the campaign's (plant, port, sweep, runs, seed, checks); its environment:
#   TANDEM_VERIFY  the program, TANDEM_SOURCE  the repository (model/tasks, ../shared/data),
#   TANDEM_OUT     the campaign's folder,
#   TANDEM_SHARDS  the campaign's shard count k (not SLURM_ARRAY_TASK_COUNT: a resubmission of
#                  the missing shards is a smaller array of the same campaign).
set -euo pipefail
i=${SLURM_ARRAY_TASK_ID:?not an array task}
k=${TANDEM_SHARDS:-${SLURM_ARRAY_TASK_COUNT:?}}
echo "tandem-passivity: shard $i/$k on $(hostname) (job ${SLURM_ARRAY_JOB_ID:-?}_$i): $*"
mkdir -p "$TANDEM_OUT/shards"
# Exit status 1 is a verdict (violations), not a failure of the shard: its file is complete.
status=0
"$TANDEM_VERIFY" --source "$TANDEM_SOURCE" "$@" --shard "$i/$k" \
  --out "$TANDEM_OUT/shards/shard-$i-of-$k.jsonl" || status=$?
[ "$status" -le 1 ] || exit "$status"
