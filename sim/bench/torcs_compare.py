#!/usr/bin/env python3
"""cpsdrive's simulator against TORCS 1.3.7 itself (Debian package torcs; optional, not a test).

Runs headless TORCS races (`torcs -r race.xml`, results only, robot drivers, a private HOME in a
temporary directory: nothing of the user's set-up is read or changed) with 1 and with 8 cars for the
same number of laps, twice each (a short and a long race, so that TORCS' start-up and shutdown cancel
out in the difference), and cpsdrive-sim-bench's BM_env_step/6 (one environment, 8 vehicles, nine
beams) in between, for several interleaved rounds. Rates are simulated seconds per second of CPU
time (TORCS: the torcs process and its children; cpsdrive: the benchmark's CPU time per 20 ms step);
wall-clock rates are printed too. Prints cpsdrive's rate as a multiple of TORCS' 1-car and 8-car
rates, per round and as medians, and the goal (>= 5x TORCS' 1-car rate).

  sim/bench/torcs_compare.py [--bench=build/default/sim/cpsdrive-sim-bench] [--torcs=torcs]
                             [--rounds=3] [--laps=2,12] [--track=g-track-1] [--robot=bt]

Exit status: 0 when the goal is met, 1 when not, 2 when TORCS or the benchmark cannot be run.
"""
import argparse
import json
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

CONTROL_STEP_S = 0.02  # one cpsdrive env step, one TORCS robot tick
GOAL_X_TORCS_1CAR = 5.0
SIM_TIME = re.compile(r"Sim Time:\s*([0-9.]+)\s*\[s\]")

RACE_XML = """<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE params SYSTEM "params.dtd">
<params name="Quick Race" type="param" mode="mw">
  <section name="Header">
    <attstr name="name" val="Quick Race"/>
    <attstr name="description" val="cpsdrive benchmark race"/>
    <attnum name="priority" val="10"/>
  </section>
  <section name="Tracks">
    <attnum name="maximum number" val="1"/>
    <section name="1">
      <attstr name="name" val="{track}"/>
      <attstr name="category" val="{category}"/>
    </section>
  </section>
  <section name="Races">
    <section name="1">
      <attstr name="name" val="Quick Race"/>
      <attstr name="display mode" val="results only"/>
    </section>
  </section>
  <section name="Quick Race">
    <attnum name="distance" val="0"/>
    <attstr name="type" val="race"/>
    <attstr name="starting order" val="drivers list"/>
    <attstr name="restart" val="yes"/>
    <attstr name="display mode" val="results only"/>
    <section name="Starting Grid">
      <attnum name="rows" val="2"/>
      <attnum name="distance to start" val="25"/>
      <attnum name="distance between columns" val="20"/>
      <attnum name="offset within a column" val="10"/>
      <attnum name="initial speed" val="0"/>
      <attnum name="initial height" val="0.2"/>
    </section>
    <attnum name="laps" val="{laps}"/>
  </section>
  <section name="Drivers">
    <attnum name="maximum number" val="40"/>
    <attnum name="focused idx" val="0"/>
{drivers}  </section>
</params>
"""

DRIVER_XML = """    <section name="{n}">
      <attnum name="idx" val="{idx}"/>
      <attstr name="module" val="{robot}"/>
    </section>
"""


class RunError(Exception):
    pass


def children_cpu_s():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def torcs_race(torcs, home, track, category, robot, cars, laps):
    """One headless race: (simulated s of the leader's last lap, CPU s, wall s)."""
    drivers = "".join(DRIVER_XML.format(n=i + 1, idx=i, robot=robot) for i in range(cars))
    race = os.path.join(home, f"race-{cars}-{laps}.xml")
    with open(race, "w") as f:
        f.write(RACE_XML.format(track=track, category=category, laps=laps, drivers=drivers))
    env = dict(os.environ, HOME=home)
    cpu0, wall0 = children_cpu_s(), time.perf_counter()
    run = subprocess.run([torcs, "-r", race], env=env, capture_output=True, text=True, check=False)
    wall, cpu = time.perf_counter() - wall0, children_cpu_s() - cpu0
    times = [float(m.group(1)) for m in SIM_TIME.finditer(run.stdout)]
    if run.returncode != 0 or not times:
        raise RunError(f"torcs -r {race} exited {run.returncode} without a 'Sim Time' line:\n"
                       f"{run.stdout[-800:]}{run.stderr[-800:]}")
    return max(times), cpu, wall


def torcs_rate(torcs, home, args, cars):
    """Simulated s per CPU s and per wall s, from the difference of a short and a long race."""
    t_short, cpu_short, wall_short = torcs_race(torcs, home, args.track, args.category, args.robot,
                                                cars, args.laps[0])
    t_long, cpu_long, wall_long = torcs_race(torcs, home, args.track, args.category, args.robot,
                                             cars, args.laps[1])
    d_sim = t_long - t_short
    if d_sim <= 0 or cpu_long <= cpu_short or wall_long <= wall_short:
        raise RunError(f"TORCS {cars} car(s): the long race did not take longer "
                       f"({t_short:.1f} s -> {t_long:.1f} s simulated)")
    return d_sim / (cpu_long - cpu_short), d_sim / (wall_long - wall_short), d_sim


