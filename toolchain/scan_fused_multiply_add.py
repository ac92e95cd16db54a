#!/usr/bin/env python3
"""Scans ARM images for fused multiply-add instructions (vfma, vfms, vfnma, vfnms).

The core is built with -ffp-contract=off so that the board computes every product and sum
rounded, as the host does; a fused instruction would round once where the host rounds
twice, and the board's commands would differ from the host core's in their last bits.

--whole IMAGE: no fused instruction anywhere (the images that run the controller).
--core IMAGE: none in the project's own functions (namespace tandem; the test images link
newlib's libm and libgcc, which the core does not call).
--expect-fused OBJECT: the scan's negative test, an object compiled with contraction on:
it must be found.
Exits 1, naming each offending function, if a rule fails.
Usage: scan_fused_multiply_add.py [--whole IMAGE]... [--core IMAGE]... [--expect-fused OBJECT]...
"""
import argparse
import re
import subprocess
import sys

FUSED = re.compile(r"\sv(fma|fms|fnma|fnms)\.f(16|32|64)\s")
FUNCTION = re.compile(r"^[0-9a-f]+ <(.+)>:$")


def fused_functions(path):
    """{function: count} of fused instructions in the image or object at path."""
    listing = subprocess.run(["arm-none-eabi-objdump", "-d", path], check=True, capture_output=True,
                             text=True).stdout
    found, function = {}, "?"
    for line in listing.splitlines():
        m = FUNCTION.match(line)
        if m:
            function = m.group(1)
        elif FUSED.search(line):
            found[function] = found.get(function, 0) + 1
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--whole", action="append", default=[])
    parser.add_argument("--core", action="append", default=[])
    parser.add_argument("--expect-fused", action="append", default=[])
    args = parser.parse_args()
    failed = False
    for path in args.whole + args.core:
        found = fused_functions(path)
        if path in args.core:
            found = {f: n for f, n in found.items() if f.startswith(("_ZN6tandem", "_ZNK6tandem"))}
        for function, n in sorted(found.items()):
            print("%s: %d fused multiply-add instruction(s) in %s" % (path, n, function), file=sys.stderr)
            failed = True
        if not found:
            print("%s: no fused multiply-add%s" % (path, " in namespace tandem" if path in args.core else ""))
    for path in args.expect_fused:
        if fused_functions(path):
            print("%s: fused multiply-add found (the scan sees contraction)" % path)
        else:
            print("%s: compiled with contraction, yet no fused instruction found: the scan is blind" % path,
                  file=sys.stderr)
            failed = True
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
