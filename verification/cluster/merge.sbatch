#!/usr/bin/env bash
#SBATCH --job-name=tandem-passivity-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
# The merge of a passivity campaign (verification/cluster/submit.py submits it after the
# shards, `afterany`: it runs whether they finished or died): the report over every shard's
# file (verification/report.py --campaign), which refuses duplicates and mixed campaign
# parameters and names the runs of missing shards (resubmit them: submit.py --resume).
set -euo pipefail
exec python3 "$TANDEM_SOURCE/verification/report.py" --campaign "$TANDEM_OUT/campaign.json" "$TANDEM_OUT/report"
