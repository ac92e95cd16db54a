#!/usr/bin/env python3
"""Merges the JSON lines of a passivity campaign (any number of shards' files) into a report.

Usage: verification/report.py [--tandem-verify PATH] OUT_DIR runs.jsonl [more.jsonl ...]
       verification/report.py --campaign DIR/campaign.json OUT_DIR [runs.jsonl ...]
Writes OUT_DIR/report.md, OUT_DIR/summary.json, OUT_DIR/runs.csv and OUT_DIR/margins.png
(gnuplot): the figures the suite asks for and the worst runs with the command that
reproduces each. With --tandem-verify, the three worst CVODE runs of the firmware's rule
are re-run with a trace and plotted (OUT_DIR/worst_PLANT_RUN.png: storage change against supply
and allowance, cumulatively and per interval, and the tank). Runs are keyed by (plant, campaign seed, run, tank rule); a run present in
two files must be identical there (shards that overlap are an error), and the runs of one
campaign must agree on its parameters (CAMPAIGN_PARAMETERS: one campaign's shards run with
different tolerances, leaf budgets or run counts are an error).

--campaign (verification/cluster/submit.py wrote the file): the merge of one campaign's
shards (DIR/shards/shard-I-of-K.jsonl, or the files given): every record must carry the
campaign's parameters (file and line named otherwise), every run 0..runs-1 must be there
(else the missing runs and their shards are named, no report is written, and the exit
status is 1: `submit.py --resume DIR` reruns them); then the report, OUT_DIR/runs.jsonl
(the merged records in run order), and the campaign's verdict as tandem-verify gives it
(--check, --expect, --min-violating, --min-depleted): exit status 0 iff it holds.
"""
import json
import os
import subprocess
import sys

KEYS = ("plant", "campaign_seed", "run", "tank_rule", "port", "check_port", "sweep")
# Records written before the physical port had neither port field: they were the error port's.
DEFAULTS = {"port": "error", "check_port": "error", "sweep": "standard"}
# Records written before the leaf-budget option searched exactly.
DEFAULTS_LATER = {"search_leaf_budget": 0, "inexact_ticks": 0}
# What the runs of one campaign (KEYS but the run) share; records older than a field lack it.
CAMPAIGN_PARAMETERS = ("relative_tolerance", "search_leaf_budget", "campaign_runs")


def load(paths, where=None):
    """The records of the files, sorted; `where`, if given, gets each run's key -> "file:line"."""
    runs = {}
    campaigns = {}  # KEYS but the run -> (the parameters, where first seen)
    for path in paths:
        with open(path) as f:
            for number, line in enumerate(f, 1):
                if not line.strip():
                    continue
                try:
                    r = json.loads(line)
                except json.JSONDecodeError as e:
                    sys.exit(f"{path}:{number}: not JSON: {e}")
                for k, v in {**DEFAULTS, **DEFAULTS_LATER}.items():
                    r.setdefault(k, v)
                # The physical port's sampled-power books are a rule of their own (a negative
                # control); records before the held command's books had no such field.
                if r.get("tank_booking") == "sampled-power":
                    r["tank_rule"] = r["tank_rule"] + "+sampled-power"
                key = tuple(r.get(k) for k in KEYS)
                if None in key:
                    sys.exit(f"{path}:{number}: missing one of {KEYS}")
                if key in runs:
                    sys.exit(f"{path}:{number}: run {key} appears twice")
                runs[key] = r
                if where is not None:
                    where[tuple(r[k] for k in KEYS)] = f"{path}:{number}"
                campaign = key[:2] + key[3:]
                parameters = {k: r.get(k) for k in CAMPAIGN_PARAMETERS}
                first = campaigns.setdefault(campaign, (parameters, f"{path}:{number}"))
                if first[0] != parameters:
                    differ = ", ".join(f"{k} {parameters[k]} (there {first[0][k]})" for k in CAMPAIGN_PARAMETERS
                                       if parameters[k] != first[0][k])
                    sys.exit(f"{path}:{number}: mixed campaign parameters: run {r['run']} has {differ} "
                             f"against {first[1]} of the same campaign")
    return [runs[k] for k in sorted(runs, key=lambda k: (k[0], k[1], k[3], k[4], k[5], k[6], k[2]))]


