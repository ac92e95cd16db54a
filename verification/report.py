#!/usr/bin/env python3
"""Merges the JSON lines of a passivity campaign (any number of shards' files) into a report.

Usage: verification/report.py [--tandem-verify PATH] OUT_DIR runs.jsonl [more.jsonl ...]
Writes OUT_DIR/report.md, OUT_DIR/summary.json, OUT_DIR/runs.csv and OUT_DIR/margins.png
(gnuplot): the figures the suite asks for and the worst runs with the command that
reproduces each. With --tandem-verify, the three worst CVODE runs of the firmware's rule
are re-run with a trace and plotted (OUT_DIR/worst_PLANT_RUN.png: storage change against supply
and allowance, cumulatively and per interval, and the tank). Runs are keyed by (plant, campaign seed, run, tank rule); a run present in
two files must be identical there (shards that overlap are an error).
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


def load(paths):
    runs = {}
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
                key = tuple(r.get(k) for k in KEYS)
                if None in key:
                    sys.exit(f"{path}:{number}: missing one of {KEYS}")
                if key in runs:
                    sys.exit(f"{path}:{number}: run {key} appears twice")
                runs[key] = r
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
            # Physical port: the energy the sampling made (+) or took (-) against the continuous plant.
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


def main():
    args = sys.argv[1:]
    verify = None
    if args[:1] == ["--tandem-verify"]:
        verify, args = args[1], args[2:]
    if len(args) < 2:
        sys.exit(__doc__)
    out_dir = args[0]
    runs = load(args[1:])
    os.makedirs(out_dir, exist_ok=True)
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
                     f"| {100 * s['violating_fraction']:.1f} % | {s['tank_violations']} "
                     f"({s['runs_with_tank_violations']}) | {s['interval_violations']} / {s['cumulative_violations']} "
                     f"({s['runs_with_storage_violations']}) | {fmt(s['worst_interval_margin'])} / "
                     f"{fmt(s['worst_cumulative_margin'])} | {fmt(s['smallest_psi'])} | "
                     f"{fmt(s['smallest_psi_over_psi_low'])} | {s['runs_depleting']} | {s['runs_with_safe_state']} | "
                     f"{s['unpaid_intervals']}, {fmt(s['unpaid_J'])} | {fmt(s['runs_per_second'])} |")
    lines += ["", "Sampling error on the physical port (J, sum over the runs; the largest run's):"]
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


if __name__ == "__main__":
    main()
