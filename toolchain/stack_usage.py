#!/usr/bin/env python3
"""Static worst-case stack of the firmware image, from GCC's -fstack-usage call graphs.

Reads the .ci files (-fcallgraph-info=su) of the image's objects: each function's own frame
and its calls. Library functions compiled without them (newlib's libm, memcpy, ...) are
measured from the image's disassembly (push, vpush, stmdb and sub sp of their prologues,
their direct calls followed). Fails on recursion, on indirect calls reachable from a root,
and when a root's worst case exceeds its budget.

Usage: stack_usage.py --elf IMAGE --objects DIR [--objects DIR ...]
                      --root NAME=BUDGET [--root ...] [--isr NAME ...] [--report FILE]
A root's NAME is a substring of a demangled name (the first function whose demangled name
starts with it); interrupt handlers (--isr) are added, with the 104-byte exception frame of
an FPU context, to every root that runs with interrupts enabled (a root named with a
trailing '+isr').
"""
import argparse
import os
import re
import subprocess
import sys

FRAME_WITH_FPU = 104  # bytes the Cortex-M7 stacks on exception entry with an FP context


def read_call_graphs(directories):
    frames, calls = {}, {}
    node = re.compile(r'node: \{ title: "([^"]*)" label: "((?:[^"\\]|\\.)*)"')
    edge = re.compile(r'edge: \{ sourcename: "([^"]*)" targetname: "([^"]*)"')
    for d in directories:
        for root, _, files in os.walk(d):
            for f in files:
                if not f.endswith(".ci"):
                    continue
                for line in open(os.path.join(root, f), encoding="utf-8", errors="replace"):
                    m = node.search(line)
                    if m:
                        name = m.group(1).rsplit(":", 1)[-1]
                        size = re.search(r"\\n(\d+) bytes \((\w+)", m.group(2))
                        if size:
                            if size.group(2) != "static":
                                sys.exit(f"stack_usage: {name} has a {size.group(2)} frame")
                            frames[name] = max(frames.get(name, 0), int(size.group(1)))
                        continue
                    m = edge.search(line)
                    if m:
                        src, dst = (x.rsplit(":", 1)[-1] for x in m.groups())
                        calls.setdefault(src, set()).add(dst)
    return frames, calls


def read_disassembly(elf):
    """Frames and calls of every function in the image, from its prologues."""
    out = subprocess.run(["arm-none-eabi-objdump", "-d", "--no-show-raw-insn", elf],
                         capture_output=True, text=True, check=True).stdout
    frames, calls, indirect = {}, {}, set()
    current = None
    header = re.compile(r"^[0-9a-f]+ <([^>]+)>:$")
    for line in out.splitlines():
        m = header.match(line)
        if m:
            current = m.group(1)
            frames[current] = 0
            calls[current] = set()
            continue
        if current is None or "\t" not in line:
            continue
        parts = line.split("\t")
        if len(parts) < 2:
            continue
        op = parts[1].strip() if len(parts) > 1 else ""
        args = parts[2].strip() if len(parts) > 2 else ""
        if op in ("push", "push.w") or (op in ("stmdb", "stmdb.w") and args.startswith("sp!")):
            frames[current] += 4 * count_registers(args)
        elif op == "vpush" or (op == "vstmdb" and args.startswith("sp!")):
            frames[current] += (8 if "d" in args.split("{", 1)[-1] else 4) * count_registers(args)
        elif op in ("sub", "sub.w", "subw") and args.startswith("sp,"):
            imm = re.search(r"#(\d+)", args)
            if imm:
                frames[current] += int(imm.group(1))
        elif op in ("bl", "b.w", "b") and "<" in args:
            target = args.split("<", 1)[1].split(">", 1)[0]
            if "+" not in target and target != current:
                calls[current].add(target)
        elif op in ("blx",):
            indirect.add(current)
    return frames, calls, indirect


def count_registers(args):
    inside = args.split("{", 1)[-1].split("}", 1)[0]
    n = 0
    for part in inside.split(","):
        part = part.strip()
        if "-" in part:
            a, b = part.split("-")
            n += int(re.sub(r"\D", "", b)) - int(re.sub(r"\D", "", a)) + 1
        elif part:
            n += 1
    return n


def demangle(names):
    out = subprocess.run(["c++filt"], input="\n".join(names), capture_output=True, text=True, check=True).stdout
    return dict(zip(names, out.splitlines()))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--elf", required=True)
    ap.add_argument("--objects", action="append", required=True)
    ap.add_argument("--root", action="append", required=True, help="NAME=BUDGET (bytes)")
    ap.add_argument("--isr", action="append", default=[])
    ap.add_argument("--report")
    a = ap.parse_args()

    frames, calls = read_call_graphs(a.objects)
    lib_frames, lib_calls, lib_indirect = read_disassembly(a.elf)
    names = sorted(set(frames) | set(lib_frames))
    pretty = demangle(names)

    worst = {}

    def depth(name, path):
        if name in path:
            sys.exit("stack_usage: recursion: " + " -> ".join(pretty.get(n, n) for n in path + [name]))
        if name in worst:
            return worst[name]
        if name in frames:
            own, callees = frames[name], calls.get(name, set())
        elif name in lib_frames:
            if name in lib_indirect:
                sys.exit(f"stack_usage: indirect call in library function {name}")
            own, callees = lib_frames[name], lib_calls.get(name, set())
        else:
            sys.exit(f"stack_usage: no frame known for {name} (called by {pretty.get(path[-1], path[-1])})")
        best, via = 0, []
        for c in callees:
            d, p = depth(c, path + [name])
            if d > best:
                best, via = d, p
        worst[name] = (own + best, [name] + via)
        return worst[name]

    isr = 0
    isr_path = []
    for h in a.isr:
        d, p = depth(h, [])
        if d + FRAME_WITH_FPU > isr:
            isr, isr_path = d + FRAME_WITH_FPU, p
    lines, failed = [], False
    for spec in a.root:
        key, budget = spec.rsplit("=", 1)
        with_isr = key.endswith("+isr")
        key = key[:-4] if with_isr else key
        matches = [n for n in names if pretty.get(n, n).startswith(key) or n == key]
        if not matches:
            sys.exit(f"stack_usage: no function named {key}")
        d, p = depth(matches[0], [])
        total = d + (isr if with_isr else 0)
        ok = total <= int(budget)
        failed |= not ok
        lines.append(f"{key}: {total} bytes worst case (budget {budget}){'' if ok else '  OVER BUDGET'}")
        lines.append("  deepest path: " + " -> ".join(f"{pretty.get(n, n).split('(')[0]} [{frames.get(n, lib_frames.get(n, 0))}]" for n in p))
        if with_isr:
            lines.append(f"  + interrupt {pretty.get(isr_path[0], '')} with its exception frame: {isr} bytes")
    text = "\n".join(lines) + "\n"
    print(text, end="")
    if a.report:
        with open(a.report + ".tmp", "w") as f:
            f.write(text)
        os.replace(a.report + ".tmp", a.report)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