def finite(values):
    return [v for v in values if isinstance(v, (int, float))]


def summarize(runs):
    groups = {}
    for r in runs:
        groups.setdefault((r["plant"], r["tank_rule"], r["port"], r["check_port"], r["sweep"],
                           r["search_leaf_budget"]), []).append(r)
    out = []
    for (plant, rule, port, check_port, sweep, budget), rs in sorted(groups.items()):
        wall = sum(r["wall_seconds"] for r in rs)
        out.append({
            "plant": plant, "tank_rule": rule, "port": port, "check_port": check_port, "sweep": sweep,
            "search_leaf_budget": budget, "runs": len(rs),
            # The kd search's budget ran out (status kStatusNearestInexact): share of the ticks.
            "inexact_tick_fraction": sum(r["inexact_ticks"] for r in rs) / max(1, sum(r["ticks"] for r in rs)),
            # A negative control's detection rate: the share of its runs with any violation.
            "violating_fraction": sum(r["violations"] > 0 for r in rs) / len(rs),
            "friction_dissipated_J": sum(r.get("friction_dissipated", 0.0) for r in rs),
            # Physical port: what the sampled-power books would miss (+ made, - taken) on the runs.
            "sampling_error_J": sum(r.get("sampling_error", 0.0) for r in rs),
            "largest_run_sampling_error_J": max((r.get("sampling_error", 0.0) for r in rs), default=0.0),
            # CVODE: the integrator's energy residual, allowed interval by interval (cvode_plant.hpp).
            "integration_error_J": sum(r.get("integration_error", 0.0) for r in rs),
            "tank_violations": sum(r["tank_violations"] for r in rs),
            "runs_with_tank_violations": sum(r["tank_violations"] > 0 for r in rs),
            "interval_violations": sum(r["interval_violations"] for r in rs),
            "cumulative_violations": sum(r["cumulative_violations"] for r in rs),
            "runs_with_storage_violations": sum(r["interval_violations"] + r["cumulative_violations"] > 0 for r in rs),
            "worst_interval_margin": min(finite(r["worst_interval_margin"] for r in rs), default=None),
            "worst_cumulative_margin": min(finite(r["worst_cumulative_margin"] for r in rs), default=None),
            "smallest_psi": min(finite(r["psi_min"] for r in rs), default=None),
            "smallest_psi_over_psi_low": min(finite(r["psi_min"] / r["psi_low"] for r in rs
                                                    if isinstance(r["psi_min"], (int, float))), default=None),
            "runs_depleting": sum(r["depleted_ticks"] > 0 for r in rs),
            "unpaid_intervals": sum(r.get("unpaid_intervals", 0) for r in rs),
            "unpaid_J": sum(r.get("unpaid", 0.0) for r in rs),
            "runs_with_safe_state": sum(r["safe_ticks"] > 0 for r in rs),
            "runs_per_second": len(rs) / wall if wall > 0 else None,
        })
    return out


