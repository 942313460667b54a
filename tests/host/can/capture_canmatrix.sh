#!/bin/sh
# Runs inside User-Mode Linux with vcan0 up: frames the project encodes (can_encode_examples: every
# message of the set with known physical values) are sent by the project (`cpsdrive can-replay`,
# SocketCAN through Boost.Asio), captured by can-utils' candump -L, and the captured bytes are decoded
# with Debian's canmatrix from the project's DBC (tests/firmware/can/check_with_canmatrix.py): every physical
# value must come back within half a resolution step.
# Usage: capture_canmatrix.sh path/to/cpsdrive path/to/can_encode_examples path/to/cpsdrive.dbc path/to/check_with_canmatrix.py
set -eu
cpsdrive=$1
examples=$2
dbc=$3
checker=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "capture_canmatrix: $*" >&2; exit 1; }
. "$(dirname "$0")/../../uml/wait_lib.sh"

"$examples" > "$work/examples"
count=$(wc -l < "$work/examples")
[ "$count" -gt 0 ] || fail "no examples"
# A candump -L log of the example frames, for the project's sender to replay.
awk '{printf "(0000000001.%06d) vcan0 %s\n", NR, $1}' "$work/examples" > "$work/to_send.log"

start_candump "$work/captured.log" -L -n "$count" vcan0
capture=$candump_pid
"$cpsdrive" can-replay --interface vcan0 --log "$work/to_send.log" --speed 0 2>/dev/null
wait "$capture" || fail "candump exited with $?"

# The captured frames (third column) with the values they were encoded from.
awk '{print $3}' "$work/captured.log" > "$work/captured_frames"
[ "$(wc -l < "$work/captured_frames")" -eq "$count" ] || fail "captured $(wc -l < "$work/captured_frames") of $count frames"
cut -d' ' -f2- "$work/examples" | paste -d' ' "$work/captured_frames" - > "$work/captured_with_values"
/usr/bin/python3 "$checker" "$dbc" cat "$work/captured_with_values"
echo "capture_canmatrix: ok ($count frames)"
