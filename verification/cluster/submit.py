#!/usr/bin/env python3
"""Submits a passivity campaign to Slurm: an array job of K shards and a merge job after it.

  submit.py --tandem-verify PATH --source REPO --out DIR --shards K [--sbatch ARG ...] -- CAMPAIGN
  submit.py --resume DIR [--sbatch ARG ...]

CAMPAIGN is what tandem-verify takes for a campaign (--plant, --runs, --seed, --port,
--check-port, --tank, --sweep, --leaf-budget, --relative-tolerance, --no-torque-limits,
--check, --expect, --min-violating, --min-depleted); --shard, --out and --source are the
array's. tandem-verify reads them itself (--describe): its defaults are nowhere else.
Nothing assumes a shared home: PATH, REPO and DIR are paths the compute nodes see (DIR on a
file system they share with the submitting node, where PATH must run too), given by the
user; the job scripts are copied by sbatch at submission.

DIR/campaign.json records the campaign (its arguments, the expected record fields, K).
Each array task writes DIR/shards/shard-I-of-K.jsonl atomically, its log DIR/logs/; the merge
(dependency afterany) writes DIR/report/ (report.md, summary.json, runs.csv, runs.jsonl) or
names the runs of the shards that are missing. --resume DIR resubmits only the missing
shards (same K, same arguments) and a new merge. --sbatch passes an option to both sbatch
calls (e.g. --sbatch=--partition=long --sbatch=--time=2:00:00).
Prints the jobs' ids and where the report will be.
"""
import argparse
import json
import os
import shlex
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
FORMAT = "tandem-campaign 1"


# Options the array and the merge set, or that do not make a campaign.
NOT_CAMPAIGN = ("--shard", "--out", "--run", "--trace", "--draws", "--describe", "--source")


def describe(tandem_verify, arguments):
    """The campaign as tandem-verify reads its arguments (--describe): what every record of it
    carries and how the merge takes its verdict; its CLI refuses what it does not know."""
    for a in arguments:
        if a.split("=")[0] in NOT_CAMPAIGN:
            sys.exit(f"submit.py: {a} is not a campaign argument (the array sets --shard, --out and --source)")
    command = [tandem_verify, *arguments, "--describe"]
    try:
        done = subprocess.run(command, capture_output=True, text=True)
    except OSError as e:
        sys.exit(f"submit.py: cannot run {tandem_verify} here ({e}); it must run on the submitting node too")
    if done.returncode != 0:
        sys.exit(f"submit.py: the campaign's arguments are not tandem-verify's: {shlex.join(command)}\n"
                 f"{(done.stderr or done.stdout).strip()}")
    campaign = json.loads(done.stdout)
    campaign["runs"] = campaign["records"]["campaign_runs"]
    return campaign


def sbatch(options, script, arguments):
    command = ["sbatch", "--parsable", *options, os.path.join(HERE, script), *arguments]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"submit.py: sbatch failed ({done.returncode}): {done.stderr.strip()}\n  {shlex.join(command)}")
    return done.stdout.strip().split(";")[0]


def environment(campaign):
    values = {"TANDEM_VERIFY": campaign["tandem_verify"], "TANDEM_SOURCE": campaign["source"],
              "TANDEM_OUT": campaign["out"], "TANDEM_SHARDS": str(campaign["shards"])}
    for k, v in values.items():
        if "," in v:
            sys.exit(f"submit.py: {k} {v}: a path with a comma cannot pass through sbatch --export")
    return "--export=ALL," + ",".join(f"{k}={v}" for k, v in values.items())


def shard_file(out, i, k):
    return os.path.join(out, "shards", f"shard-{i}-of-{k}.jsonl")


def submit(campaign, shards, extra):
    out = campaign["out"]
    os.makedirs(os.path.join(out, "logs"), exist_ok=True)
    env = environment(campaign)
    array = ",".join(str(i) for i in shards)
    array_job = sbatch([f"--array={array}", f"--chdir={out}", f"--output={out}/logs/shard-%a-job-%A.log",
                        env, *extra], "shard.sbatch", campaign["arguments"])
    merge_job = sbatch([f"--dependency=afterany:{array_job}", f"--chdir={out}",
                        f"--output={out}/logs/merge-job-%j.log", env, *extra], "merge.sbatch", [])
    print(f"submitted shards {array} of {campaign['shards']} as array job {array_job}, the merge as job {merge_job}")
    print(f"report: {out}/report/report.md (after job {merge_job}; its log {out}/logs/merge-job-{merge_job}.log)")
    return array_job, merge_job


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--tandem-verify", help="the program, as the compute nodes see it")
    p.add_argument("--source", help="the repository, as the compute nodes see it")
    p.add_argument("--out", help="the campaign's folder (created)")
    p.add_argument("--shards", type=int, help="K, the number of array tasks")
    p.add_argument("--resume", metavar="DIR", help="resubmit the missing shards of the campaign in DIR")
    p.add_argument("--sbatch", action="append", default=[], metavar="ARG", help="an option for sbatch")
    argv = sys.argv[1:]
    campaign_arguments = []
    if "--" in argv:
        at = argv.index("--")
        argv, campaign_arguments = argv[:at], argv[at + 1:]
    a = p.parse_args(argv)

    if a.resume:
        path = os.path.join(os.path.abspath(a.resume), "campaign.json")
        try:
            with open(path) as f:
                campaign = json.load(f)
        except (OSError, json.JSONDecodeError) as e:
            sys.exit(f"submit.py: {path}: {e}")
        if campaign.get("format") != FORMAT:
            sys.exit(f"submit.py: {path}: not a campaign ({FORMAT})")
        k = campaign["shards"]
        missing = [i for i in range(k) if not os.path.exists(shard_file(campaign["out"], i, k))]
        if not missing:
            print(f"submit.py: every shard of {campaign['out']} is there; nothing to resubmit")
            return
        submit(campaign, missing, a.sbatch)
        return

    for name in ("tandem_verify", "source", "out", "shards"):
        if getattr(a, name) is None:
            p.error(f"--{name.replace('_', '-')} is required (or --resume DIR)")
    if a.shards < 1:
        p.error("--shards must be positive")
    described = describe(os.path.abspath(a.tandem_verify), campaign_arguments)
    if a.shards > described["runs"]:
        p.error(f"--shards {a.shards} is more than the campaign's {described['runs']} runs")
    out = os.path.abspath(a.out)
    path = os.path.join(out, "campaign.json")
    if os.path.exists(path):
        sys.exit(f"submit.py: {path} exists: a campaign is there (--resume {out} completes it)")
    campaign = {"format": FORMAT, "tandem_verify": os.path.abspath(a.tandem_verify),
                "source": os.path.abspath(a.source), "out": out, "shards": a.shards,
                "arguments": campaign_arguments, **described}
    os.makedirs(out, exist_ok=True)
    with open(path + ".partial", "w") as f:
        json.dump(campaign, f, indent=1)
        f.write("\n")
    os.replace(path + ".partial", path)
    submit(campaign, range(a.shards), a.sbatch)


if __name__ == "__main__":
    main()