def plot_worst(verify, out_dir, runs, lines):
    def worst_of(plant, count):
        rs = [r for r in runs if r["plant"] == plant and r["tank_rule"] == "discrete"
              and r["port"] == r["check_port"] and isinstance(r["worst_interval_margin"], (int, float))]
        return sorted(rs, key=lambda r: min(r["worst_interval_margin"], r["worst_cumulative_margin"]))[:count]

    # The three worst CVODE runs and the worst Simbody FR3 run (with its torque limits).
    worst = worst_of("cvode", 3) + worst_of("simbody", 1)
    if not worst:
        return
    lines += ["", "## The worst runs of the firmware's rule, traced", ""]
    for r in worst:
        name = f"{r['plant']}_{r['run']}"
        trace = os.path.join(out_dir, f"worst_{name}.csv")
        # The record's own reproduce command, with the trace's path.
        command = r["reproduce"].split()
        command = [verify] + command[1:command.index("--trace")] + ["--trace", trace]
        # A violating run exits 1 by design; the trace must exist either way.
        done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if done.returncode not in (0, 1) or not os.path.isfile(trace):
            raise RuntimeError(f"re-running {' '.join(command)} failed: {done.stderr.strip()}")
        png = os.path.join(out_dir, f"worst_{name}.png")
        script = (f"set terminal pngcairo noenhanced size 1000,700; set output '{png}'; set datafile separator ','; "
                  "set key autotitle columnhead; set multiplot layout 3,1 title '" + r["plant"] + " run " + str(r["run"]) + "'; "
                  "set ylabel 'J'; set grid; "
                  f"plot '{trace}' using 1:9 with lines title 'cumulative excess V(t)-V(0)-S(t)', "
                  f"'' using 1:10 with lines title 'cumulative allowance'; "
                  f"plot '{trace}' using 1:7 with lines title 'interval excess', '' using 1:8 with lines title 'interval allowance'; "
                  "set xlabel 't (s)'; "
                  f"plot '{trace}' using 1:5 with lines title 'psi', '' using 1:($11*0+{r['psi_low']}) with lines title 'psi_low'; "
                  "unset multiplot")
        subprocess.run(["gnuplot", "-e", script], check=False)
        lines.append(f"- {r['plant']} run {r['run']} (interval margin {r['worst_interval_margin']:.4g}, cumulative "
                     f"{r['worst_cumulative_margin']:.4g}; {r['description']}): ![run {r['run']}]({os.path.basename(png)})")


def spans(indices):
    """[0, 1, 2, 5, 7, 8] -> '0-2, 5, 7-8'."""
    out, start = [], None
    for k, i in enumerate(indices):
        if start is None:
            start = i
        if k + 1 == len(indices) or indices[k + 1] != i + 1:
            out.append(str(start) if start == i else f"{start}-{i}")
            start = None
    return ", ".join(out)


def read_campaign(path):
    try:
        with open(path) as f:
            campaign = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        sys.exit(f"{path}: {e}")
    if campaign.get("format") != "tandem-campaign 1":
        sys.exit(f"{path}: not a campaign file (format 'tandem-campaign 1')")
    return campaign


def check_campaign(campaign_path, campaign, paths):
    """The shards' files of the campaign, its records checked against it; exits naming what is wrong."""
    k, total = campaign["shards"], campaign["runs"]
    shards = os.path.join(campaign["out"], "shards")
    if not paths:
        paths = [os.path.join(shards, f"shard-{i}-of-{k}.jsonl") for i in range(k)]
        paths = [p for p in paths if os.path.exists(p)]
        if os.path.isdir(shards):
            foreign = sorted(f for f in os.listdir(shards) if f.endswith(".jsonl") and not f.endswith(f"-of-{k}.jsonl"))
            if foreign:
                sys.exit(f"{shards}: mixed campaign parameters: {', '.join(foreign)} split the campaign into other than "
                         f"{k} shards")
    where = {}
    runs = load(paths, where)
    expected = campaign["records"]
    present = set()
    for r in runs:
        differ = [f"{name} {r.get(name)!r} (the campaign's {value!r})" for name, value in expected.items()
                  if r.get(name) != value]
        if differ:
            sys.exit(f"{where[tuple(r[k] for k in KEYS)]}: mixed campaign parameters: run {r['run']} has {', '.join(differ)}; "
                     f"the campaign is {campaign_path}")
        if not 0 <= r["run"] < total:
            sys.exit(f"run {r['run']} is outside the campaign's runs 0-{total - 1} ({campaign_path})")
        present.add(r["run"])
    missing = [i for i in range(total) if i not in present]
    if missing:
        dead = sorted({i % k for i in missing})
        print(f"campaign {campaign['out']}: {len(missing)} of {total} runs missing: runs {spans(missing)}; "
              f"shards {', '.join(map(str, dead))} of {k} wrote no file (died, or did not run)", file=sys.stderr)
        print(f"resubmit them: verification/cluster/submit.py --resume {campaign['out']}", file=sys.stderr)
        sys.exit(1)
    return runs


