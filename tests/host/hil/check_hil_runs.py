#!/usr/bin/python3
"""Checks of `cpsdrive hil` runs (tests/host/hil/*_in_uml.sh). Each subcommand exits non-zero with the
reasons when a check fails.

  same INPROC.json VCAN.json INPROC.csv VCAN.csv
      The SocketCAN run made at least 1000 steps with zero deadline misses, every step answered, and
      the same decisions (the action CSVs are identical) and the same paper metrics as the in-process
      run of the same seed.
  canmatrix DBC BUS.log ACTIONS.csv REPORT.json
      Debian's canmatrix decodes every frame of the candump -L log from the project's DBC (an
      independent DBC implementation), every E2E CRC recomputes, the log holds every frame the host
      counted (nothing lost), five SENSOR frames per step, and the ACTUATION frames' decoded values are,
      in order, the decisions of the actions CSV.
  bench BENCH.json
      hil-bench ran its blocks and passed its (generous) ratio guard.
  kill REPORT.json ACTIONS.csv KILL_STEP
      The ECU killed before step KILL_STEP: every step from there on is a deadline miss answered by the
      host's fail-safe (brake 0.3), downtime = misses x 20 ms, no collision.
  inject REPORT.json ECU.json
      Frames injected by cangen/cansend were counted by kind on both sides (the replayed ACTUATION as
      a stale answer), and nothing collided.
  drop REPORT.json ECU.json ACTIONS.csv
      The gateway (cangw) between host and ECU dropped every host frame for a while: the host missed
      those steps with its fail-safe, the ECU went to its own fail-safe on the sensor timeout, both
      recovered, and the run ended answered and without a collision.
  reset REPORT.json ACTIONS.csv RESET_STEP
      The ECU's reset switch pressed before RESET_STEP: two boots, driving again afterwards, no collision.
  monitor MONITOR.json [ECU.json]
      `cpsdrive monitor` decoded the UART log with no bad record, and as many records as the ECU sent
      (when the ECU lived to write its figures).
"""
import csv
import json
import os
import sys

PAPER_METRICS = ["collision_rate", "behaviour_similarity", "distance_m", "total_reward", "timesteps",
                 "speed_ratio", "speed_std_mps", "overrides", "fail_safe_answers", "steps", "answered"]


def load(path):
    with open(path) as f:
        return json.load(f)


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


# The E2E CRC as the codec's independent check computes it (one definition for the test scripts).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "firmware", "can"))
from check_with_canmatrix import crc8_profile1  # noqa: E402


def check_same(errors, inproc_json, vcan_json, inproc_csv, vcan_csv):
    a, b = load(inproc_json), load(vcan_json)
    if b["steps"] < 1000:
        errors.append(f"the vcan run made {b['steps']} steps, fewer than 1000")
    if b["deadline_misses"] != 0:
        errors.append(f"the vcan run missed {b['deadline_misses']} deadlines (p99 {b['latency_p99_us']} us)")
    if b["bus"] != "vcan0" or a["bus"] != "inproc":
        errors.append(f"buses: {a['bus']} and {b['bus']}")
    for key in PAPER_METRICS:
        if a[key] != b[key]:
            errors.append(f"{key}: inproc {a[key]!r} vs vcan {b[key]!r}")
    ra, rb = rows(inproc_csv), rows(vcan_csv)
    if ra != rb:
        first = next((i for i, (x, y) in enumerate(zip(ra, rb)) if x != y), min(len(ra), len(rb)))
        errors.append(f"the decisions differ from step {first} ({len(ra)} vs {len(rb)} rows)")
    print(f"same: {b['steps']} steps, 0 misses, {len(rb)} identical decisions, collision rate "
          f"{b['collision_rate']}, behaviour similarity {b['behaviour_similarity']:.6f}, "
          f"latency p50 {b['latency_p50_us']:.0f} us p99 {b['latency_p99_us']:.0f} us")


