#!/usr/bin/env python3
"""docs/embedded.md's budget tables from tests/target/budget_measured.csv.

budget_measured.csv holds what the budget program measured on each Cortex-M build (sizes,
instructions per step, stack by painting, flash and RAM from the link map and the start-up
probes). budget_check.cmake writes this build's rows with target_budget_write_limits and, in
ctest target_budget_limits, fails when a measurement is no longer the committed one (sizes exact,
the rest within 1 %). docs/embedded.md is made from the CSV here; ctest
Docs.EmbeddedBudgetTablesAreCurrent fails when the doc is not this script's output.

Usage: tests/target/budget_table.py [CSV] [--doc docs/embedded.md] [--check docs/embedded.md]
  --doc     write the tables between the <!-- NAME --> ... <!-- /NAME --> markers of the doc
  --check   exit 1 when the doc's tables differ from the CSV's
"""
import argparse
import csv
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "bench"))
from instructions_table import fill  # noqa: E402  (the markers' one implementation)

BUILDS = [("cortex-m7_double", "cortex-m7 (double)"), ("cortex-m4_float", "cortex-m4f (float)")]
LAWS = [("harty", "harty_car", "Harty"), ("mf", "mf61_car", "MF 6.1"), ("linear", "linear_car", "linear"),
        ("hsri", "hsri_car", "HSRI"), ("fiala", "fiala_car", "Fiala"),
        ("foundation", "foundation_car", "foundation"), ("brush", "brush_car", "brush")]


def n(v):
    """A count as the docs write it: thin groups of three from 10 000 on."""
    s = str(v)
    if len(s) <= 4:
        return s
    out = ""
    while len(s) > 3:
        out = " " + s[-3:] + out
        s = s[:-3]
    return s + out


def read(path):
    values = {}
    with open(path) as f:
        for row in csv.DictReader(line for line in f if not line.startswith("#")):
            values.setdefault(row["build"], {})[row["key"]] = int(row["value"])
    for build, _ in BUILDS:
        if build not in values:
            sys.exit("%s: no rows for %s" % (path, build))
    return values


def rows(values, spec):
    """spec: (label, function of one build's values giving the cell)."""
    head = "| quantity | " + " | ".join(name for _, name in BUILDS) + " |"
    out = [head, "|---|" + "---:|" * len(BUILDS)]
    for label, cell in spec:
        out.append("| %s | %s |" % (label, " | ".join(cell(values[b]) for b, _ in BUILDS)))
    return "\n".join(out) + "\n"


def joined(keys, sep=" / "):
    return lambda v: sep.join(n(v[k]) for k in keys)


def budgets(values):
    spec = [
        ("`sizeof(Tire)`", joined(["sizeof_Tire"])),
        ("`sizeof(Model)`", joined(["sizeof_Model"])),
        ("`sizeof(tir::Document)`", joined(["sizeof_tir_Document"])),
        ("`sizeof(StepOutput)` / `WheelInput` / `TireState`",
         joined(["sizeof_StepOutput", "sizeof_WheelInput", "sizeof_TireState"])),
        ("flash, whole core (all seven laws)", joined(["flash_bytes_core"])),
        ("flash, core shared", joined(["flash_bytes_core_shared"])),
        ("flash, Harty / MF / linear", joined(["flash_bytes_harty", "flash_bytes_mf", "flash_bytes_linear"])),
        ("flash, HSRI / Fiala / foundation / brush",
         joined(["flash_bytes_hsri", "flash_bytes_fiala", "flash_bytes_foundation", "flash_bytes_brush"])),
        ("flash, C/C++ runtime of the budget program",
         lambda v: "%s (RAM %s)" % (n(v["flash_bytes_libraries"]), n(v["ram_bytes_libraries"]))),
    ]
    for i, (_, tyre, name) in enumerate(LAWS):
        label = ("instructions per `Tire::Step`, mean (max): " if i == 0 else "") + name
        spec.append((label, lambda v, t=tyre: "%s (%s)" % (n(v["step_instructions_" + t]),
                                                           n(v["step_instructions_max_" + t]))))
    spec.append(("stack of `Tire::Step`, painted: Harty", joined(["step_stack_bytes_harty_car"])))
    spec.append(("MF 6.1", joined(["step_stack_bytes_mf61_car"])))
    spec.append(("linear / HSRI / Fiala / foundation / brush",
                 joined(["step_stack_bytes_" + t for _, t, _ in LAWS[2:]])))
    spec.append(("stack of parse + load + configure: Harty / MF 6.1",
                 joined(["startup_stack_bytes_harty_car", "startup_stack_bytes_mf61_car"])))
    return rows(values, spec)


def blob(values):
    spec = [
        ("flash, parse + load", joined(["flash_bytes_startup_tir_harty_car"])),
        ("flash, model blob", joined(["flash_bytes_startup_blob_harty_car"])),
        ("**flash saved**", lambda v: "**%s**" % n(v["saved_flash_bytes_blob_harty_car"])),
        ("RAM, parse + load", joined(["ram_bytes_startup_tir_harty_car"])),
        ("RAM, model blob", joined(["ram_bytes_startup_blob_harty_car"])),
        ("**RAM saved**", lambda v: "**%s**" % n(v["saved_ram_bytes_blob_harty_car"])),
        ("stack of start-up (painted): parse + load + configure / blob + configure",
         joined(["startup_stack_bytes_tir_harty_car", "startup_stack_bytes_blob_harty_car"])),
    ]
    return rows(values, spec)


def fill_all(doc, tables, path):
    for name, body in tables.items():
        doc = fill(doc, name, body, path)
    return doc


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("csv", nargs="?", default="tests/target/budget_measured.csv")
    ap.add_argument("--doc")
    ap.add_argument("--check")
    a = ap.parse_args()
    values = read(a.csv)
    tables = {"budgets": budgets(values), "blob-savings": blob(values)}
    if a.check:
        with open(a.check) as f:
            doc = f.read()
        if fill_all(doc, tables, a.check) != doc:
            print("%s: the budget tables are not %s's; run %s %s --doc %s"
                  % (a.check, a.csv, sys.argv[0], a.csv, a.check))
            return 1
        return 0
    if a.doc:
        with open(a.doc) as f:
            doc = f.read()
        with open(a.doc, "w") as f:
            f.write(fill_all(doc, tables, a.doc))
    sys.stdout.write(tables["budgets"] + "\n" + tables["blob-savings"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
