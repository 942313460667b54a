#!/usr/bin/python3
"""Checks the runs of hil_rtl_in_uml.sh (in the folder given): an ECU board with the Verilated RTL
UART and encoder interface drives as the board with the C++ models does.

- In process: the RTL board's decisions (action CSV) and paper metrics equal the models' board's for the
  same seed; its telemetry has the same records field for field, but for the encoder's speed, which may
  differ by one count of a capture period (the RTL's input synchronizer and glitch filter delay an edge
  by 6 cycles, which can move it across a 10 ms capture boundary: 1 count = 0.19 m/s).
- Over vcan0 (cpsdrive-ecu --rtl uart,qei, slowed board clock): every step answered, no deadline miss,
  the same decisions as in process, telemetry decoded with no bad record, as many records as the ECU
  says it sent. (Its telemetry is not compared field for field: the vcan run is not paced, so the
  board's clock and the wheel's speed differ from the in-process run's, as with the models.)
usage: check_hil_rtl.py RUN_FOLDER
"""
import csv
import json
import os
import sys

SPEED_COUNT_MPS = 1947.787 / 1024 / 0.010 / 1000  # one count per 10 ms capture, in m/s
METRICS = ["collision_rate", "behaviour_similarity", "distance_m", "total_reward", "timesteps", "speed_ratio",
           "speed_std_mps", "overrides", "fail_safe_answers", "steps", "answered"]


def load(d, name):
    with open(os.path.join(d, name)) as f:
        return json.load(f)


def rows(d, name):
    with open(os.path.join(d, name), newline="") as f:
        return list(csv.DictReader(f))


def main():
    d = sys.argv[1]
    errors = []
    model, rtl, vcan = load(d, "model.json"), load(d, "inproc-rtl.json"), load(d, "vcan-rtl.json")
    for k in METRICS:
        if model.get(k) != rtl.get(k):
            errors.append(f"in process, {k}: models {model.get(k)} but RTL {rtl.get(k)}")
    if rows(d, "model.csv") != rows(d, "inproc-rtl.csv"):
        errors.append("in process, the RTL board's decisions differ from the models' board's")
    tm, tr = rows(d, "model-telemetry.csv"), rows(d, "inproc-rtl-telemetry.csv")
    if len(tm) != len(tr) or not tm:
        errors.append(f"telemetry: {len(tm)} records from the models' board, {len(tr)} from the RTL's")
    for a, b in zip(tm, tr):
        for field in a:
            if field == "speed_mps":
                if abs(float(a[field]) - float(b[field])) > SPEED_COUNT_MPS * 1.01:
                    errors.append(f"telemetry step {a['step']}: speed {a[field]} vs {b[field]} m/s, more than one count")
            elif a[field] != b[field]:
                errors.append(f"telemetry step {a['step']}: {field} {a[field]} (models) vs {b[field]} (RTL)")
    if vcan["steps"] != rtl["steps"] or vcan["answered"] != vcan["steps"] or vcan["deadline_misses"] != 0:
        errors.append(f"vcan: {vcan['steps']} steps, {vcan['answered']} answered, "
                      f"{vcan['deadline_misses']} deadline misses (wanted {rtl['steps']}, all, 0)")
    if vcan.get("ecu_rtl") != "uart,qei" or not 0 < vcan.get("time_scale", 1) < 1:
        errors.append(f"vcan: the run was not an RTL board at a slowed clock: {vcan.get('ecu_rtl')}, "
                      f"time scale {vcan.get('time_scale')}")
    if rows(d, "vcan-rtl.csv") != rows(d, "inproc-rtl.csv"):
        errors.append("vcan: the RTL board's decisions over vcan0 differ from in process")
    mon, ecu = load(d, "vcan-rtl-monitor.json"), load(d, "vcan-rtl-ecu.json")
    if mon["records"] == 0 or mon["bad"] != 0:
        errors.append(f"vcan: the monitor decoded {mon['records']} records, {mon['bad']} bad")
    if mon["records"] != ecu["telemetry_records"]:
        errors.append(f"vcan: the monitor decoded {mon['records']} records, the ECU sent {ecu['telemetry_records']}")
    if errors:
        print("check_hil_rtl: " + "\n  ".join(errors), file=sys.stderr)
        return 1
    print(f"check_hil_rtl: RTL board = models' board in process ({rtl['steps']} steps, {len(tr)} records); "
          f"over vcan0 at time scale {vcan['time_scale']}: {vcan['steps']} steps answered, "
          f"{mon['records']} records")
    return 0


if __name__ == "__main__":
    sys.exit(main())
