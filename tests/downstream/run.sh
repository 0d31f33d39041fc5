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
[ "$soname" = "librtire.so.6" ] || { echo "FAIL: SONAME '$soname', expected librtire.so.6"; exit 1; }
exported=$(nm -D --defined-only "$so" | awk '{print $3}')
foreign=$(grep -v '^rtire_' <<<"$exported" || true)
[ -z "$foreign" ] || { echo "FAIL: librtire.so exports non-rtire_ symbols:"; echo "$foreign"; exit 1; }
echo "librtire.so: SONAME $soname, $(wc -l <<<"$exported") symbols exported, all rtire_*"
for f in include/rtire/rtire.h include/rtire/tire.h include/rtire/law_list.h lib/librtire.a \
         lib/librtire_math.a lib/librtire_laws.a lib/librtire_io.a lib/librtire_roads.a lib/librtire_runtime.a \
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
# Each host places its wheels at the loaded radius of the file's own nominal load: the straight
# run's rows (t = 0.5 s, all four wheels) carry it within 1 %, on the built-in tyre and on
# MFeval's MF 6.2 file (R0 0.37 m, FNOMIN 6752 N: not the built-in's geometry).
check_nominal() {  # label output
  awk -v label="$1" '
    /nominal load F_z/ { for (i = 1; i <= NF; ++i) if ($i == "F_z") nominal = $(i + 1) }
    /carries F_z/ { for (i = 1; i <= NF; ++i) if ($i == "carries") fz[++n] = $(i + 2) }
    /^ *0\.500 / { fz[++n] = $3 }
    END {
      if (nominal <= 0 || n == 0) { print "FAIL: " label ": no nominal load or no F_z printed"; exit 1 }
      worst = 0
      for (k = 1; k <= n; ++k) { e = fz[k] / nominal - 1; if (e < 0) e = -e; if (e > worst) worst = e }
      printf "%s: %d loads within %.2g %% of the nominal %s N\n", label, n, 100 * worst, nominal
      if (worst > 0.01) { print "FAIL: " label ": F_z more than 1 % from the nominal load"; exit 1 }
    }' <<<"$2"
}
check_nominal "c_host builtin:mf61_car" "$(sed -n '/=== c_host (find_package/,/===/p' <<<"$out")"
check_nominal "python builtin:mf61_car" "$(sed -n '/=== python/,$p' <<<"$out")"
mf62="${RTIRE_SHARED_DATA:-$root/../shared/data}/tir/mfeval/MagicFormula62_Parameters.tir"
if [ -f "$mf62" ]; then
  check_nominal "c_host MagicFormula62" "$("$prefix/examples-build/c_host/c_host" "$mf62")"
  check_nominal "cpp_host MagicFormula62" "$("$prefix/examples-build/cpp_host/cpp_host" "$mf62")"
  check_nominal "python MagicFormula62" "$(python3 "$root/examples/python/rtire_sweep.py" --lib "$prefix/lib/librtire.so" \
    --tir "$mf62" --out "$prefix/examples-build/python62")"
elif [ "${CI:-}" = true ]; then
  echo "FAIL: CI=true and $mf62 is missing"; exit 1
else
  echo "downstream: $mf62 not found: the MF 6.2 placement is not checked (set RTIRE_SHARED_DATA)"
fi
echo "downstream: 4 hosts built against the installed package and run"
