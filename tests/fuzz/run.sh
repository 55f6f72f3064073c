#!/usr/bin/env bash
# Builds the libFuzzer harnesses (clang++, ASan + UBSan) and runs each for SECONDS (default 30)
# on its committed seed corpus. Exits non-zero if any target crashes; the crashing input is in
# BUILD/fuzz-work/TARGET/crashes/. Environment: FUZZ_BUILD_DIR (default build-fuzz),
# FUZZ_TARGETS (default: all five), FUZZ_JOBS (build parallelism, default 2).
set -euo pipefail
seconds=${1:-30}
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${FUZZ_BUILD_DIR:-$root/build-fuzz}
targets=${FUZZ_TARGETS:-scene sweep run_file run_values checkpoint}

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DAMOEBA_FUZZ=ON \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
  -DAMOEBA_BUILD_TESTS=OFF -DAMOEBA_BUILD_BENCH=OFF >/dev/null
names=()
for t in $targets; do names+=("fuzz_$t"); done
cmake --build "$build" -j"${FUZZ_JOBS:-2}" --target "${names[@]}" >/dev/null

# HDF5 sizes some buffers from on-disk lengths: an absurd one must fail as glibc's malloc does
# (NULL, which HDF5 reports as an error), not as an ASan report.
export ASAN_OPTIONS="allocator_may_return_null=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export LSAN_OPTIONS="suppressions=$root/tests/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
status=0
for t in $targets; do
  work=$build/fuzz-work/$t
  mkdir -p "$work/corpus" "$work/crashes"
  dict=()
  case $t in scene | sweep) dict=(-dict="$root/tests/fuzz/json.dict") ;; esac
  # New inputs go to the work corpus; the committed seeds stay as they are.
  if "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 \
       -print_final_stats=1 -artifact_prefix="$work/crashes/" "${dict[@]}" \
       "$work/corpus" "$root/tests/fuzz/corpus/$t" >"$work/log.txt" 2>&1; then
    result=ok
  else
    result="CRASH (see $work/log.txt)"
    status=1
  fi
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/log.txt" | grep -o '[0-9]*$' || true)
  echo "fuzz_$t: ${seconds} s, ${execs:-?} executions: $result"
done
exit $status
