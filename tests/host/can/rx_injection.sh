#!/bin/sh
# Runs inside User-Mode Linux with vcan0 up: frames injected with can-utils' cansend (valid, repeated
# = stale counter, next counter, bad CRC, wrong length, unknown id, counter jump) must get exactly the
# specified verdict from the project's receiver (`cpsdrive can-monitor`: fw::message_rx_check).
# Usage: rx_injection.sh path/to/cpsdrive
set -eu
cpsdrive=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "rx_injection: $*" >&2; exit 1; }
. "$(dirname "$0")/../../uml/wait_lib.sh"

ego() { "$cpsdrive" can-encode --message SENSOR_EGO gear=4 speed=30 lateral_offset=-0.25 "alive_counter=$1"; }
valid0=$(ego 0)
valid1=$(ego 1)
valid9=$(ego 9)
id=${valid1%%#*}
data=${valid1#*#}
crc=$(printf '%s' "$data" | cut -c1-2)
rest=$(printf '%s' "$data" | cut -c3-)
bad_crc="$id#$(printf '%02X' $((0x$crc ^ 0x5A)))$rest"
seven_bytes="$id#$(printf '%s' "$data" | cut -c1-14)"
unknown="7AB#0011223344556677"

"$cpsdrive" can-monitor --interface vcan0 --count 7 --max-delta 2 > "$work/verdicts" 2> "$work/monitor.err" &
monitor=$!
wait_for_line "$work/monitor.err" "listening on vcan0" "can-monitor did not start"
for f in "$valid0" "$valid0" "$valid1" "$bad_crc" "$seven_bytes" "$unknown" "$valid9"; do
  cansend vcan0 "$f"
done
wait "$monitor" || fail "can-monitor exited with $?"

cut -d' ' -f1-4 "$work/verdicts" > "$work/got"
cat > "$work/expected" <<'END'
110 SENSOR_EGO accepted e2e=INITIAL
110 SENSOR_EGO e2e_rejected e2e=REPEATED
110 SENSOR_EGO accepted e2e=OK
110 SENSOR_EGO e2e_rejected e2e=WRONG_CRC
110 SENSOR_EGO wrong_dlc dlc=7
7AB - unknown_id
110 SENSOR_EGO e2e_rejected e2e=WRONG_SEQUENCE
END
if ! cmp -s "$work/got" "$work/expected"; then
  echo "--- verdicts"; cat "$work/verdicts"; echo "--- expected"; cat "$work/expected"
  fail "the receiver's verdicts differ from the specification"
fi
# An accepted frame carries its decoded physical values.
grep -q "^110 SENSOR_EGO accepted e2e=INITIAL crc=[0-9]* alive_counter=0 gear=4 speed=30 brake=0 lateral_offset=-0.25 heading_error=0$" \
  "$work/verdicts" || { cat "$work/verdicts"; fail "decoded values differ"; }
echo "rx_injection: ok"
