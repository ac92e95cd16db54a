#!/usr/bin/env python3
"""The button task over a family of teachings: each a variant of the kinesthetic teaching
(sim/scenarios/kinesthetic_button.yaml) reproduced by the button-press scenario
(sim/scenarios/button_press.yaml), and the figures that show whether it presses without a
limit cycle.

Family: the hand's last waypoint (how deep the demonstrator pushes: the final depth and
force; lower is deeper) moved by -2 .. +2 mm in z; a sideways drift of the hand during the press (the last
waypoint 2 mm aside in x); and the seeds of the sensors' noise (teaching and reproduction).

Per teaching: the presses, each press's largest force error in the paper's window (the force
production period, 2.5 s after the press), its contact force range over the hold after the
window, and the ticks where the nearest sample jumped back by more than the window without
a human (sim/README.md), and the warnings of the code generator (the task's `contact:`
expectations: model/README.md). --check fails (exit 1) unless every teaching presses twice,
with window errors <= 1.0 N, hold ranges <= 0.3 N, no backward jump and no warning; and the
teaching that never snaps the button is warned of by name and not pressed.

Usage: teaching_family.py --sim TANDEM_SIM --out DIR [--check]
Writes DIR/family.csv and DIR/<variant>/ (each run's tandem-sim output).
"""
import argparse
import csv
import json
import os
import subprocess
import sys

import yaml

SCENARIOS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenarios")


def variants():
    """(name, hand dz, hand dx, seed, the task key the generator's warning must name or None)."""
    for dz in (-0.002, -0.001, 0.0, 0.001, 0.002):
        yield "hand_z%+.0fmm" % (1000 * dz), dz, 0.0, 1, None
    yield "drift2mm", 0.0, 0.002, 1, None
    yield "drift2mm_hand_z+2mm", 0.002, 0.002, 1, None
    for seed in (2, 3):
        yield "seed%d" % seed, 0.0, 0.0, seed, None
    # The hand stops 8 mm higher: it never pushes the button past its 15 N snap.
    yield "never_snaps_hand_z+8mm", 0.008, 0.0, 1, "contact.snap_force"


def write_variant(folder, dz, dx, seed):
    """The teaching and the reproduction of one variant, with absolute paths."""
    with open(os.path.join(SCENARIOS, "kinesthetic_button.yaml")) as f:
        teaching = yaml.safe_load(f)
    with open(os.path.join(SCENARIOS, "button_press.yaml")) as f:
        press = yaml.safe_load(f)
    for scenario in (teaching, press):
        scenario["task"] = os.path.normpath(os.path.join(SCENARIOS, scenario["task"]))
        scenario["seed"] = seed
    last = teaching["human"][0]["waypoints"][-1]
    teaching["human"][0]["waypoints"][-1] = [last[0] + dx, last[1], last[2] + dz]
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "teaching.yaml"), "w") as f:
        yaml.safe_dump(teaching, f)
    press["teaching"] = os.path.join(folder, "teaching.yaml")
    with open(os.path.join(folder, "button_press.yaml"), "w") as f:
        yaml.safe_dump(press, f)
    return os.path.join(folder, "button_press.yaml")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sim", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    rows, failures = [], []
    family = list(variants())
    for k, (name, dz, dx, seed, expected_warning) in enumerate(family):
        folder = os.path.abspath(os.path.join(args.out, name))
        scenario = write_variant(folder, dz, dx, seed)
        print("teaching_family: %d/%d %s" % (k + 1, len(family), name), flush=True)
        run = subprocess.run([args.sim, "--scenario", scenario, "--out", os.path.join(folder, "run"),
                              "--no-figures"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if run.returncode != 0:
            failures.append("%s: tandem-sim failed (exit %d): %s" % (name, run.returncode, run.stderr[-500:]))
            continue
        with open(os.path.join(folder, "run", "summary.json")) as f:
            summary = json.load(f)
        m = summary["metrics"]
        presses = m["presses"]
        row = {"teaching": name, "hand_z_mm": 1000 * dz, "drift_mm": 1000 * dx, "seed": seed,
               "teaching_peak_force_N": summary["teaching"]["metrics"]["peak_wrist_force_N"],
               "presses": len(presses), "backward_index_jumps": m["backward_index_jumps"],
               "warning": " ".join(w.split(": ")[1] for w in summary.get("task_warnings", []))}
        for i in range(2):
            p = presses[i] if i < len(presses) else {}
            row["press%d_s" % (i + 1)] = p.get("press_s")
            row["press%d_window_error_N" % (i + 1)] = p.get("force_production_error_N")
            row["press%d_hold_range_N" % (i + 1)] = p.get("holding_force_range_N")
        rows.append(row)
        warned = [w for w in summary.get("task_warnings", []) if ": %s: " % expected_warning in w]
        if expected_warning is not None:  # a teaching that cannot work: said so, not pressed
            if not warned:
                failures.append("%s: no warning naming %s (%s)" % (name, expected_warning,
                                                                   summary.get("task_warnings")))
            if presses:
                failures.append("%s: pressed %d times without a snap" % (name, len(presses)))
            continue
        if summary.get("task_warnings"):
            failures.append("%s: warned %s" % (name, summary["task_warnings"]))
        if len(presses) < 2:
            failures.append("%s: %d presses (2 expected)" % (name, len(presses)))
        for i, p in enumerate(presses):
            if p["force_production_error_N"] > 1.0:
                failures.append("%s: press %d window error %.3f N > 1.0 N" % (name, i + 1,
                                                                             p["force_production_error_N"]))
            hold = p.get("holding_force_range_N")
            if hold is not None and hold > 0.3:
                failures.append("%s: press %d hold range %.3f N > 0.3 N" % (name, i + 1, hold))
        if m["backward_index_jumps"] != 0:
            failures.append("%s: %d backward index jumps" % (name, m["backward_index_jumps"]))
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "family.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()) if rows else ["teaching"])
        writer.writeheader()
        writer.writerows(rows)
    fmt = lambda v: "-" if v is None else ("%.3f" % v if isinstance(v, float) else str(v))
    print("| teaching | peak taught force (N) | presses | window error (N) | hold range (N) | backward jumps "
          "| generator's warning |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print("| %s | %s | %s at %s, %s s | %s, %s | %s, %s | %s | %s |" % (
            r["teaching"], fmt(r["teaching_peak_force_N"]), r["presses"], fmt(r["press1_s"]), fmt(r["press2_s"]),
            fmt(r["press1_window_error_N"]), fmt(r["press2_window_error_N"]), fmt(r["press1_hold_range_N"]),
            fmt(r["press2_hold_range_N"]), r["backward_index_jumps"], r["warning"] or "-"))
    for failure in failures:
        print("FAIL " + failure)
    if args.check and failures:
        sys.exit(1)


if __name__ == "__main__":
    main()
