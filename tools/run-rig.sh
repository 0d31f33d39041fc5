#!/usr/bin/env bash
# Sets up (installs missing Debian packages), builds the rtire tool and runs the main job: the
# virtual tyre test rig, every scenario forward and reverse, on the built-in default tyre.
# Extra arguments go to `rtire rig` (e.g. --scenario NAME, --tir FILE, --out DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup-debian.sh host
cmake --preset gcc >/dev/null
cmake --build --preset gcc -j "$(nproc 2>/dev/null || echo 2)" --target rtire
exec ./build/gcc/tools/rtire rig --out rig-out "$@"