def check_canmatrix(errors, dbc, log, actions_csv, report_json):
    import canmatrix
    import canmatrix.formats
    db = canmatrix.formats.loadp_flat(dbc)
    report = load(report_json)
    counts = {}
    actuations = []
    lines = 0
    with open(log) as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            lines += 1
            stamp, iface, frame_text = line.split()
            ident, data_hex = frame_text.split("#")
            data = bytes.fromhex(data_hex)
            frame = db.frame_by_id(canmatrix.ArbitrationId(int(ident, 16)))
            if frame is None:
                errors.append(f"line {n}: id {ident} is not in the DBC")
                continue
            counts[frame.name] = counts.get(frame.name, 0) + 1
            decoded = frame.decode(data)
            data_id = frame.attributes.get("E2EDataID")
            if data_id is not None:
                data_id = int(data_id)
                if crc8_profile1(bytes([data_id & 0xFF, data_id >> 8]) + data[1:]) != data[0]:
                    errors.append(f"line {n}: {frame.name} E2E CRC does not recompute")
            if frame.name == "ACTUATION":
                actuations.append({k: decoded[k] for k in decoded})
    expected = report["frames_sent"] + report["frames_received"]
    if lines != expected:
        errors.append(f"the log has {lines} frames, the host counted {expected} (sent + received)")
    steps = report["steps"]
    for name in ["SENSOR_EGO", "SENSOR_GAP", "SENSOR_BEAMS_A", "SENSOR_BEAMS_B", "SENSOR_ENCODER_IMU"]:
        if counts.get(name, 0) != steps:
            errors.append(f"{name}: {counts.get(name, 0)} frames for {steps} steps")
    answered = [r for r in rows(actions_csv) if r["answered"] == "1"]
    if len(actuations) < len(answered):
        errors.append(f"{len(actuations)} ACTUATION frames for {len(answered)} answered steps")

    def raw(v):  # enumerated signals: the number, not the VAL_ name
        return int(getattr(v, "raw_value", v))

    def phys(v):
        return float(getattr(v, "phys_value", v))

    for i, (frame, row) in enumerate(zip(actuations, answered)):
        got = (raw(frame["action"]), round(phys(frame["steer"]) * 1000), round(phys(frame["throttle"]) * 1000),
               round(phys(frame["brake"]) * 1000), raw(frame["source"]))
        want = (int(row["policy_action"]), int(row["steer_milli"]), int(row["throttle_milli"]),
                int(row["brake_milli"]), int(row["source"]))
        if got != want:
            errors.append(f"ACTUATION {i}: canmatrix decodes {got}, the host applied {want}")
            break
    print(f"canmatrix: {lines} frames decoded from {dbc.split('/')[-1]}, {counts}")


def check_bench(errors, bench_json):
    b = load(bench_json)
    if len(b["blocks"]) != 4 or not b["pass"]:
        errors.append(f"hil-bench: {len(b['blocks'])} blocks, pass {b['pass']}, ratio {b['p50_ratio']}")
    print(f"bench: HIL p50 {b['hil_p50_us']:.0f} us, raw p50 {b['raw_p50_us']:.0f} us, ratio {b['p50_ratio']:.2f}")


def check_kill(errors, report_json, actions_csv, kill_step):
    r = load(report_json)
    recs = rows(actions_csv)
    k = int(kill_step) - 1  # the CSV counts steps from 0
    before = recs[:k]
    after = recs[k + 5:]  # a step or few may still be answered while the kill lands
    if not all(x["answered"] == "1" for x in before):
        errors.append("steps before the kill were not all answered")
    if not after or any(x["answered"] != "0" or x["brake_milli"] != "300" or x["throttle_milli"] != "0" for x in after):
        errors.append("after the kill the host did not apply its fail-safe on every step")
    misses = r["deadline_misses"]
    if abs(r["downtime_s"] - misses * 0.020) > 1e-9 or misses < len(after):
        errors.append(f"downtime {r['downtime_s']} s for {misses} misses")
    if r["collision_rate"] != 0:
        errors.append(f"a collision after the ECU died: {r['episode_ends']}")
    if r.get("ecu_exit_status") != 137:
        errors.append(f"the ECU's exit status {r.get('ecu_exit_status')} (SIGKILL: 137)")
    print(f"kill: {misses} misses, downtime {r['downtime_s']:.2f} s, availability {r['availability']:.3f}, "
          f"ends {[e['end'] for e in r['episode_ends']]}")


