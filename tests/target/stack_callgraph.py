#!/usr/bin/env python3
"""Worst-case stack of Tire::Step per law from GCC's -fcallgraph-info=su,da (.ci files, VCG):
the deepest path of static frame sizes from the root through every call edge of the core,
restricted per law to the core plus that law's namespace. Checks it against the stack painted
on the target (budget.txt, step_stack_bytes_<tyre>): painted <= static + the allowance for the
library leaves the graph cannot see (newlib's libm, memcpy/memset; listed).

usage: stack_callgraph.py BUILD_DIR BUDGET_TXT [--allowance BYTES]
"""
import argparse
import glob
import os
import re
import sys

# The signature without its return type (void, or a status).
ROOT = "rtire::Tire::Step(const rtire::WheelInput&, rtire::StepOutput&)"
LAWS = {"harty_car": "harty", "mf61_car": "mf", "linear_car": "linear", "hsri_car": "hsri",
        "fiala_car": "fiala", "foundation_car": "foundation", "brush_car": "brush"}
NODE = re.compile(r'^node: \{ title: "([^"]*)" label: "([^"]*)"')
EDGE = re.compile(r'^edge: \{ sourcename: "([^"]*)" targetname: "([^"]*)"')


def load(build_dir):
    nodes, edges, exported = {}, {}, {}
    for ci in glob.glob(os.path.join(build_dir, "core", "**", "*.ci"), recursive=True):
        for line in open(ci, encoding="utf-8", errors="replace"):
            m = NODE.match(line)
            if m:
                title, label = m.group(1), m.group(2).split("\\n")
                frame = None
                for part in label:
                    s = re.match(r"(\d+) bytes \((static|dynamic|dynamic,bounded)\)", part)
                    if s:
                        frame = int(s.group(1))
                        if s.group(2) != "static":
                            sys.exit("dynamic stack in %s" % label[0])
                if frame is not None:
                    nodes[title] = (label[0], frame)
                    exported.setdefault(title.rsplit(":", 1)[-1], title)
                continue
            m = EDGE.match(line)
            if m:
                edges.setdefault(m.group(1), []).append(m.group(2))
    return nodes, edges, exported


def worst(nodes, edges, exported, root, excluded):
    memo, unknown = {}, set()

    def depth(title, path):
        if title in memo:
            return memo[title]
        if title in path:
            sys.exit("recursion through %s" % nodes[title][0])
        name, frame = nodes[title]
        best = 0
        for t in edges.get(title, []):
            target = t if t in nodes else exported.get(t)
            if target is None:
                unknown.add(t)
                continue
            if any("rtire::%s::" % law in nodes[target][0] for law in excluded):
                continue
            best = max(best, depth(target, path | {title}))
        memo[title] = frame + best
        return memo[title]

    return depth(root, frozenset()), unknown


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build_dir")
    ap.add_argument("budget_txt")
    ap.add_argument("--allowance", type=int, default=256)
    a = ap.parse_args()
    nodes, edges, exported = load(a.build_dir)
    roots = [t for t, (name, _) in nodes.items() if name.endswith(" " + ROOT)]
    if len(roots) != 1:
        sys.exit("no unique %s in the call graph (build with -fcallgraph-info=su,da)" % ROOT)
    painted = {}
    for line in open(a.budget_txt):
        m = re.match(r"step_stack_bytes_(\w+) (\d+)", line)
        if m:
            painted[m.group(1)] = int(m.group(2))
    failures = 0
    for tyre, law in LAWS.items():
        excluded = [l for l in LAWS.values() if l != law]
        static, unknown = worst(nodes, edges, exported, roots[0], excluded)
        got = painted.get(tyre)
        ok = got is not None and got <= static + a.allowance
        failures += 0 if ok else 1
        print("static_step_stack_bytes_%s %d painted %s %s" % (tyre, static, got, "ok" if ok else "FAIL"))
    print("calls the graph cannot see (libraries, counted in the allowance of %d bytes): %s"
          % (a.allowance, " ".join(sorted(unknown))))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
