#!/bin/sh
# Runs inside User-Mode Linux with vcan0 up: `cpsdrive can-dump` and `cpsdrive can-replay` against
# can-utils, both ways. can-utils writes frames that cpsdrive records; cpsdrive replays a log that
# candump records; canplayer replays cpsdrive's log. Every frame column must match exactly.
# Usage: can_utils_interop.sh path/to/cpsdrive
set -eu
cpsdrive=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "can_utils_interop: $*" >&2; exit 1; }
. "$(dirname "$0")/../../uml/wait_lib.sh"
frames() { awk '{print $2, $3}' "$1"; }  # interface and frame, without the timestamps
# Starts can-dump in the background (pid in $dump) and waits until it says its socket is bound.
start_dump() {
  "$cpsdrive" can-dump --interface vcan0 --count 4 --out "$1" 2> "$1.err" &
  dump=$!
  wait_for_line "$1.err" "can-dump: recording vcan0" "can-dump did not start"
}

# 1. cansend -> cpsdrive can-dump
start_dump "$work/ours.log"
cansend vcan0 123#DEADBEEF
cansend vcan0 1ABCDEF0#00.11
cansend vcan0 7FF#R
cansend vcan0 010#
wait "$dump" || fail "can-dump exited with $?"
printf '%s\n' "vcan0 123#DEADBEEF" "vcan0 1ABCDEF0#0011" "vcan0 7FF#R" "vcan0 010#" > "$work/expected"
frames "$work/ours.log" > "$work/ours.frames"
cmp -s "$work/ours.frames" "$work/expected" || { cat "$work/ours.log"; fail "can-dump recorded something else than cansend sent"; }

# 2. cpsdrive can-replay -> candump -L
start_candump "$work/theirs.log" -L -n 4 vcan0
cd_pid=$candump_pid
"$cpsdrive" can-replay --interface vcan0 --log "$work/ours.log" --speed 0 2>/dev/null
wait "$cd_pid" || fail "candump exited with $?"
frames "$work/theirs.log" > "$work/theirs.frames"
cmp -s "$work/theirs.frames" "$work/expected" || { cat "$work/theirs.log"; fail "candump saw something else than can-replay sent"; }

# 3. canplayer (replaying cpsdrive's log) -> cpsdrive can-dump
start_dump "$work/again.log"
canplayer -I "$work/ours.log"
wait "$dump" || fail "can-dump exited with $?"
frames "$work/again.log" > "$work/again.frames"
cmp -s "$work/again.frames" "$work/expected" || { cat "$work/again.log"; fail "canplayer and can-dump disagree"; }

# 4. a malformed log is refused with the line named
printf '(0000000001.000000) vcan0 123#01\n(oops) vcan0 123#01\n' > "$work/bad.log"
if "$cpsdrive" can-replay --interface vcan0 --log "$work/bad.log" 2> "$work/err"; then fail "a bad log was accepted"; fi
grep -q "bad.log:2: expected '(seconds.microseconds)'\|bad.log:2: timestamp" "$work/err" || { cat "$work/err"; fail "the error does not name line 2"; }
echo "can_utils_interop: ok"
