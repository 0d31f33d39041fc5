#!/usr/bin/env bash
# Sets up (installs missing Debian packages), builds and runs the whole test suite on every
# toolchain: host GCC (reference), host Clang, the float build, aarch64 under qemu, and the
# sanitizer build (asan: Clang Debug at -O1 with ASan + UBSan), after whose tests every libFuzzer
# target runs for RTIRE_FUZZ_SECONDS (default 60) each (tests/fuzz/run.sh).
# Also checks that GCC and Clang produce the same golden bits (the replay tests compare both
# against the same committed golden files).
# Usage: tools/run-tests.sh [preset ...]   (default: gcc clang float aarch64 asan)
set -euo pipefail
cd "$(dirname "$0")/.."
presets=("$@")
[ ${#presets[@]} -gt 0 ] || presets=(gcc clang float aarch64 asan)
need=host
for p in "${presets[@]}"; do [ "$p" = aarch64 ] && need=all; done
bash tools/setup-debian.sh "$need"
jobs=$(nproc 2>/dev/null || echo 2)
for p in "${presets[@]}"; do
  echo "=== preset $p: configure, build, test"
  cmake --preset "$p" >/dev/null
  cmake --build --preset "$p" -j "$jobs"
  ctest --preset "$p" -j "$jobs"
  if [ "$p" = asan ]; then
    echo "=== preset asan: fuzz targets, ${RTIRE_FUZZ_SECONDS:-60} s each"
    bash tests/fuzz/run.sh "${RTIRE_FUZZ_SECONDS:-60}" build/asan
  fi
done
echo "=== all presets passed: ${presets[*]}"
