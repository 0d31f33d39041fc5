#!/usr/bin/env bash
# Sets up (installs missing Debian packages), builds and runs the whole test suite on every
# toolchain: host GCC (reference), host Clang, the float build, aarch64 under qemu-user, the
# sanitizer build (asan: Clang Debug at -O1 with ASan + UBSan), after whose tests every libFuzzer
# target runs for RTIRE_FUZZ_SECONDS (default 60) each (tests/fuzz/run.sh), and the bare-metal
# Cortex-M7 (double) and Cortex-M4F (float) builds under qemu-system-arm.
# Before the gcc preset, on a clean clone, runs README's and docs' host commands
# (tools/check-documented-commands.sh).
# Also checks that GCC and Clang produce the same golden bits (the replay tests compare both
# against the same committed golden files).
# Usage: tools/run-tests.sh [preset ...]   (default: gcc clang float aarch64 asan cortex-m7 cortex-m4f)
set -euo pipefail
cd "$(dirname "$0")/.."
presets=("$@")
[ ${#presets[@]} -gt 0 ] || presets=(gcc clang float aarch64 asan cortex-m7 cortex-m4f)
need=host
for p in "${presets[@]}"; do
  case "$p" in
    aarch64) need=all ;;
    cortex-*) [ "$need" = all ] || need=embedded ;;
  esac
done
bash tools/setup-debian.sh "$need"
jobs=$(nproc 2>/dev/null || echo 2)
# The documented host commands as a new user runs them (tools/check-documented-commands.sh), first,
# on the clean clone CI starts from: they configure build/gcc and build what they need, and the
# gcc preset below reuses that build. Under CI=true a tree that is not clean fails.
if [[ " ${presets[*]} " == *" gcc "* ]]; then
  if [ ! -e build/gcc ]; then
    echo "=== documented commands on a clean clone (no build directory)"
    bash tools/check-documented-commands.sh
  elif [ "${CI:-}" = true ]; then
    echo "CI=true and build/gcc exists: the documented commands must run on a clean clone" >&2
    exit 1
  else
    echo "=== documented commands: not run (build/gcc exists; a fresh clone runs them, as CI does)"
  fi
fi
# Each reference test appends "<suite> <values compared>" to this file (tests/support/shared_data.h).
counts_line=""
for p in "${presets[@]}"; do
  echo "=== preset $p: configure, build, test"
  cmake --preset "$p" >/dev/null
  cmake --build --preset "$p" -j "$jobs"
  counts="$PWD/build/$p/reference_counts.txt"
  rm -f "$counts"
  RTIRE_REFERENCE_COUNTS="$counts" ctest --preset "$p" -j "$jobs"
  per_suite=$( (awk '{n[$1] += $2} END {for (s in n) print s, n[s]}' "$counts" 2>/dev/null || true) |
              sort | awk '{printf "%s%s %d", (NR > 1 ? ", " : ""), $1, $2}')
  if [ -z "$per_suite" ]; then
    per_suite="none"
    # The googletest presets must compare reference values; the bare-metal ones check their
    # subset of rows inside the target programs (tests/target/test_reference.cpp).
    if [ "${CI:-}" = true ] && [[ "$p" != cortex-* ]]; then
      echo "preset $p compared no reference values under CI=true" >&2
      exit 1
    fi
  fi
  counts_line+="${counts_line:+; }$p: $per_suite"
  if [ "$p" = asan ]; then
    echo "=== preset asan: fuzz targets, ${RTIRE_FUZZ_SECONDS:-60} s each"
    bash tests/fuzz/run.sh "${RTIRE_FUZZ_SECONDS:-60}" build/asan
  fi
done
echo "=== all presets passed: ${presets[*]}"
echo "reference values compared per suite: $counts_line"
