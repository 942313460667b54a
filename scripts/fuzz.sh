#!/usr/bin/env bash
# The fuzz stage (docs/fuzzing.md): builds the libFuzzer targets of tests/fuzz with clang in
# build/fuzz, replays every committed regression input, then fuzzes each target for a bounded time,
# two at a time (the 2-core CI machine), starting from a temporary copy of its seed corpus so the
# tree stays clean. Non-zero when any target crashes or a property fails; the crash input is kept
# under build/fuzz/crashes/<target>/ (commit it to tests/fuzz/regressions/<target>/ with the fix).
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET]   (default 10: the CI budget; longer on request, e.g. 600)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-10}"
case "$seconds" in ''|*[!0-9]*) echo "fuzz: SECONDS_PER_TARGET must be a whole number" >&2; exit 2;; esac
targets=(fuzz_scr_init fuzz_scr_controls fuzz_candump_line fuzz_track_text fuzz_can_rx fuzz_weight_image fuzz_rl_states
         fuzz_ecu_frames fuzz_telemetry fuzz_elf_image)
build=build/fuzz

echo "=== fuzz: build (clang, libFuzzer + ASan + UBSan) in $build"
cmake -S . -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCPSDRIVE_FUZZ=ON -DCPSDRIVE_BUILD_TESTS=OFF -DCPSDRIVE_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$build" --target "${targets[@]}"

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
work="$build/run"
rm -rf "$work"
mkdir -p "$work"

echo "=== fuzz: replay the regression inputs"
for t in "${targets[@]}"; do
  reg="tests/fuzz/regressions/$t"
  if [ -d "$reg" ] && [ -n "$(ls -A "$reg")" ]; then
    "$build/tests/fuzz/$t" -runs=0 "$reg"/* >"$work/$t.replay.log" 2>&1 ||
      { cat "$work/$t.replay.log"; echo "fuzz: $t fails on a regression input" >&2; exit 1; }
    echo "fuzz: $t: $(ls "$reg" | wc -l) regression inputs pass"
  fi
done

# One target: fuzz a temporary copy of its corpus for $seconds seconds; a summary line at the end.
run_one() {
  local t="$1" corpus="$work/$t.corpus" crashes="$build/crashes/$t"
  mkdir -p "$corpus" "$crashes"
  cp tests/fuzz/corpus/"$t"/* "$corpus"/
  local start rc=0
  start=$(date +%s)
  "$build/tests/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=1024 -print_final_stats=1 \
    -artifact_prefix="$crashes/" "$corpus" >"$work/$t.log" 2>&1 || rc=$?
  local execs
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$t.log" | tail -1)
  printf 'fuzz: %-18s %10s execs  corpus %4d -> %4d files  %3d s  %s\n' "$t" "${execs:-?}" \
    "$(ls tests/fuzz/corpus/"$t" | wc -l)" "$(ls "$corpus" | wc -l)" "$(( $(date +%s) - start ))" \
    "$([ "$rc" -eq 0 ] && echo ok || echo "FAILED (exit $rc)")" >"$work/$t.summary"
  return "$rc"
}

echo "=== fuzz: $seconds s per target, 2 at a time"
failed=()
for ((i = 0; i < ${#targets[@]}; i += 2)); do
  pids=()
  for t in "${targets[@]:i:2}"; do
    run_one "$t" & pids+=("$!")
  done
  j=0
  for t in "${targets[@]:i:2}"; do
    if ! wait "${pids[$j]}"; then failed+=("$t"); fi
    cat "$work/$t.summary"
    j=$((j + 1))
  done
done

if [ ${#failed[@]} -gt 0 ]; then
  for t in "${failed[@]}"; do
    echo "--- fuzz: $t (last lines of $work/$t.log)"
    tail -n 40 "$work/$t.log"
    echo "fuzz: $t crash input(s): $(ls "$build/crashes/$t")"
  done
  echo "fuzz: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "=== fuzz: all ${#targets[@]} targets ran $seconds s without a finding"
