#!/usr/bin/env bash
# Runs the libFuzzer targets (docs/fuzzing.md): each for --time seconds (default 60), --jobs at a
# time (default 2), on its seed corpus tests/fuzz/corpus/<name>/ (read only: what libFuzzer finds
# goes to the work folder). Without --bin it first builds them with clang in build-fuzz/
# ($PBS_FUZZ_BUILD_DIR). Prints one Markdown table row per target (runs, exec/s, coverage,
# corpus) and exits non-zero when any target found a crash, a hang, a leak or a sanitizer report
# (the input is kept in WORK/<name>/artifacts/).
#
#   scripts/fuzz.sh                      every target, a minute each
#   scripts/fuzz.sh --time 5 json        one target, five seconds
#   scripts/fuzz.sh --bin build/fuzz/bin --work build/fuzz-runs --time 3 log_reader   (CTest)
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
time_s=60
jobs=2
bin=""
work=""
targets=()
while (($#)); do
  case "$1" in
    --time) time_s=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --bin) bin=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    -*) echo "fuzz.sh: unknown flag $1 (see --help)" >&2; exit 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
if [ -z "$bin" ]; then
  build=${PBS_FUZZ_BUILD_DIR:-$root/build-fuzz}
  if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DPBS_BUILD_FUZZERS=ON -DPBS_BUILD_TESTS=OFF -DPBS_BUILD_BENCH=OFF >/dev/null || exit 2
  fi
  cmake --build "$build" -j"$(nproc)" --target pbs_fuzzers >/dev/null || exit 2
  bin=$build/bin
fi
work=${work:-$(dirname "$bin")/fuzz-runs}
if ((${#targets[@]} == 0)); then
  for f in "$bin"/fuzz_*; do targets+=("$(basename "$f" | sed 's/^fuzz_//')"); done
fi
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}

# One target: prints its table row; its status is libFuzzer's.
run_one() {
  local name=$1 out=$work/$1
  local exe=$bin/fuzz_$name corpus=$root/tests/fuzz/corpus/$name
  if [ ! -x "$exe" ]; then
    echo "fuzz.sh: no target fuzz_$name in $bin" >&2
    return 2
  fi
  rm -rf "$out"
  mkdir -p "$out/new" "$out/artifacts"
  local dirs=("$out/new")
  [ -d "$corpus" ] && dirs+=("$corpus")
  "$exe" -max_total_time="$time_s" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$out/artifacts/" "${dirs[@]}" >"$out/log.txt" 2>&1
  local status=$?
  local runs rate cov corp
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/log.txt" | tail -1)
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$out/log.txt" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$out/log.txt" | tail -1 | cut -d' ' -f2)
  corp=$(grep -o 'corp: [0-9]*' "$out/log.txt" | tail -1 | cut -d' ' -f2)
  local verdict="ok"
  [ "$status" -ne 0 ] && verdict="FAILED ($status)"
  printf '| fuzz_%s | %s | %s | %s | %s | %s |\n' "$name" "${runs:--}" "${rate:--}" "${cov:--}" \
    "${corp:--}" "$verdict"
  if [ "$status" -ne 0 ]; then
    echo "fuzz.sh: fuzz_$name failed; the end of $out/log.txt:" >&2
    tail -40 "$out/log.txt" >&2
    ls "$out/artifacts" >&2
  fi
  return "$status"
}

echo "| target | runs | exec/s | coverage (edges) | corpus | result |"
echo "| --- | --- | --- | --- | --- | --- |"
failed=0
running=0
for t in "${targets[@]}"; do
  run_one "$t" &
  running=$((running + 1))
  if ((running >= jobs)); then
    wait -n || failed=1
    running=$((running - 1))
  fi
done
while ((running > 0)); do
  wait -n || failed=1
  running=$((running - 1))
done
exit $failed
