#!/usr/bin/env python3
"""The instruction table of bench/README.md from bench/instructions.sh's CSV.

One row per (run, tyre): the mean instructions per call of each input regime, the spread of the
regime means (max/min, and without the airborne early-out in brackets) and the min-max of the
first 64 single wide_random calls.

Usage: bench/instructions_table.py [CSV] [--readme bench/README.md]
  CSV       default bench/results/instructions.csv
  --readme  also replace the table between <!-- instructions --> and <!-- /instructions -->
The table goes to stdout.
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
        cells = ["%d" % round(means[g]) if g in means else "-" for g in REGIMES]
        rest = [v for g, v in means.items() if g != "airborne"]
        spread = "%.2f (%.2f)" % (max(means.values()) / min(means.values()), max(rest) / min(rest))
        w = regimes.get("wide_random")
        calls = "%s-%s" % (w["min_ir_call"], w["max_ir_call"]) if w else "-"
        out.append("| %s | %s | %s | %s | %s |" % (run, tyre, " | ".join(cells), spread, calls))
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv", nargs="?", default="bench/results/instructions.csv")
    ap.add_argument("--readme")
    a = ap.parse_args()
    with open(a.csv, newline="") as f:
        t = table(list(csv.DictReader(f)))
    sys.stdout.write(t)
    if a.readme:
        text = open(a.readme).read()
        pat = re.compile(r"(<!-- instructions -->\n).*?(<!-- /instructions -->)", re.S)
        if not pat.search(text):
            sys.exit("%s: no <!-- instructions --> ... <!-- /instructions --> markers" % a.readme)
        open(a.readme, "w").write(pat.sub(lambda m: m.group(1) + t + m.group(2), text))


if __name__ == "__main__":
    main()
