#!/usr/bin/env bash
# Runs an embedding example against an installed rtire, in one command:
#   bash examples/run.sh c_host | cpp_host | python | pkg-config | all | python-module | python-study
# It builds rtire (gcc preset) if needed, installs it into PREFIX (default build/install), then
# configures and builds the example as a separate CMake project with find_package(rtire)
# (pkg-config: the C host compiled with `cc $(pkg-config --cflags --libs rtire)`), and runs it.
# python-module / python-study: the Python module rtire (docs/python.md) installed into PREFIX,
# imported from there: curves.py, and small_study.toml on a LocalCluster and serially, compared.
# Options: --build-dir DIR (default build/gcc), --prefix DIR, --tir FILE|builtin:NAME.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
what="${1:-all}"; shift || true
build="$root/build/gcc"; prefix="$root/build/install"; tir="builtin:mf61_car"
while [ $# -gt 0 ]; do
  case "$1" in
    --build-dir) build="$2"; shift 2 ;;
    --prefix) prefix="$2"; shift 2 ;;
    --tir) tir="$2"; shift 2 ;;
    *) echo "examples/run.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
case "$what" in c_host|cpp_host|python|pkg-config|all|python-module|python-study) ;; *) echo "examples/run.sh: unknown example $what" >&2; exit 2 ;; esac

if [ ! -f "$build/CMakeCache.txt" ]; then
  bash "$root/tools/setup-debian.sh" host
  (cd "$root" && cmake --preset gcc >/dev/null)
fi
case "$what" in
  python-module|python-study)
    cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" --target rtire_python rtire_python_package >/dev/null
    cmake --install "$build" --prefix "$prefix" --component python >/dev/null ;;
  *)
    cmake --build "$build" -j "$(nproc 2>/dev/null || echo 2)" --target rtire_installed >/dev/null
    cmake --install "$build" --prefix "$prefix" >/dev/null ;;
esac
work="$prefix/examples-build"
export LD_LIBRARY_PATH="$prefix/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"

cmake_example() {  # name
  cmake -S "$here/$1" -B "$work/$1" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build "$work/$1" >/dev/null
  echo "=== $1 (find_package(rtire))"
  "$work/$1/$1" "$tir"
}
pkgconfig_example() {
  mkdir -p "$work/pkg-config"
  # shellcheck disable=SC2046
  cc -std=c99 -Wall -Wextra -pedantic -Werror "$here/c_host/main.c" -o "$work/pkg-config/c_host" \
    $(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs rtire) -lm
  echo "=== c_host (pkg-config --cflags --libs rtire)"
  "$work/pkg-config/c_host" "$tir"
}
python_example() {
  echo "=== python (ctypes over librtire.so)"
  python3 "$here/python/rtire_sweep.py" --lib "$prefix/lib/librtire.so" --tir "$tir" --out "$work/python"
}

python_module_env() {  # Debian's interpreter (where python3-numpy and -distributed are), the installed package
  export PYTHONPATH="$prefix/lib/python3/dist-packages${PYTHONPATH:+:$PYTHONPATH}"
  py=/usr/bin/python3; [ -x "$py" ] || py=python3
  echo "=== rtire $("$py" -c 'import rtire; print(rtire.__version__, "from", rtire.__file__)')"
}
python_module_example() {
  python_module_env
  "$py" "$here/python/curves.py" --tir "$tir" --out "$work/python-module"
}
python_study_example() {
  python_module_env
  "$py" -m rtire.study "$here/python/small_study.toml" --out "$work/study"
  "$py" -m rtire.study "$here/python/small_study.toml" --out "$work/study-serial" --serial
  cmp "$work/study/summary.csv" "$work/study-serial/summary.csv"
  echo "the LocalCluster's summary.csv equals the serial run's, byte for byte"
}

case "$what" in
  python-module) python_module_example ;;
  python-study) python_study_example ;;
  c_host|cpp_host) cmake_example "$what" ;;
  pkg-config) pkgconfig_example ;;
  python) python_example ;;
  all) cmake_example c_host; cmake_example cpp_host; pkgconfig_example; python_example ;;
esac
