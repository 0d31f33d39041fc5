# Sourced by the callgrind scripts (instructions.sh, hil_instructions.sh, fmu_instructions.sh):
# without valgrind, exit 1 under CI=true (a guard must not vanish in CI), else 77 (ctest's skip,
# SKIP_RETURN_CODE in bench/CMakeLists.txt) with the reason.
if ! command -v valgrind >/dev/null; then
  if [ "${CI:-}" = true ]; then
    echo "FAIL: valgrind not installed and CI=true: the instruction guard must run in CI" >&2
    exit 1
  fi
  echo "SKIP: valgrind not installed (apt-get install valgrind): instruction counts not checked" >&2
  exit 77
fi
