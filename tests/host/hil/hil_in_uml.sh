#!/usr/bin/env bash
# Inside the UML guest (vcan0 up, tests/host/hil/CMakeLists.txt): the HIL run over vcan0 against the
# in-process run of the same seed, its bus log through canmatrix, the ECU's UART read live from its pty
# by `cpsdrive monitor` (and the same bytes from its log), and hil-bench as a tool.
# Usage: hil_in_uml.sh CPSDRIVE PYTHON DBC CHECKER
set -euo pipefail
cpsdrive=$1 py=$2 dbc=$3 check=$4
mkdir -p hil-run && cd hil-run
common=(--max-steps 1500 --seed-base 77 --quiet)
"$cpsdrive" hil --bus inproc "${common[@]}" --actions-csv inproc.csv --json-file inproc.json \
  --log inproc-bus.log --uart-log inproc-uart.log >/dev/null
"$cpsdrive" hil --inside-uml "${common[@]}" --actions-csv vcan.csv --json-file vcan.json \
  --log vcan-bus.log --uart-log vcan-uart.log --ecu-stats vcan-ecu.json --ecu-pty ecu-uart-pty &
run=$!
for _ in $(seq 100); do [ -e ecu-uart-pty ] && break; sleep 0.05; done
"$cpsdrive" monitor --input ecu-uart-pty --quiet --json --csv pty-telemetry.csv > pty-monitor.json
wait "$run"
"$cpsdrive" monitor --input vcan-uart.log --quiet --json > log-monitor.json
"$py" "$check" monitor pty-monitor.json vcan-ecu.json
"$py" "$check" monitor log-monitor.json vcan-ecu.json
"$py" "$check" same inproc.json vcan.json inproc.csv vcan.csv
"$py" "$check" canmatrix "$dbc" vcan-bus.log vcan.csv vcan.json
"$cpsdrive" hil-bench --inside-uml --steps 200 --round-trips 200 --max-ratio 3 --quiet --json-file bench.json >/dev/null
"$py" "$check" bench bench.json
