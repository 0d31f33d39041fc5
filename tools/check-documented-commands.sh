#!/usr/bin/env bash
# Runs the host commands README.md and docs/ give a new user, as a new user types them, from the
# root of a clean clone with no build directory, so a missing build or install step fails here.
# The order is the cheapest that still shows such a gap: the commands that build least come
# first, and each one finds only what the commands before it built (one fresh build directory,
# build/gcc, shared by all: a fresh directory per command would cost a full build each, and the
# gcc preset of tools/run-tests.sh then reuses this one):
#   1. bash examples/run.sh python-module, python-study   no build directory: run.sh configures
#      the gcc preset itself and builds the Python module alone, installs it, runs it
#   2. the README's and docs/python.md's imports      from the prefix and from the build tree
#   3. bash tools/run-rig.sh                          builds the tool (a build directory exists)
#   4. the tool's documented commands                 report, drive, fit, tir check, export-model
#   5. bash examples/run.sh python, then all          after the rig and the module: everything
#      cmake --install copies must still be built (the FMU, the STI library, librtire.so)
# Not run: the cross and bare-metal presets (CI's own steps), the Dask commands that name a
# cluster (tcp://10.0.0.1), and cmake --install into /opt/rtire (build/install stands for it).
# Usage: tools/check-documented-commands.sh   (CI: tools/run-tests.sh, before the gcc preset)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -e build/gcc ]; then
  echo "check-documented-commands: build/gcc exists: run it from a clean clone" >&2
  exit 1
fi
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
prefix="$PWD/build/install"
run() {  # a documented command, echoed; its output kept in $out/log, shown when it fails
  echo "\$ $*"
  local t0=$SECONDS
  if ! "$@" >"$out/log" 2>&1; then
    tail -n 40 "$out/log"
    echo "check-documented-commands: FAILED: $*" >&2
    exit 1
  fi
  echo "  ok ($((SECONDS - t0)) s)"
}
tool=./build/gcc/tools/rtire
# python3 as the docs mean it: Debian's, where python3-numpy and -distributed install (a pyenv
# shim or virtual environment first on PATH may lack them; examples/run.sh does the same).
py=/usr/bin/python3; [ -x "$py" ] || py=python3

run bash examples/run.sh python-module
run bash examples/run.sh python-study
run env PYTHONPATH="$prefix/lib/python3/dist-packages" "$py" -c "import rtire; print(rtire.__version__)"
run cmake --build --preset gcc --target rtire_python
run env PYTHONPATH=build/gcc/python "$py" -c "import rtire; print(rtire.__version__)"

run bash tools/run-rig.sh
run "$tool" report --tir builtin:mf61_car --tir builtin:harty_car --out "$out/r"
run "$tool" rig --tir builtin:swift_car --scenario ring-modes --out "$out/ring-modes"
run "$tool" rig --tir builtin:swift_car --scenario cleat-drum --out "$out/cleat-drum"
run "$tool" drive --vehicle builtin:small_car --manoeuvre step-steer --out "$out/drive-out"
run "$tool" drive --manoeuvre ride --out "$out/drive-ride"
run "$tool" drive --vehicle builtin:small_car --tyres builtin:swift_car --model two-track --road builtin:cleat_10x50 \
  --contact envelope --speed 10 --duration 0.6 --tyre-dynamics ring --out "$out/drive-ring"
run "$tool" drive --help
run "$tool" fit --model mf61 --data data/fit/mf61_car_sweeps.tdx -o "$out/fit/fit.tir" --report "$out/fit"
run "$tool" tir check "$out/fit/fit.tir"
run "$tool" tir export-model builtin:harty_car -o "$out/harty_car.blob"

run bash examples/run.sh python
run bash examples/run.sh all
echo "check-documented-commands: every documented host command ran ($SECONDS s)"
