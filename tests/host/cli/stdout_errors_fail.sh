#!/bin/sh
# A program whose standard output cannot be written (/dev/full, or stdout closed) must fail: exit
# non-zero with "cannot write standard output" on stderr, never print nothing and exit 0 (issue 9).
# Usage: stdout_errors_fail.sh path/to/cpsdrive path/to/cpsdrive-hls-csim path/to/cpsdrive-hls-estimate
set -u
cpsdrive=$1
csim=$2
estimate=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
expect_stdout_failure() {
  for target in full closed; do
    if [ "$target" = full ]; then "$@" > /dev/full 2> "$work/err"; else "$@" >&- 2> "$work/err"; fi
    rc=$?
    if [ "$rc" -eq 0 ] || ! grep -q "cannot write standard output" "$work/err"; then
      echo "stdout_errors_fail: '$*' with stdout $target: exit $rc, stderr: $(cat "$work/err")" >&2
      failures=$((failures + 1))
    fi
  done
}
expect_stdout_failure "$cpsdrive" --help
subs=$("$cpsdrive" --help | awk '/^Subcommands:/ {on = 1; next} on && !NF {on = 0} on {print $1}')
[ "$(echo "$subs" | wc -w)" -ge 8 ] || { echo "stdout_errors_fail: found no subcommand list in --help" >&2; exit 1; }
for sub in $subs; do
  expect_stdout_failure "$cpsdrive" "$sub" --help
done
expect_stdout_failure "$cpsdrive" drive --steps 20 --quiet --out "$work/d.csv"
expect_stdout_failure "$cpsdrive" drive --steps 20 --quiet --json --out "$work/d.csv"
expect_stdout_failure "$cpsdrive" render --steps 20 --every 10 --size 160x120 --quiet --out "$work/frames"
expect_stdout_failure "$cpsdrive" can-encode --message SENSOR_EGO gear=4 speed=30
expect_stdout_failure "$cpsdrive" record --steps 50 --quiet --out "$work/demos.bin"
expect_stdout_failure "$cpsdrive" eval --untrained --episodes 1 --weather clear --max-steps 20 --q-episodes 2 --quiet
expect_stdout_failure "$cpsdrive" train --steps 200 --learning-starts 50 --envs 2 --max-steps 50 --quiet --out "$work/run"
expect_stdout_failure "$csim" --states 20
expect_stdout_failure "$csim" --states 20 --json
expect_stdout_failure "$estimate"
expect_stdout_failure "$estimate" --json
[ "$failures" -eq 0 ] || exit 1
echo "stdout_errors_fail: ok"