def cpsdrive_rate(bench, min_time):
    """Simulated s per CPU s and per wall s of BM_env_step/6."""
    cmd = [bench, "--benchmark_filter=^BM_env_step/6$", f"--benchmark_min_time={min_time}",
           "--benchmark_format=json"]
    run = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if run.returncode != 0:
        raise RunError(f"{bench} exited {run.returncode}: {run.stderr[-800:]}")
    b = json.loads(run.stdout)["benchmarks"][0]
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b.get("time_unit", "ns")]
    return CONTROL_STEP_S / (b["cpu_time"] * scale), CONTROL_STEP_S / (b["real_time"] * scale)


def parse_laps(text):
    parts = text.split(",")
    if len(parts) != 2 or not all(p.isdigit() and int(p) > 0 for p in parts) or int(parts[0]) >= int(parts[1]):
        raise argparse.ArgumentTypeError(f"--laps wants SHORT,LONG with 0 < SHORT < LONG, got '{text}'")
    return int(parts[0]), int(parts[1])


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bench", default=os.path.join(root, "build", "default", "sim", "cpsdrive-sim-bench"))
    ap.add_argument("--torcs", default=shutil.which("torcs") or "/usr/games/torcs")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--laps", type=parse_laps, default=(2, 12))
    ap.add_argument("--track", default="g-track-1")
    ap.add_argument("--category", default="road")
    ap.add_argument("--robot", default="bt")
    ap.add_argument("--min-time", type=float, default=1.0, help="seconds of cpsdrive benchmark per round")
    args = ap.parse_args()
    if args.rounds < 1:
        ap.error("--rounds must be >= 1")
    for path, what in ((args.torcs, "TORCS (Debian package torcs)"), (args.bench, "cpsdrive-sim-bench")):
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            print(f"torcs_compare: {what} not found at {path} (scripts/install-deps.sh --bench installs TORCS)",
                  file=sys.stderr)
            return 2

    rows = []
    with tempfile.TemporaryDirectory(prefix="cpsdrive-torcs-") as home:
        try:
            # The first race in a new HOME also copies TORCS' set-up into it: keep that out of the
            # short race, or the short/long difference would come out too small.
            torcs_race(args.torcs, home, args.track, args.category, args.robot, 1, 1)
            for k in range(args.rounds):
                t1_cpu, t1_wall, d1 = torcs_rate(args.torcs, home, args, 1)
                c_cpu, c_wall = cpsdrive_rate(args.bench, args.min_time)
                t8_cpu, t8_wall, d8 = torcs_rate(args.torcs, home, args, 8)
                rows.append((t1_cpu, t8_cpu, c_cpu, t1_wall, t8_wall, c_wall))
                print(f"round {k + 1}: simulated s per CPU s: TORCS 1 car {t1_cpu:,.0f} ({d1:.0f} s raced), "
                      f"8 cars {t8_cpu:,.0f} ({d8:.0f} s), cpsdrive 8 vehicles {c_cpu:,.0f}: "
                      f"{c_cpu / t1_cpu:.2f}x / {c_cpu / t8_cpu:.1f}x", flush=True)
        except RunError as err:
            print(f"torcs_compare: {err}", file=sys.stderr)
            return 2

    def med(i):
        return statistics.median(r[i] for r in rows)

    x1 = statistics.median(r[2] / r[0] for r in rows)
    x8 = statistics.median(r[2] / r[1] for r in rows)
    print(f"\nmedians of {len(rows)} rounds, {args.robot} on {args.track}, laps {args.laps[1]} - {args.laps[0]}:")
    print(f"{'':28} {'sim s / CPU s':>14} {'steps/s (CPU)':>14} {'sim s / wall s':>15}")
    for name, i in (("TORCS, 1 car", 0), ("TORCS, 8 cars", 1), ("cpsdrive env, 8 vehicles", 2)):
        print(f"{name:28} {med(i):>14,.0f} {med(i) / CONTROL_STEP_S:>14,.0f} {med(i + 3):>15,.0f}")
    print(f"cpsdrive / TORCS 1 car: {x1:.2f}x (CPU), {statistics.median(r[5] / r[3] for r in rows):.2f}x (wall); "
          f"goal >= {GOAL_X_TORCS_1CAR:g}x: {'met' if x1 >= GOAL_X_TORCS_1CAR else 'NOT met'}")
    print(f"cpsdrive / TORCS 8 cars: {x8:.1f}x (CPU), {statistics.median(r[5] / r[4] for r in rows):.1f}x (wall)")
    return 0 if x1 >= GOAL_X_TORCS_1CAR else 1


if __name__ == "__main__":
    sys.exit(main())
