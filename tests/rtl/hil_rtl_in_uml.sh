#!/usr/bin/env bash
# Inside the UML guest (vcan0 up, tests/rtl/CMakeLists.txt): a short HIL run whose ECU board has the
# Verilated RTL UART and encoder interface in place of the C++ models. In process against the models'
# run of the same seed (same decisions, same telemetry but for the encoder's speed), then cpsdrive-ecu
# with --rtl over vcan0 at a slowed board clock (same decisions again, no deadline miss), its UART
# telemetry decoded by `cpsdrive monitor`.
# Usage: hil_rtl_in_uml.sh CPSDRIVE CHECKER
set -euo pipefail
cpsdrive=$1 check=$2
mkdir -p rtl-hil && cd rtl-hil
common=(--max-steps 25 --seed-base 77 --quiet)
"$cpsdrive" hil --bus inproc "${common[@]}" --actions-csv model.csv --json-file model.json \
  --log model-bus.log --uart-log model-uart.log >/dev/null
"$cpsdrive" hil --bus inproc --ecu-rtl uart,qei "${common[@]}" --actions-csv inproc-rtl.csv \
  --json-file inproc-rtl.json --log inproc-rtl-bus.log --uart-log inproc-rtl-uart.log >/dev/null
# The RTL board runs at about 1/17 of real time here (docs/rtl.md): 1/100 leaves room for a machine
# half as fast with another test beside it. The ECU's first frames then take seconds of wall time.
"$cpsdrive" hil --inside-uml --ecu-rtl uart,qei --time-scale 0.01 --startup-timeout-ms 120000 "${common[@]}" \
  --actions-csv vcan-rtl.csv --json-file vcan-rtl.json --log vcan-rtl-bus.log --uart-log vcan-rtl-uart.log \
  --ecu-stats vcan-rtl-ecu.json >/dev/null
for run in model inproc-rtl vcan-rtl; do
  "$cpsdrive" monitor --input "$run-uart.log" --quiet --json --csv "$run-telemetry.csv" > "$run-monitor.json"
done
/usr/bin/python3 "$check" .