def verdict(campaign, runs):
    """tandem-verify's exit status, over the whole campaign."""
    v = campaign["verdict"]
    counted = {"tank": lambda r: r["tank_violations"],
               "storage": lambda r: r["interval_violations"] + r["cumulative_violations"],
               "all": lambda r: r["tank_violations"] + r["interval_violations"] + r["cumulative_violations"]}[v["check"]]
    violating = sum(counted(r) > 0 for r in runs)
    depleted = sum(r["depleted_ticks"] > 0 for r in runs)
    problems = []
    if depleted < v["min_depleted"] * len(runs):
        problems.append(f"{depleted} runs reach zeta = 0, fewer than --min-depleted {v['min_depleted']} asks")
    if v["expect"] == "pass" and violating > 0:
        problems.append(f"{violating} runs with counted ({v['check']}) violations")
    if v["expect"] == "violations" and (violating == 0 or violating < v["min_violating"] * len(runs)):
        problems.append(f"the negative control is caught in {violating} runs, fewer than it must be")
    line = (f"campaign {campaign['out']}: {len(runs)} runs complete; {violating} with counted ({v['check']}) "
            f"violations, {depleted} reaching zeta = 0; expected: {v['expect']}")
    return line, problems


def main():
    args = sys.argv[1:]
    verify = None
    campaign = None
    if args[:1] == ["--tandem-verify"]:
        verify, args = args[1], args[2:]
    if args[:1] == ["--campaign"] and len(args) >= 3:
        campaign_path, args = args[1], args[2:]
        campaign = read_campaign(campaign_path)
    if len(args) < (1 if campaign else 2):
        sys.exit(__doc__)
    out_dir = args[0]
    runs = check_campaign(campaign_path, campaign, args[1:]) if campaign else load(args[1:])
    os.makedirs(out_dir, exist_ok=True)
    if campaign:
        with open(os.path.join(out_dir, "runs.jsonl.partial"), "w") as f:
            for r in sorted(runs, key=lambda r: r["run"]):
                f.write(json.dumps(r, sort_keys=True) + "\n")
        os.replace(os.path.join(out_dir, "runs.jsonl.partial"), os.path.join(out_dir, "runs.jsonl"))
    summary = summarize(runs)
    with open(os.path.join(out_dir, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1, sort_keys=True)
    columns = ["plant", "tank_rule", "port", "check_port", "sweep", "campaign_seed", "run", "seed", "dt", "duration", "tank_violations",
               "interval_violations", "cumulative_violations", "worst_interval_margin", "worst_cumulative_margin",
               "psi_min", "psi_low", "psi_high", "depleted_ticks", "safe_ticks", "unpaid_intervals", "unpaid",
               "wall_seconds"]
    with open(os.path.join(out_dir, "runs.csv"), "w") as f:
        f.write(",".join(columns) + "\n")
        for r in runs:
            f.write(",".join("" if r.get(c) is None else str(r.get(c)) for c in columns) + "\n")
    lines = ["# Passivity campaign", "", "| plant | tank rule | port, checked on | sweep (leaf budget) | runs | runs violating "
             "(detection rate) | tank-bound violations (runs) | storage "
             "violations: interval / cumulative (runs) | worst margin: interval / cumulative | smallest psi (J) | "
             "smallest psi / psi_low | runs reaching zeta = 0 | runs with a safe state | limits' unpaid work: "
             "intervals, J | runs/s |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    fmt = lambda v: "n/a" if v is None else f"{v:.4g}"
    for s in summary:
        budget = f" ({s['search_leaf_budget']}: {100 * s['inexact_tick_fraction']:.1f} % of ticks inexact)" \
            if s["search_leaf_budget"] else ""
        lines.append(f"| {s['plant']} | {s['tank_rule']} | {s['port']}, {s['check_port']} | {s['sweep']}{budget} | {s['runs']} "
                     f"| {round(s['violating_fraction'] * s['runs'])} ({100 * s['violating_fraction']:.3g} %) "
                     f"| {s['tank_violations']} "
                     f"({s['runs_with_tank_violations']}) | {s['interval_violations']} / {s['cumulative_violations']} "
                     f"({s['runs_with_storage_violations']}) | {fmt(s['worst_interval_margin'])} / "
                     f"{fmt(s['worst_cumulative_margin'])} | {fmt(s['smallest_psi'])} | "
                     f"{fmt(s['smallest_psi_over_psi_low'])} | {s['runs_depleting']} | {s['runs_with_safe_state']} | "
                     f"{s['unpaid_intervals']}, {fmt(s['unpaid_J'])} | {fmt(s['runs_per_second'])} |")
    lines += ["", "Sampling error on the physical port, what the sampled-power books would have to be allowed "
                  "(J, sum over the runs; the largest run's; the check allows none of it):"]
    lines += [f"- {s['plant']} {s['tank_rule']} {s['port']}/{s['check_port']} {s['sweep']}: "
              f"{s['sampling_error_J']:.4g} ({s['largest_run_sampling_error_J']:.4g}); integration error "
              f"{s['integration_error_J']:.3g}; joint friction "
              f"{s['friction_dissipated_J']:.4g} J" for s in summary if s["check_port"] == "physical"]
    lines += ["", "Margin: 1 - excess / allowance (1 lossless, < 0 a violation); see verification/README.md.", "",
              "## Worst runs (by cumulative margin), with the command that reproduces each", ""]
    worst = sorted((r for r in runs if isinstance(r["worst_cumulative_margin"], (int, float))
                    and r["tank_rule"] == "discrete" and r["port"] == r["check_port"]),
                   key=lambda r: r["worst_cumulative_margin"])[:10]
    for r in worst:
        lines.append(f"- {r['plant']} {r['tank_rule']} {r['port']}/{r['check_port']} {r['sweep']} run {r['run']}: cumulative margin "
                     f"{r['worst_cumulative_margin']:.4g}, interval margin {r['worst_interval_margin']:.4g}, "
                     f"psi_min {r['psi_min']:.4g} J ({r['description']}): `{r['reproduce']}`")
    lines += ["", "![worst margins per run](margins.png)", ""]
    if verify:
        plot_worst(verify, out_dir, runs, lines)
    with open(os.path.join(out_dir, "report.md"), "w") as f:
        f.write("\n".join(lines))
    data = os.path.join(out_dir, "margins.dat")
    with open(data, "w") as f:
        for i, r in enumerate(sorted(finite(r["worst_cumulative_margin"] for r in runs))):
            f.write(f"{i} {r}\n")
    script = (f"set terminal pngcairo size 900,500; set output '{out_dir}/margins.png'; "
              "set xlabel 'runs, sorted'; set ylabel 'worst cumulative margin'; set yrange [-5:5]; set grid; "
              f"plot '{data}' using 1:2 with lines title 'worst cumulative margin of each run', 0 title 'violation below'")
    subprocess.run(["gnuplot", "-e", script], check=False)
    print("\n".join(lines[:4 + len(summary)]))
    if campaign:
        line, problems = verdict(campaign, runs)
        print(line + ("; " + "; ".join(problems) if problems else "; the verdict holds"))
        sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
