#!/usr/bin/env bash
# Builds the libFuzzer harness of the set (fuzz/set_fuzzer.cpp) with clang++-14 under ASan and
# UBSan in build/fuzz, replays fuzz/regressions, and fuzzes for a bounded time from the committed
# corpus fuzz/corpus (new inputs go to build/fuzz/work, never into the corpus). Fails on a crash,
# a sanitizer report, a broken invariant or a hang (-timeout=5), leaving the input in
# build/fuzz/artifacts/. Prints the executions, their rate, the time and the coverage.
#   FUZZ_SECONDS  total time (default 90)
#   FUZZ_JOBS     parallel fuzzing processes, 1 or 2 (default 1; libFuzzer's -fork)
#   CXX           the compiler (default clang++-14)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
seconds=${FUZZ_SECONDS:-90}
jobs=${FUZZ_JOBS:-1}
[ "$jobs" -ge 1 ] && [ "$jobs" -le 2 ] || { echo "fuzz: FUZZ_JOBS must be 1 or 2" >&2; exit 2; }
build=build/fuzz

cmake -S . -B "$build" -DCMAKE_CXX_COMPILER="${CXX:-clang++-14}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DPOINTMASS_BUILD_FUZZERS=ON -DPOINTMASS_BUILD_TESTS=OFF -DPOINTMASS_BUILD_EXAMPLES=OFF \
  -DPOINTMASS_BUILD_BENCHMARKS=OFF -DPOINTMASS_INSTALL=OFF >/dev/null
cmake --build "$build" --target set_fuzzer -j"$(nproc)"

mkdir -p "$build/work" "$build/artifacts"
fuzzer="$build/fuzz/set_fuzzer"

# The inputs that once broke the oracle, each on its own under libFuzzer (its timeout too).
regressions=0
mapfile -t kept < <(find fuzz/regressions -type f 2>/dev/null | sort)
if [ ${#kept[@]} -gt 0 ]; then
  if "$fuzzer" -timeout=5 -rss_limit_mb=2048 "${kept[@]}" >"$build/regressions.log" 2>&1; then
    echo "fuzz: ${#kept[@]} regression inputs pass"
  else
    regressions=1
    echo "fuzz: a regression input fails (fuzz/regressions, $build/regressions.log):" >&2
    grep -E 'Running:|invariant violated|ERROR: |SUMMARY' "$build/regressions.log" | tail -n 4 >&2
  fi
fi

log="$build/fuzz.log"
args=(-max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 -print_final_stats=1
      -artifact_prefix="$build/artifacts/")
[ "$jobs" -gt 1 ] && args+=(-fork="$jobs")
start=$SECONDS
status=0
"$fuzzer" "${args[@]}" "$build/work" fuzz/corpus >"$log" 2>&1 || status=$?
elapsed=$((SECONDS - start))

# The last status line of libFuzzer ("#N ... cov: C ft: F ... exec/s: R").
last=$(grep -E '^#[0-9]+' "$log" | tail -n 1 || true)
runs=$(sed -nE 's/^stat::number_of_executed_units: *([0-9]+)/\1/p' "$log" | tail -n 1)
[ -n "$runs" ] || runs=$(sed -nE 's/^#([0-9]+).*/\1/p' <<<"$last")
rate=$(sed -nE 's/^stat::average_exec_per_sec: *([0-9]+)/\1/p' "$log" | tail -n 1)
[ -n "$rate" ] || { [ -n "$runs" ] && [ "$elapsed" -gt 0 ] && rate=$((runs / elapsed)); } || true
cov=$(sed -nE 's/.*cov: ([0-9]+) ft: ([0-9]+).*/cov \1, ft \2/p' <<<"$last")
echo "fuzz: ${runs:-?} executions in ${elapsed} s (${rate:-?} exec/s, $jobs job(s)), ${cov:-no coverage line}"

if [ "$status" -ne 0 ] || grep -qE 'ERROR: (libFuzzer|AddressSanitizer|UndefinedBehaviorSanitizer)|runtime error:|invariant violated' "$log"; then
  echo "fuzz: FAILED (exit $status); the report:" >&2
  grep -E -A40 'invariant violated|ERROR: |runtime error:' "$log" | head -n 80 >&2 || tail -n 40 "$log" >&2
  ls -1 "$build"/artifacts/ >&2 || true
  echo "fuzz: replay an input with $fuzzer FILE (POINTMASS_FUZZ_TRACE=1 traces the calls)" >&2
  exit 1
fi
[ "$regressions" -eq 0 ] || exit 1
echo "fuzz: no crash, no sanitizer report, no broken invariant, no hang"
