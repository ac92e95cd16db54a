#!/usr/bin/env python3
"""Runs tandem-lasa on a few shapes (CI's share of the benchmark) and checks its output.

Usage: check_benchmark.py TANDEM_LASA OUT_DIR

Asserts: every shape has every method with finite metrics (SEDS and LPV-DS once per
training, two trainings here, the VPFs once); every method converges from every test start;
the overall table's means and spreads are those of the CSV's rows (recomputed here: mean
and population standard deviation over shapes and trainings); the tables carry the
published figures; the Fig. 4 PNGs exist; and a missing or truncated dataset file is an
error that names the file, with no results left.
"""
import csv
import math
import os
import shutil
import subprocess
import sys

SHAPES = ["Line", "Leaf_1", "Leaf_2", "Multi_Models_1"]
FIGURES = ["Leaf_1", "Leaf_2"]
TRAINED = ["SEDS", "LPV-DS", "LPV-DS (PC-GMM)"]
METHODS = ["SEDS", "SEDS", "LPV-DS", "LPV-DS", "LPV-DS (PC-GMM)", "LPV-DS (PC-GMM)", "VPF (mean)", "VPF (best single)",
           "VPF (cross-validated mean)"]
TRAININGS = 2
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def main():
    tool, out = sys.argv[1], sys.argv[2]
    shutil.rmtree(out, ignore_errors=True)
    run = subprocess.run([tool, "--out", out, "--shapes", ",".join(SHAPES), "--figures", ",".join(FIGURES),
                          "--trainings", str(TRAININGS),
                          # one thread: in the coverage build the core's counters are not atomic,
                          # and two threads would corrupt them for gcovr
                          "--jobs", "1"], capture_output=True, text=True)
    sys.stdout.write(run.stdout)
    sys.stderr.write(run.stderr)
    check(run.returncode == 0, f"tandem-lasa exited with {run.returncode}")

    with open(os.path.join(out, "results.csv")) as f:
        rows = list(csv.DictReader(f))
    check(len(rows) == len(SHAPES) * len(METHODS), f"{len(rows)} rows, expected {len(SHAPES) * len(METHODS)}")
    for shape in SHAPES:
        methods = [r["method"] for r in rows if r["shape"] == shape]
        check(methods == METHODS, f"{shape}: methods {methods}")
    for r in rows:
        name = f"{r['shape']} {r['method']}"
        for key in ["train_s", "query_us", "rmse", "dtwd", "rms_error", "dtwd_from_20th", "swept_area"]:
            value = float(r[key])
            check(math.isfinite(value) and value >= 0.0, f"{name}: {key} = {r[key]}")
        # Fractions and edot in their ranges. Grid convergence (within 30 s) is reported, not
        # asserted: a learned A_k may be stable by construction yet slow (LPV-DS on
        # Multi_Models_1 has an eigenvalue of -0.006 1/s).
        check(0.0 <= float(r["grid_converged"]) <= 1.0, f"{name}: grid convergence {r['grid_converged']}")
        check(0.0 <= float(r["edot"]) <= 2.0, f"{name}: edot {r['edot']} outside [0, 2]")
        check(int(r["converged_tests"]) == 3, f"{name}: converged from {r['converged_tests']} of 3 test starts")

    with open(os.path.join(out, "results.md")) as f:
        md = f.read()
    # The overall table of every evaluated shape, recomputed from the CSV.
    every = md.split("## Overall, every evaluated shape")[1]
    for method in dict.fromkeys(METHODS):
        mine = [r for r in rows if r["method"] == method]
        cells = None
        for line in every.splitlines():
            if line.startswith(f"| {method} |"):
                cells = [c.strip() for c in line.strip("|").split("|")]
                break
        check(cells is not None, f"overall table lacks {method}")
        if cells is None:
            continue
        per_shape = TRAININGS if method in TRAINED else 1
        check(cells[1] == f"{len(SHAPES)} x {per_shape}", f"{method}: shapes x trainings {cells[1]!r}")
        for column, key, digits in [(2, "rmse", 3), (3, "edot", 4), (4, "dtwd", 0)]:
            values = [float(r[key]) for r in mine]
            mean = sum(values) / len(values)
            spread = math.sqrt(max(0.0, sum(v * v for v in values) / len(values) - mean * mean))
            shown_mean, shown_spread = (float(x) for x in cells[column].split(" ± "))
            check(abs(shown_mean - mean) <= 0.51 * 10 ** -digits,
                  f"{method} {key}: table {shown_mean}, rows' mean {mean}")
            spread_digits = {3: 2, 4: 3, 0: 0}[digits]
            check(abs(shown_spread - spread) <= 0.51 * 10 ** -spread_digits,
                  f"{method} {key}: table spread {shown_spread}, rows' {spread}")
    for text in ["published: SEDS", "published: LPV-DS, PC-GMM", "| Leaf_1 |", "## Per shape",
                 "## The baselines against their published figures"]:
        check(text in md, f"results.md lacks {text!r}")
    for shape in FIGURES:
        png = os.path.join(out, "fig4", shape, "fig4.png")
        ok = os.path.isfile(png) and os.path.getsize(png) > 10000
        if ok:
            with open(png, "rb") as f:
                ok = f.read(8) == b"\x89PNG\r\n\x1a\n"
        check(ok, f"{png} missing or not a PNG")

    # Bad input: a missing shape, and a truncated copy of a dataset file (in the build tree only).
    bad_out = out + "-bad"
    shutil.rmtree(bad_out, ignore_errors=True)
    run = subprocess.run([tool, "--out", bad_out, "--shapes", "NoSuchShape"], capture_output=True, text=True)
    check(run.returncode != 0 and "NoSuchShape.mat" in run.stderr, f"missing shape: {run.stderr.strip()!r}")
    check(not os.path.exists(os.path.join(bad_out, "results.csv")), "results written after an error")
    data = os.path.join(out, "truncated-data")
    os.makedirs(data, exist_ok=True)
    source = os.path.join(os.environ.get("TANDEM_LASA_DIR", os.path.join(os.path.dirname(__file__),
                                                                        "../../../shared/data/lasa")), "Line.mat")
    with open(source, "rb") as f:
        blob = f.read()
    with open(os.path.join(data, "Line.mat"), "wb") as f:
        f.write(blob[: len(blob) // 3])
    run = subprocess.run([tool, "--out", bad_out, "--data", data, "--shapes", "Line"], capture_output=True, text=True)
    check(run.returncode != 0 and "Line.mat" in run.stderr, f"truncated file: {run.stderr.strip()!r}")
    check(not os.path.exists(os.path.join(bad_out, "results.csv")), "results written after a truncated file")
    shutil.rmtree(data)

    if failures:
        print(f"{len(failures)} check(s) failed")
        return 1
    print(f"lasa benchmark: {len(rows)} rows checked, figures {', '.join(FIGURES)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
