#!/usr/bin/env bash
# Fuzzes the five YAML loaders and the sweep's study loader with libFuzzer (tests/fuzz/):
# builds the harnesses in BUILD (configured with clang 14 unless it is a fuzzer tree already),
# runs each for SECONDS_PER_TARGET (default 60) and fails on any crash, sanitizer report, leak or
# timeout, printing the input that triggered it.
#   tools/fuzz.sh [SECONDS_PER_TARGET]      env: BUILD (build-fuzz), JOBS (1), TARGETS
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
seconds=${1:-60}
build=${BUILD:-build-fuzz}
jobs=${JOBS:-1}
targets=${TARGETS:-"model scenario cwu catalogue choose study"}

# A tree configured with the fuzzers on (e.g. `make asan`'s, which also builds the test suite) is
# used as it is; any other is configured here with clang 14, without the tests.
if ! grep -qs '^CDPR_BUILD_FUZZERS:BOOL=ON' "$build/CMakeCache.txt"; then
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Fuzz \
    -DCMAKE_CXX_FLAGS_FUZZ=-O1 -DCDPR_BUILD_FUZZERS=ON -DCDPR_BUILD_TESTS=OFF >/dev/null
fi
# shellcheck disable=SC2086
cmake --build "$build" -j "$jobs" --target $(printf 'fuzz_%s ' $targets)

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for t in $targets; do
  dir=$build/fuzz
  corpus=$dir/corpus/$t            # grows across runs; the seeds stay as copied
  artifacts=$dir/artifacts/$t/
  log=$dir/$t.log
  mkdir -p "$corpus" "$artifacts"
  echo "== fuzz_$t: ${seconds}s"
  rc=0
  # stdin from /dev/null: a fuzzed path such as /dev/stdin must not wait for a terminal
  "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
    -dict=tests/fuzz/yaml.dict -artifact_prefix="$artifacts" -print_final_stats=1 \
    "$corpus" "$dir/seeds/$t" </dev/null >"$log" 2>&1 || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  echo "   runs ${runs:-?}, ${speed:-?} execs/s, corpus $(find "$corpus" -type f | wc -l) files"
  if [ "$rc" -ne 0 ]; then
    status=1
    echo "   FAILED (exit $rc); log: $log"
    grep -E '^==[0-9]+==ERROR|SUMMARY|contract violation|runtime error|Test unit written' "$log" |
      head -20 | sed 's/^/   /'
  fi
done
[ "$status" -eq 0 ] && echo "fuzz: no crash, leak or timeout in $targets"
exit "$status"
