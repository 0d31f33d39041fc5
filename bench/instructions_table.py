#!/usr/bin/env python3
"""The instruction table of bench/README.md from bench/instructions.sh's CSV.

One row per (run, tyre): the mean instructions per call of each input regime, the spread of the
regime means (max/min, and without the airborne early-out in brackets) and the min-max of the
first 64 single wide_random calls.

docs/performance.md is the one place the instruction counts are written: its tables (the
targets of the lean step and every run) are made here from bench/results/instructions.csv, which
bench/instructions.sh writes and the guard ctest bench_instruction_limits re-measures
(RTIRE_IR_COMPARE_CSV); ctest Docs.PerformanceTableIsCurrent fails when the doc is not this
script's output for the committed CSV.

Usage: bench/instructions_table.py [CSV] [--doc docs/performance.md] [--check docs/performance.md]
  CSV       default bench/results/instructions.csv
  --doc     write the tables between the <!-- NAME --> ... <!-- /NAME --> markers of the doc
  --check   exit 1 when the doc's tables differ from the CSV's
The full table goes to stdout.
"""
import argparse
import collections
import csv
import re
import sys

REGIMES = ["mild", "ellipse", "deep_slip", "camber_clip", "airborne", "low_speed", "wide_random"]


def table(rows):
    by = collections.OrderedDict()
    for r in rows:
        by.setdefault((r["run"], r["tyre"]), {})[r["regime"]] = r
    head = "| run | tyre | " + " | ".join(REGIMES) + " | max/min (w/o airborne) | 64 calls |"
    out = [head, "|---|---|" + "---:|" * (len(REGIMES) + 2)]
    for (run, tyre), regimes in sorted(by.items()):
        means = {g: float(regimes[g]["mean_ir_per_call"]) for g in REGIMES if g in regimes}
        if not means:  # the roads' runs have their own cases: docs/roads.md (road_cost_table.py)
            continue
        cells = ["%d" % round(means[g]) if g in means else "-" for g in REGIMES]
        rest = [v for g, v in means.items() if g != "airborne"]
        spread = "%.2f (%.2f)" % (max(means.values()) / min(means.values()), max(rest) / min(rest))
        w = regimes.get("wide_random")
        calls = "%s-%s" % (w["min_ir_call"], w["max_ir_call"]) if w else "-"
        out.append("| %s | %s | %s | %s | %s |" % (run, tyre, " | ".join(cells), spread, calls))
    return "\n".join(out) + "\n"


# The lean step's targets (issue 28): (what, run, tyre, target). The count is the wide_random mean.
TARGETS = [
    ("Harty law, `harty::Evaluate` wrench only", "harty_direct_wrench", "harty_car", 400),
    ("tyre step, Harty", "step_wheel", "harty_car", 1100),
    ("tyre step, linear", "step_wheel", "linear_car", 900),
    ("tyre step, Fiala", "step_wheel", "fiala_car", 1100),
    ("tyre step, MF 6.1", "step_wheel", "mf61_car", 3700),
    ("tyre step, Harty, contact and slip diagnostics", "step_wheel_diag", "harty_car", None),
    ("C ABI step, Harty (`rtire_tyre_step`)", "c_step_wheel", "harty_car", None),
]


def targets(rows):
    mean = {(r["run"], r["tyre"]): float(r["mean_ir_per_call"]) for r in rows if r["regime"] == "wide_random"}
    out = ["| what | run, tyre | instructions per call (wide_random) | target |", "|---|---|---:|---:|"]
    for what, run, tyre, target in TARGETS:
        if (run, tyre) not in mean:
            continue
        out.append("| %s | `%s`, `%s` | %d | %s |" % (what, run, tyre, round(mean[(run, tyre)]),
                                                     "<= %d" % target if target else "-"))
    return "\n".join(out) + "\n"


def fill(text, name, body, path):
    pat = re.compile(r"(<!-- %s -->\n).*?(<!-- /%s -->)" % (name, name), re.S)
    if not pat.search(text):
        sys.exit("%s: no <!-- %s --> ... <!-- /%s --> markers" % (path, name, name))
    return pat.sub(lambda m: m.group(1) + body + m.group(2), text)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv", nargs="?", default="bench/results/instructions.csv")
    ap.add_argument("--doc")
    ap.add_argument("--check")
    a = ap.parse_args()
    with open(a.csv, newline="") as f:
        rows = list(csv.DictReader(f))
    t = table(rows)
    sys.stdout.write(t)
    for path in [p for p in (a.doc, a.check) if p]:
        text = open(path).read()
        new = fill(fill(text, "instructions", t, path), "targets", targets(rows), path)
        if path == a.check:
            if new != text:
                sys.exit("%s is not current for %s: run bench/instructions_table.py %s --doc %s"
                         % (path, a.csv, a.csv, path))
            print("%s is current for %s" % (path, a.csv))
        else:
            open(path, "w").write(new)


if __name__ == "__main__":
    main()
