#!/usr/bin/env bash
# The main job: set up everything (Debian packages included), build, and run the hardware-in-the-loop
# demo: the simulator and CAN gateway (cpsdrive hil) and the ECU (cpsdrive-ecu: the firmware on the
# emulated FPGA board, the committed default network in its accelerator) as two processes over vcan0,
# at 50 Hz of wall time for 30 s of driving; inside User-Mode Linux when this kernel has no CAN. Then
# the monitoring machine (cpsdrive monitor) reads the ECU's UART telemetry and draws the trajectory.
# Prints the paper's metrics and the HIL figures; outputs in build/demo/. Extra arguments go to
# `cpsdrive hil` (e.g. --weather rain, --max-steps 3000, --bus inproc). Non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh default cpsdrive cpsdrive-ecu
out=build/demo
mkdir -p "$out"
cli="$PWD/build/default/host/cpsdrive"
cd "$out"
"$cli" hil --realtime --max-steps 1500 --log hil-bus.log --uart-log hil-uart.log --ecu-stats hil-ecu.json \
  --actions-csv hil-actions.csv --json-file hil-report.json "$@"
"$cli" monitor --input hil-uart.log --quiet --csv hil-telemetry.csv --png hil-trajectory.png
echo "demo: outputs in $out: hil-report.json (the figures), hil-bus.log (candump -L), hil-uart.log and"
echo "      hil-telemetry.csv (the ECU's telemetry), hil-trajectory.png, hil-actions.csv, hil-ecu.json"