def check_inject(errors, report_json, ecu_json):
    r, e = load(report_json), load(ecu_json)
    host = r["e2e_errors"]
    if host["foreign_host_frames"] < 50:
        errors.append(f"the host saw {host['foreign_host_frames']} injected SENSOR frames")
    if host["wrong_crc"] < 20:
        errors.append(f"the host counted {host['wrong_crc']} ACTUATION frames with a bad CRC")
    # A replayed ACTUATION passes its CRC; its counter is an old step's, so no step takes it as the
    # answer: counted as a stale answer (or as repeated when it equals the last counter).
    if r["late_answers"] + host["repeated"] < 1:
        errors.append("the replayed ACTUATION was not refused as stale or repeated")
    if host["wrong_dlc"] < 1:
        errors.append("the short ACTUATION was not counted")
    if e["e2e"]["wrong_crc"] < 20:
        errors.append(f"the ECU counted {e['e2e']['wrong_crc']} SENSOR frames with a bad CRC")
    if r["collision_rate"] != 0:
        errors.append(f"a collision under injection: {r['episode_ends']}")
    print(f"inject: host {host}, ECU {e['e2e']}, misses {r['deadline_misses']}, activation period "
          f"{r['activation_period_mean_us']:.0f} us")


def check_drop(errors, report_json, ecu_json, actions_csv):
    r, e = load(report_json), load(ecu_json)
    recs = rows(actions_csv)
    if r["deadline_misses"] < 10:
        errors.append(f"{r['deadline_misses']} deadline misses for a 300 ms outage")
    if e["fail_safe_entries"] < 1 or e["recoveries"] < 1:
        errors.append(f"the ECU's fail-safe entries {e['fail_safe_entries']}, recoveries {e['recoveries']}")
    if any(x["answered"] != "1" for x in recs[-100:]):
        errors.append("the last 100 steps were not all answered")
    if r["collision_rate"] != 0:
        errors.append(f"a collision around the outage: {r['episode_ends']}")
    print(f"drop: {r['deadline_misses']} misses, longest outage {r['longest_outage_s']:.2f} s, ECU fail-safe "
          f"entries {e['fail_safe_entries']}, recoveries {e['recoveries']}, ECU E2E {e['e2e']}")


def check_reset(errors, report_json, actions_csv, reset_step):
    r = load(report_json)
    recs = rows(actions_csv)
    e = r["ecu"] or {}
    if e.get("boots") != 2 or e.get("reset_presses") != 1:
        errors.append(f"boots {e.get('boots')}, reset presses {e.get('reset_presses')}")
    tail = recs[int(reset_step) + 50:]
    if not tail or any(x["answered"] != "1" for x in tail):
        errors.append("the ECU did not answer every step after its restart")
    if r["collision_rate"] != 0:
        errors.append(f"a collision around the reset: {r['episode_ends']}")
    print(f"reset: boots {e.get('boots')}, misses {r['deadline_misses']}, ECU final state {e.get('final_state')}")


def check_monitor(errors, monitor_json, ecu_json=None):
    m = load(monitor_json)
    if m["bad_crc"] != 0 or m["bad_format"] != 0:
        errors.append(f"the monitor found bad records in the UART log: {m}")
    if m["records"] == 0:
        errors.append("the monitor decoded no record")
    if ecu_json is not None:
        e = load(ecu_json)
        if m["records"] != e["telemetry_records"]:
            errors.append(f"the monitor decoded {m['records']} records, the ECU sent {e['telemetry_records']}")
    print(f"monitor: {m['records']} records, none bad")


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    errors = []
    {"same": check_same, "canmatrix": check_canmatrix, "bench": check_bench, "kill": check_kill,
     "inject": check_inject, "drop": check_drop, "reset": check_reset, "monitor": check_monitor}[sys.argv[1]](errors, *sys.argv[2:])
    for e in errors:
        print("FAIL:", e)
    sys.exit(1 if errors else 0)


if __name__ == "__main__":
    main()
