#!/usr/bin/env bash
# Runs every libFuzzer target of tests/fuzz for SECONDS each (default 60; on 2 cores two at a
# time, so 2 x SECONDS in all), from the asan build
# (ASan + UBSan: a sanitizer finding is a crash). CI (tools/run-tests.sh) calls it after the
# asan preset's tests.
# Usage: tests/fuzz/run.sh [SECONDS] [BUILD_DIR]       (BUILD_DIR default build/asan)
#        RTIRE_FUZZ_RUNS=N tests/fuzz/run.sh S ...    (N inputs per target, or S seconds if sooner;
#                                                      S = 0: no time limit)
#        RTIRE_FUZZ_TARGETS="tir step" ...            (only these targets)
#        RTIRE_FUZZ_JOBS=J ...                        (targets run J at a time; default nproc)
#        RTIRE_FUZZ_TIMEOUT=S ...                     (per-input timeout, s; default 30. It is wall
#                                                      time: raise it for a run under nice on a busy machine)
# Each target starts from its in-tree seed corpus (tests/fuzz/corpus/NAME; fuzz_tir also from
# data/tyres) and grows a work corpus in BUILD_DIR/fuzz/corpus/NAME. A crash, a contract
# violation, a leak, a timeout (30 s per input by default) or running out of memory (2.5 GB) leaves the
# input in BUILD_DIR/fuzz/artifacts/ and fails the script. Every such input, once fixed, goes
# into tests/fuzz/corpus/NAME as a regression input (ctest fuzz_corpus_NAME replays them).
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
build=${2:-build/asan}
runs=${RTIRE_FUZZ_RUNS:-}
out="$build/fuzz"
mkdir -p "$out/artifacts"
targets=(${RTIRE_FUZZ_TARGETS:-tir eval_csv replay_log step crg})
jobs=${RTIRE_FUZZ_JOBS:-$(nproc 2>/dev/null || echo 1)}

# One target; its summary line goes to $out/NAME.result, its output to $out/NAME.log.
run_one() {
  local name=$1
  local bin="$build/tests/fuzz/fuzz_$name" work="$out/corpus/$name" log="$out/$name.log"
  mkdir -p "$work"
  local seeds=(tests/fuzz/corpus/$name)
  local args=(-timeout="${RTIRE_FUZZ_TIMEOUT:-30}" -rss_limit_mb=2560 -print_final_stats=1 -artifact_prefix="$out/artifacts/${name}-")
  case $name in
    tir) seeds+=(data/tyres); args+=(-dict=tests/fuzz/tir.dict -max_len=16384) ;;
    eval_csv) args+=(-dict=tests/fuzz/csv.dict -max_len=4096) ;;
    replay_log) args+=(-dict=tests/fuzz/replay.dict -max_len=16384) ;;
    step) args+=(-max_len=2048) ;;
    crg) args+=(-dict=tests/fuzz/crg.dict -max_len=16384) ;;
  esac
  [ -z "$runs" ] || args+=(-runs="$runs")
  [ "$seconds" -eq 0 ] || args+=(-max_total_time="$seconds")
  local start status execs
  start=$(date +%s)
  if "$bin" "${args[@]}" "$work" "${seeds[@]}" >"$log" 2>&1; then status=ok; else status=FAILED; fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  echo "$status fuzz_$name: $status, ${execs:-?} inputs in $(( $(date +%s) - start )) s, corpus $(ls "$work" | wc -l) (log $log)" >"$out/$name.result"
}

for name in "${targets[@]}"; do
  [ -x "$build/tests/fuzz/fuzz_$name" ] || { echo "fuzz: $build/tests/fuzz/fuzz_$name missing (build the asan preset first)"; exit 2; }
  rm -f "$out/$name.result"
done
# The targets run $jobs at a time (each is single-threaded).
pids=()
for name in "${targets[@]}"; do
  run_one "$name" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$jobs" ]; then
    wait "${pids[0]}" || true
    pids=("${pids[@]:1}")
  fi
done
wait
failed=()
for name in "${targets[@]}"; do
  read -r status line <"$out/$name.result" || { status=FAILED; line="fuzz_$name: no result"; }
  echo "$line"
  if [ "$status" != ok ]; then
    failed+=("$name")
    tail -40 "$out/$name.log"
  fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "fuzz: findings in ${failed[*]}; inputs in $out/artifacts/"
  exit 1
fi
echo "fuzz: all targets clean"
