#!/usr/bin/env bash
# rtire bench: instructions per HIL period, deterministic, from callgrind. The bound an isolated
# core would hold: the worst period's count times the core's time per instruction.
#
# Runs `count_driver --mode hil-period` (hil_loop's work: N tyres, each at its own phase of the
# HIL manoeuvre, Tire::Step at dt = 1/R) under callgrind with collection only inside one period
# (CallPeriod: every tyre steps once), one dump per period over a whole pass of the manoeuvre
# after a pass of warm-up. Prints, per tyre file, the periods counted and the mean, p99.9 and
# worst instructions of one period, all tyres.
#
# Usage: bench/hil_instructions.sh [build_dir] [--tyres N] [--rate-hz R]
#   build_dir  default build/gcc
# RTIRE_HIL_MAX_IR=FILE (bench/hil_period_limits.csv: tyre,limit) makes the script exit 1 when a
# tyre's worst period exceeds its limit (ctest bench_hil_period_instructions).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="$here/../build/gcc"
if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then build=$1; shift; fi
driver="$build/bench/count_driver"
[ -x "$driver" ] || { echo "build $driver first (cmake --build --preset gcc --target count_driver)" >&2; exit 2; }
source "$(dirname "$0")/require_valgrind.sh"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
LD_BIND_NOW=1 valgrind --tool=callgrind --collect-atstart=no '--toggle-collect=*CallPeriod*' \
  --callgrind-out-file="$tmp/cg.out" "$driver" --mode hil-period "$@" >"$tmp/log" 2>&1 \
  || { cat "$tmp/log" >&2; exit 1; }
python3 - "$tmp" "${RTIRE_HIL_MAX_IR:-}" "$*" <<'PY'
import collections, glob, os, sys
tmp, limits_file, args = sys.argv[1], sys.argv[2], sys.argv[3]
per = collections.defaultdict(list)
for f in glob.glob(os.path.join(tmp, "cg.out.*")):
    desc = total = None
    for line in open(f):
        prefix = "desc: Trigger: Client Request: "
        if line.startswith(prefix):
            desc = line[len(prefix):].strip()
        elif line.startswith("summary:") or line.startswith("totals:"):
            total = int(line.split()[1])
    if desc and desc.startswith("period ") and total is not None:
        per[desc.split()[1]].append(total)
if not per:
    sys.exit("hil_instructions: no period dumps (count_driver built without valgrind headers?)")
limits = {}
if limits_file:
    for line in open(limits_file):
        if line.strip() and not line.startswith("#") and not line.startswith("tyre,"):
            t, v = line.strip().split(",")
            limits[t] = int(v)
print("| tyre | periods | mean | p99.9 | worst | instructions per period %s |" % (args or "(16 tyres, 10 kHz)"))
print("|---|---:|---:|---:|---:|---|")
failed = False
for tyre in sorted(per):
    v = sorted(per[tyre])
    p999 = v[min(len(v) - 1, int(0.999 * len(v)))]
    mean = sum(v) / len(v)
    note = ""
    if tyre in limits:
        note = "limit %d" % limits[tyre]
        if v[-1] > limits[tyre]:
            note += ": EXCEEDED"
            failed = True
    print("| %s | %d | %.0f | %d | %d | %s |" % (tyre, len(v), mean, p999, v[-1], note))
for t in limits:
    if t not in per:
        print("hil_instructions: %s has a limit but was not measured" % t)
        failed = True
sys.exit(1 if failed else 0)
PY
