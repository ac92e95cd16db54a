#!/usr/bin/env python3
"""Runs the link-cost image (tandem-link-cost.elf) under QEMU with -icount and checks its
instruction counts against the link's budgets: a forged frame at most 4,000 instructions,
the worst datagram (the largest frame with a wrong tag, a parser bomb) at most 16,000, and
the authenticated link's exchange (outside the tick) at most 3,000 more than the
development link's. Prints every figure.
Usage: check_link_cost.py <tandem-link-cost.elf> [--out results.txt]"""
import argparse
import re
import subprocess
import sys

BUDGETS = [
    ("forged measurement", 4000),
    ("largest frame, wrong tag", 16000),
    ("parser bomb, authenticated", 16000),
]
ADDED_BUDGET = 3000


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("image")
    parser.add_argument("--out", help="also write the figures here")
    args = parser.parse_args()
    run = subprocess.run(
        ["qemu-system-arm", "-M", "mps2-an500", "-display", "none", "-monitor", "none", "-serial", "none",
         "-chardev", "stdio,id=semi", "-semihosting-config", "enable=on,target=native,chardev=semi",
         "-icount", "shift=7,align=off,sleep=off", "-kernel", args.image],
        capture_output=True, text=True, timeout=300)
    text = run.stdout.replace("\r", "")
    print(text, end="")
    if run.returncode != 0:
        sys.exit(f"check_link_cost: {args.image} exited with {run.returncode}: {run.stderr}")
    figures = {m.group(1): int(m.group(2)) for m in re.finditer(r"^(.+): (\d+)$", text, re.M)}
    failed = []
    for name, budget in BUDGETS:
        if name not in figures:
            failed.append(f"'{name}' missing from the image's output")
        elif figures[name] > budget:
            failed.append(f"{name}: {figures[name]} instructions (budget {budget})")
    added = figures.get("measurement, authenticated", 0) - figures.get("measurement, development link", 0)
    print(f"added per exchange by authentication: {added}")
    if added > ADDED_BUDGET:
        failed.append(f"added per exchange: {added} instructions (budget {ADDED_BUDGET})")
    if args.out:
        with open(args.out, "w") as f:
            f.write(text + f"added per exchange by authentication: {added}\n")
    if failed:
        sys.exit("check_link_cost: " + "; ".join(failed))


if __name__ == "__main__":
    main()
