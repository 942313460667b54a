#!/usr/bin/env bash
# Inside the UML guest (vcan0 up, tests/host/hil/CMakeLists.txt): faults on the real vcan path.
#  1. the ECU killed (SIGKILL) mid-run: the host's fail-safe from then on, the downtime reported, the
#     bus log complete (canmatrix), the killed ECU's UART log readable to its last whole record;
#  2. frames injected by can-utils during a --realtime run: random-payload SENSOR_EGO and ACTUATION
#     frames (cangen), a short ACTUATION and a replayed one (cansend): counted by kind, no collision;
#  3. the ECU's reset switch pressed mid-run (SIGUSR1): two boots, and it drives on;
#  4. host and ECU on two buses joined by can-utils' gateway (cangw, kernel module can-gw): the route
#     to the ECU deleted for 300 ms drops every host frame: both sides' fail-safe, then recovery;
#  5. cpsdrive-ecu alone, driven by its stdin commands (reset, status, quit).
# Usage: hil_faults_in_uml.sh CPSDRIVE PYTHON DBC CHECKER
set -euo pipefail
cpsdrive=$1 py=$2 dbc=$3 check=$4
mkdir -p hil-faults && cd hil-faults

echo "--- 1. the ECU killed before step 300"
"$cpsdrive" hil --inside-uml --quiet --max-steps 600 --seed-base 78 --kill-ecu-at-step 300 \
  --actions-csv kill.csv --json-file kill.json --log kill-bus.log --uart-log kill-uart.log --ecu-stats kill-ecu.json
"$py" "$check" kill kill.json kill.csv 300
"$py" "$check" canmatrix "$dbc" kill-bus.log kill.csv kill.json
"$cpsdrive" monitor --input kill-uart.log --quiet --json > kill-monitor.json
"$py" "$check" monitor kill-monitor.json

echo "--- 2. can-utils inject frames during a real-time run"
"$cpsdrive" hil --inside-uml --quiet --realtime --max-steps 500 --seed-base 79 \
  --actions-csv inject.csv --json-file inject.json --log inject-bus.log --uart-log inject-uart.log \
  --ecu-stats inject-ecu.json &
run=$!
sleep 2
cangen vcan0 -I 110 -L 8 -D r -g 20 -n 100  # SENSOR_EGO, random payload: the ECU's E2E check
cangen vcan0 -I 100 -L 8 -D r -g 20 -n 50   # ACTUATION, random payload: the host's E2E check
cansend vcan0 100#0011223344                 # ACTUATION with 5 bytes: wrong length
last=$(grep -m1 -o ' 100#[0-9A-F]*' inject-bus.log | tail -1 | tr -d ' ')
cansend vcan0 "$last"                        # an old ACTUATION again: repeated / out of sequence
wait "$run"
"$py" "$check" inject inject.json inject-ecu.json

echo "--- 3. the ECU's reset switch before step 300"
"$cpsdrive" hil --inside-uml --quiet --max-steps 800 --seed-base 80 --reset-ecu-at-step 300 \
  --actions-csv reset.csv --json-file reset.json --log reset-bus.log --uart-log reset-uart.log --ecu-stats reset-ecu.json
"$py" "$check" reset reset.json reset.csv 300

echo "--- 4. cangw drops the host's frames for 300 ms"
insmod "/usr/lib/uml/modules/$(uname -r)/kernel/net/can/can-gw.ko" 2>/dev/null || true
ip link add dev vcan1 type vcan 2>/dev/null || true
ip link set up vcan1
cangw -F
cangw -A -s vcan0 -d vcan1 -e
cangw -A -s vcan1 -d vcan0 -e
"$cpsdrive" hil --inside-uml --quiet --realtime --max-steps 400 --seed-base 81 --ecu-interface vcan1 \
  --actions-csv drop.csv --json-file drop.json --log drop-bus.log --uart-log drop-uart.log --ecu-stats drop-ecu.json &
run=$!
sleep 3
cangw -D -s vcan0 -d vcan1 -e
sleep 0.3
cangw -A -s vcan0 -d vcan1 -e
wait "$run"
cangw -F
"$py" "$check" drop drop.json drop-ecu.json drop.csv

echo "--- 5. cpsdrive-ecu on its own: the stdin commands reset and quit"
{ sleep 1; echo reset; sleep 1; echo status; echo quit; } |
  "$(dirname "$cpsdrive")/cpsdrive-ecu" --interface vcan0 --commands --stats-json alone.json --uart-log alone-uart.log
"$py" -c '
import json, sys
e = json.load(open("alone.json"))
ok = e["reset_presses"] == 1 and e["boots"] == 2 and e["final_state"] == "WAIT_HOST"
print("commands: reset presses", e["reset_presses"], "boots", e["boots"], "final state", e["final_state"])
sys.exit(0 if ok else "FAIL: the stdin reset did not restart the application, or quit did not stop it")'
