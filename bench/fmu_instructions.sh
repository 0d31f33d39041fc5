#!/usr/bin/env bash
# rtire bench: instructions per fixed step inside fmi2DoStep of rtire_tyre.fmu (callgrind).
#
# Runs tools/fmu_check (every run it makes: the manoeuvre at 15 m/s with steer and brake, the
# state replays, the parameter and road cases, standing still) under callgrind with collection
# on only inside fmi2DoStep, and divides by the fixed steps those calls took. The few failing
# fmi2DoStep calls of the error checks are counted too (each a log message, no step): they add
# well under 1 % to the total.
# Usage: bench/fmu_instructions.sh [build_dir]   (default build/gcc)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-$here/../build/gcc}"
check="$build/tools/fmu_check/fmu_check"
[ -x "$check" ] || { echo "build $check first (cmake --build --preset gcc --target fmu_check)" >&2; exit 2; }
source "$(dirname "$0")/require_valgrind.sh"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
LD_BIND_NOW=1 valgrind --tool=callgrind --collect-atstart=no --toggle-collect=fmi2DoStep \
  --callgrind-out-file="$tmp/cg.out" "$check" --fmu "$build/rtire_tyre.fmu" --work "$tmp/work" \
  >"$tmp/log" 2>&1 || { cat "$tmp/log" >&2; exit 1; }
ir=$(sed -n 's/^summary: \([0-9]*\)$/\1/p' "$tmp/cg.out")
calls=$(sed -n 's/^fmu_check: \([0-9]*\) successful fmi2DoStep calls took \([0-9]*\) fixed steps$/\1/p' "$tmp/log")
steps=$(sed -n 's/^fmu_check: \([0-9]*\) successful fmi2DoStep calls took \([0-9]*\) fixed steps$/\2/p' "$tmp/log")
echo "fmi2DoStep: $ir instructions, $calls calls, $steps fixed steps"
echo "per fixed step: $((ir / steps)) instructions; per call: $((ir / calls))"
