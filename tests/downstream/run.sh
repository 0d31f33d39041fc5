#!/usr/bin/env bash
# The downstream test (ctest downstream_install): installs the build into a temporary prefix,
# checks that librtire.so exports only rtire_* symbols, then builds and runs the C and C++
# hosts as separate CMake projects with find_package(rtire), the C host again with pkg-config,
# and the Python ctypes example; each must print its table.
# Usage: tests/downstream/run.sh BUILD_DIR
set -euo pipefail
build="$1"
root="$(cd "$(dirname "$0")/../.." && pwd)"
prefix="$(mktemp -d)"
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null

so="$prefix/lib/librtire.so"
[ -L "$so" ] || { echo "FAIL: $so (the development symlink) not installed"; exit 1; }
soname=$(readelf -d "$so" | sed -n 's/.*SONAME.*\[\(.*\)\].*/\1/p')
[ "$soname" = "librtire.so.2" ] || { echo "FAIL: SONAME '$soname', expected librtire.so.2"; exit 1; }
exported=$(nm -D --defined-only "$so" | awk '{print $3}')
foreign=$(grep -v '^rtire_' <<<"$exported" || true)
[ -z "$foreign" ] || { echo "FAIL: librtire.so exports non-rtire_ symbols:"; echo "$foreign"; exit 1; }
echo "librtire.so: SONAME $soname, $(wc -l <<<"$exported") symbols exported, all rtire_*"
for f in include/rtire/rtire.h include/rtire/tire.h lib/librtire.a lib/librtire_core.a \
         lib/cmake/rtire/rtireConfig.cmake lib/cmake/rtire/rtireConfigVersion.cmake \
         lib/pkgconfig/rtire.pc bin/rtire share/rtire/tyres/mf61_car.tir share/rtire/fmu/rtire_tyre.fmu; do
  [ -e "$prefix/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
"$prefix/bin/rtire" --help >/dev/null

out=$(bash "$root/examples/run.sh" all --build-dir "$build" --prefix "$prefix" --tir "$prefix/share/rtire/tyres/mf61_car.tir")
echo "$out"
for banner in "=== c_host (find_package" "=== cpp_host (find_package" "=== c_host (pkg-config" "=== python"; do
  grep -qF "$banner" <<<"$out" || { echo "FAIL: no output from '$banner'"; exit 1; }
done
# The C and C++ hosts run the same loop: the same table (the libm of the host computes the
# prescribed motion in both, so the forces agree to print precision).
c_table=$(sed -n '/=== c_host (find_package/,/===/p' <<<"$out" | grep -E '^ *[0-9]')
cpp_table=$(sed -n '/=== cpp_host (find_package/,/===/p' <<<"$out" | grep -E '^ *[0-9]')
[ "$(wc -l <<<"$c_table")" -eq 24 ] || { echo "FAIL: c_host printed $(wc -l <<<"$c_table") rows, expected 24"; exit 1; }
[ "$c_table" = "$cpp_table" ] || { echo "FAIL: c_host and cpp_host tables differ"; diff <(echo "$c_table") <(echo "$cpp_table"); exit 1; }
grep -q "wrote .*fy_alpha.csv (363 rows)" <<<"$out" || { echo "FAIL: python sweep CSV"; exit 1; }
echo "downstream: 4 hosts built against the installed package and run"
