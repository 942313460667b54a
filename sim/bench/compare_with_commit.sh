#!/usr/bin/env bash
# Builds cpsdrive-sim-bench of an older commit in a temporary directory (git archive: the working
# tree and its worktrees are not touched) and runs it interleaved with this tree's benchmark, old and
# new alternating (the order flips every round, so that drift of a shared machine's load hits both
# alike), then prints the median CPU time per control step of each and the speed-up old/new.
#
#   sim/bench/compare_with_commit.sh COMMIT [ROUNDS] [FILTER]
#
# COMMIT: any commit-ish with sim/bench (e.g. fbe9d8f, HEAD~3). ROUNDS: default 7. FILTER: a Google
# Benchmark regex, default the single env, the world and the batch of 64 on one thread. The new
# benchmark is build/default/sim/cpsdrive-sim-bench of this tree (built here if missing); override
# with NEW_BENCH=path. Environment: CPSDRIVE_JOBS (build jobs, default 2), MIN_TIME (seconds per
# benchmark per round, default 0.5), KEEP=1 keeps the temporary directory.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
commit="${1:?usage: compare_with_commit.sh COMMIT [ROUNDS] [FILTER]}"
rounds="${2:-7}"
filter="${3:-^(BM_world_step/6|BM_env_step/6|BM_env_batch_step/64(/1)?)\$}"
jobs="${CPSDRIVE_JOBS:-2}"
min_time="${MIN_TIME:-0.5}"
if ! [[ "$rounds" =~ ^[1-9][0-9]*$ ]]; then
  echo "compare_with_commit: ROUNDS must be a positive integer, got '$rounds'" >&2
  exit 2
fi
sha="$(git -C "$root" rev-parse --verify --quiet "$commit^{commit}")" || {
  echo "compare_with_commit: '$commit' is not a commit of $root" >&2
  exit 2
}

tmp="$(mktemp -d "${TMPDIR:-/tmp}/cpsdrive-bench-XXXXXX")"
if [ "${KEEP:-0}" != 1 ]; then trap 'rm -rf "$tmp"' EXIT; fi
mkdir -p "$tmp/src" "$tmp/runs"
git -C "$root" archive "$sha" | tar -x -C "$tmp/src"
echo "building cpsdrive-sim-bench of ${sha:0:12} in $tmp ..." >&2
cmake -S "$tmp/src" -B "$tmp/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >"$tmp/configure.log" 2>&1 || {
  cat "$tmp/configure.log" >&2
  exit 1
}
cmake --build "$tmp/build" -j "$jobs" --target cpsdrive-sim-bench >"$tmp/build.log" 2>&1 || {
  tail -40 "$tmp/build.log" >&2
  exit 1
}
old_bench="$tmp/build/sim/cpsdrive-sim-bench"
new_bench="${NEW_BENCH:-$root/build/default/sim/cpsdrive-sim-bench}"
if [ ! -x "$new_bench" ]; then
  (cd "$root" && scripts/build.sh default cpsdrive-sim-bench) >&2
fi

run() {  # run SIDE ROUND BENCH
  "$3" --benchmark_filter="$filter" --benchmark_min_time="$min_time" --benchmark_format=json \
    >"$tmp/runs/$1-$2.json" 2>/dev/null
}
for ((i = 1; i <= rounds; i++)); do
  echo "round $i/$rounds" >&2
  if ((i % 2)); then run old "$i" "$old_bench"; run new "$i" "$new_bench"
  else run new "$i" "$new_bench"; run old "$i" "$old_bench"; fi
done

cpu="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//')"
echo "old: ${sha:0:12} ($(git -C "$root" log -1 --format=%cs "$sha")), new: $(git -C "$root" rev-parse --short=12 HEAD)$(git -C "$root" diff --quiet HEAD -- sim || echo '+changes')"
echo "cpu: $cpu, $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg), $rounds rounds of ${min_time} s"
python3 "$root/sim/bench/compare_runs.py" "$tmp/runs"
