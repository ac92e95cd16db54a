#!/usr/bin/env python3
"""Runs tandem-sim and checks its summary.json against stated tolerances.

Usage: check_summary.py --sim TANDEM_SIM --out DIR [--check KEY OP VALUE]... -- SIM ARGS
KEY is a dotted path into the summary (list items by index: take_overs.0.touch_s); OP is
one of == <= >= < >; VALUE is a number, true, false or null. --sum A OP B compares two sums
of keys (A and B: KEY+KEY+...; a plain integer is a term too, and a term may be scaled by an
integer, 3*KEY). Every failed check is printed with the value found; the exit code is 1 if
any fails.
"""
import argparse
import json
import operator
import subprocess
import sys

OPS = {"==": operator.eq, "<=": operator.le, ">=": operator.ge, "<": operator.lt, ">": operator.gt}


def lookup(summary, key):
    node = summary
    for part in key.split("."):
        node = node[int(part)] if isinstance(node, list) else node[part]
    return node


def total(summary, text):
    result = 0
    for term in text.split("+"):
        factor, _, key = term.rpartition("*")
        value = int(key) if key.isdigit() else lookup(summary, key)
        result += (int(factor) if factor else 1) * value
    return result


def main():
    if "--" not in sys.argv:
        sys.exit("check_summary.py: missing '--' before tandem-sim's arguments")
    split = sys.argv.index("--")
    parser = argparse.ArgumentParser()
    parser.add_argument("--sim", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--check", nargs=3, action="append", default=[], metavar=("KEY", "OP", "VALUE"))
    parser.add_argument("--sum", nargs=3, action="append", default=[], metavar=("A", "OP", "B"))
    args = parser.parse_args(sys.argv[1:split])
    run = subprocess.run([args.sim, "--out", args.out, "--no-figures"] + sys.argv[split + 1:])
    if run.returncode != 0:
        sys.exit("check_summary.py: tandem-sim failed with exit code %d" % run.returncode)
    with open(args.out + "/summary.json") as f:
        summary = json.load(f)
    failed = 0
    for key, op, text in args.check:
        expected = json.loads(text)
        try:
            found = lookup(summary, key)
        except (KeyError, IndexError, TypeError):
            print("FAIL %s: missing in the summary" % key)
            failed += 1
            continue
        ok = found is not None and OPS[op](found, expected) if expected is not None else found is None
        print("%s %s = %r (required %s %r)" % ("ok  " if ok else "FAIL", key, found, op, expected))
        failed += 0 if ok else 1
    for left, op, right in args.sum:
        try:
            a, b = total(summary, left), total(summary, right)
        except (KeyError, IndexError, TypeError, ValueError):
            print("FAIL %s %s %s: a key is missing in the summary" % (left, op, right))
            failed += 1
            continue
        ok = OPS[op](a, b)
        print("%s %s = %r %s %s = %r" % ("ok  " if ok else "FAIL", left, a, op, right, b))
        failed += 0 if ok else 1
    sys.exit(1 if failed else 0)


main()
