#!/usr/bin/env python3
"""Worst-case stack depth of a call chain, from GCC's -fcallgraph-info=su files (*.ci).

GCC writes, per translation unit, each function's own frame size (-fstack-usage) and its direct
calls. This joins the files of a build, and walks the call graph from each root: the depth of a
function is its frame plus the deepest of its callees. Functions without a node (libm, libc) count
0 and are listed; a cycle (recursion) or a dynamic frame makes the bound unknown and is an error.

Usage: stack_usage.py BUILD_DIR ROOT [ROOT ...] [--max BYTES[,BYTES...]] [--chain]
ROOT is a C function's name ('rtire_tyre_step') or a C++ signature's prefix ('rtire::Tire::Step(').
Exit 1 when a root's depth exceeds --max (one limit for every root, or one per root in order),
is unbounded, or the root is not found.
"""
import argparse
import os
import re
import subprocess
import sys

NODE = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
FRAME = re.compile(r'\\n(\d+) bytes \((static|dynamic|dynamic,bounded)\)')


def read_graph(build):
    frames, kinds, names, edges = {}, {}, {}, {}
    for dirpath, _, files in os.walk(build):
        for f in files:
            if not f.endswith(".ci"):
                continue
            with open(os.path.join(dirpath, f), errors="replace") as fh:
                text = fh.read()
            for sym, label in NODE.findall(text):
                names.setdefault(sym, label.split("\\n")[0])
                m = FRAME.search(label)
                if m:  # a definition (declarations have no frame)
                    frames[sym] = max(frames.get(sym, 0), int(m.group(1)))
                    kinds[sym] = m.group(2)
            for src, dst in EDGE.findall(text):
                edges.setdefault(src, set()).add(dst)
    return frames, kinds, names, edges


def depth(sym, frames, kinds, edges, memo, stack, problems):
    if sym in memo:
        return memo[sym]
    if sym in stack:
        problems.add("recursion through " + sym)
        return (0, None)
    if sym not in frames:
        return (0, None)  # external (libc/libm) or inlined away
    if kinds[sym] == "dynamic":
        problems.add("dynamic frame in " + sym)
    stack.add(sym)
    best, via = 0, None
    for callee in sorted(edges.get(sym, ())):
        d = depth(callee, frames, kinds, edges, memo, stack, problems)[0]
        if d > best:
            best, via = d, callee
    stack.discard(sym)
    memo[sym] = (frames[sym] + best, via)
    return memo[sym]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build")
    ap.add_argument("roots", nargs="+")
    ap.add_argument("--max", default="0",
                    help="fail when a root's depth exceeds this, bytes; a comma list gives each root its own")
    ap.add_argument("--chain", action="store_true", help="print the deepest chain of each root")
    args = ap.parse_args()
    frames, kinds, names, edges = read_graph(args.build)
    if not frames:
        print("stack_usage.py: no *.ci files under %s (build with -fcallgraph-info=su)" % args.build)
        return 1
    demangled = dict(zip(names, subprocess.run(["c++filt"], input="\n".join(names), capture_output=True,
                                               text=True).stdout.split("\n")))
    limits = [int(x) for x in args.max.split(",")]
    if len(limits) not in (1, len(args.roots)):
        print("stack_usage.py: --max needs one limit or one per root (%d roots)" % len(args.roots))
        return 2
    limits = limits * len(args.roots) if len(limits) == 1 else limits
    failed = False
    for root, limit in zip(args.roots, limits):
        # A name without '(' is a C function (exact); with it, a C++ signature prefix.
        matches = sorted(s for s in frames if demangled.get(s, s) == root or
                         ("(" in root and demangled.get(s, s).startswith(root)))
        if not matches:
            print("stack_usage.py: no function named %s" % root)
            failed = True
            continue
        for sym in matches:
            memo, problems = {}, set()
            total, _ = depth(sym, frames, kinds, edges, memo, set(), problems)
            print("%s: %d bytes worst-case stack%s" % (demangled.get(sym, sym), total,
                                                       "" if not problems else " (UNBOUNDED: %s)" % "; ".join(sorted(problems))))
            if args.chain:
                s = sym
                while s is not None:
                    print("    %6d  %s" % (frames.get(s, 0), demangled.get(s, s)))
                    s = memo.get(s, (0, None))[1]
            if problems or (limit and total > limit):
                failed = True
                if limit and total > limit:
                    print("  exceeds the limit of %d bytes" % limit)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
