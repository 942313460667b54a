#!/usr/bin/env bash
# Runs inside the UML guest (scripts/uml/run-in-uml.sh): proves vcan0 is a real, raised vcan
# interface and that can-utils see exactly the frames sent on it, classic and CAN FD.
set -euo pipefail
dev=${1:-vcan0}

fail() { echo "vcan_smoke: FAIL: $*" >&2; exit 1; }
. "$(dirname "$0")/wait_lib.sh"

details=$(ip -details link show "$dev") || fail "no interface $dev"
grep -qw vcan <<<"$details" || fail "$dev is not a vcan interface: $details"
grep -qE '<([A-Z_]+,)*UP[,>]' <<<"$details" || fail "$dev is not UP: $details"

# CAN FD needs MTU 72 (CANFD_MTU); vcan refuses an MTU change while it is up.
ip link set "$dev" down
ip link set "$dev" mtu 72
ip link set "$dev" up
ip link show "$dev" | grep -q 'mtu 72' || fail "$dev did not take MTU 72"

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
log=$work/candump.log

# candump's socket must be bound before anything is sent (frames sent before that are lost).
start_candump "$log" -L -n 3 "$dev"
dump_pid=$candump_pid

sent=(
  "123#DEADBEEF"                                          # classic, standard id
  "1F334455#1122334455667788"                             # classic, extended id, 8 bytes
  "456##100112233445566778899AABB"                        # CAN FD (flags 1 = BRS), 12 bytes
)
for frame in "${sent[@]}"; do cansend "$dev" "$frame"; done

# candump exits by itself after 3 frames; the bounded wait turns a lost frame into a failure.
candump_running() { kill -0 "$dump_pid" 2>/dev/null; }
candump_done() { ! candump_running; }
if ! (wait_for "candump did not see 3 frames" candump_done) 2>/dev/null; then
  kill "$dump_pid"
  fail "candump did not see 3 frames; it logged: $(cat "$log")"
fi
wait "$dump_pid" || fail "candump failed"

# -L lines are "(timestamp) dev frame" in cansend's syntax (upper-case hex, FD frames as
# id##<flags><data>). The FD frame comes back with flags 5, not 1: the kernel (6.1 here)
# marks every CAN FD frame with CANFD_FDF (0x04) in addition to the BRS (0x01) we sent.
expected="$dev 123#DEADBEEF
$dev 1F334455#1122334455667788
$dev 456##500112233445566778899AABB"
got=$(awk '{print $2, $3}' "$log")
if [ "$got" != "$expected" ]; then
  fail "candump log differs; expected:
$expected
got:
$(cat "$log")"
fi
echo "vcan_smoke: OK: $dev is vcan, UP, MTU 72; 3 frames (classic, extended, FD) round-tripped"
