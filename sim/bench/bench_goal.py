#!/usr/bin/env python3
"""Checks one cpsdrive-sim-bench run (Google Benchmark JSON, a file or stdin) against the
simulator's speed goal: at least GOAL control steps per second on one core (CPU time) for the
single environment and the batched environments, nine beams and eight vehicles. Prints a table;
exits 1 below the goal, 2 on unreadable input. A benchmark command for the docs
(docs/sim-benchmark.md), not a test: its figures depend on the machine. CTest only feeds it
hand-written samples (tests/sim/bench_tests.cmake).

  cpsdrive-sim-bench --benchmark_format=json | bench_goal.py [--goal=200000]
  bench_goal.py --run=path/to/cpsdrive-sim-bench   (runs the two checked benchmarks briefly)
"""
import json
import subprocess
import sys

CHECKED = ["BM_env_step/6", "BM_env_batch_step/64/1"]


def main(argv):
    goal = 200_000.0
    args = list(argv[1:])
    if args and args[0].startswith("--goal="):
        goal = float(args.pop(0).split("=", 1)[1])
    try:
        if args and args[0].startswith("--run="):
            cmd = [args[0].split("=", 1)[1], "--benchmark_format=json", "--benchmark_min_time=0.3",
                   "--benchmark_repetitions=3", "--benchmark_filter=^(" + "|".join(CHECKED) + ")$"]
            run = subprocess.run(cmd, capture_output=True, text=True, check=False)
            if run.returncode != 0:
                print(f"bench_goal: {cmd[0]} exited {run.returncode}: {run.stderr}", file=sys.stderr)
                return 2
            data = json.loads(run.stdout)
        else:
            data = json.load(open(args[0]) if args else sys.stdin)
    except (OSError, json.JSONDecodeError) as err:
        print(f"bench_goal: cannot read benchmark JSON: {err}", file=sys.stderr)
        return 2
    rates, medians = {}, {}
    for b in data.get("benchmarks", []):
        name = b.get("run_name", b["name"])
        if "items_per_second" not in b:
            continue
        if b.get("run_type", "iteration") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[name] = b["items_per_second"]
        else:
            rates[name] = b["items_per_second"]
    rates.update(medians)
    print(f"{'benchmark':<26} {'steps/s':>12}  goal {goal:,.0f}")
    ok = True
    for name in sorted(rates):
        mark = ""
        if name in CHECKED:
            mark = "ok" if rates[name] >= goal else "BELOW GOAL"
            ok = ok and rates[name] >= goal
        print(f"{name:<26} {rates[name]:>12,.0f}  {mark}")
    missing = [n for n in CHECKED if n not in rates]
    if missing:
        print(f"bench_goal: missing {', '.join(missing)} in the run", file=sys.stderr)
        return 2
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
