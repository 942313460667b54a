#!/usr/bin/env python3
"""Reads interleaved cpsdrive-sim-bench runs of two builds (Google Benchmark JSON files named
old-N.json and new-N.json in one directory, N = the round) and prints, per benchmark, the median CPU
time per control step of each build over the rounds, the speed-up old/new of those medians, and the
median and range of the per-round speed-ups (old and new of one round ran back to back).

  compare_runs.py DIR

Benchmarks are matched by name; the batch benchmark's old name BM_env_batch_step/B (before it took
a thread count) is read as BM_env_batch_step/B/1. Exits 2 when DIR holds no pair of runs.
"""
import glob
import json
import os
import re
import statistics
import sys


def cpu_ns_per_item(bench):
    """CPU time per control step in ns (per env step for the batch)."""
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[bench.get("time_unit", "ns")]
    per_iter = bench["cpu_time"] * scale
    if "items_per_second" in bench and bench["items_per_second"] > 0 and bench.get("real_time"):
        # items per iteration = items_per_second * (time per iteration in s)
        time_key = "real_time" if "/real_time" in bench["name"] else "cpu_time"
        items = bench["items_per_second"] * bench[time_key] * scale * 1e-9
        if items > 0:
            return per_iter / items
    return per_iter


def load(path):
    with open(path) as f:
        data = json.load(f)
    out = {}
    for b in data.get("benchmarks", []):
        if b.get("run_type", "iteration") != "iteration":
            continue
        name = re.sub(r"^(BM_env_batch_step/\d+)$", r"\1/1", b["name"])
        if "/real_time" in name:
            continue  # wall time of threaded runs: not comparable across builds here
        out.setdefault(name, []).append(cpu_ns_per_item(b))
    return out


def main(argv):
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    # rounds[i] = {"old": {name: [ns, ...]}, "new": {...}} for the files old-i.json / new-i.json
    rounds = {}
    for side in ("old", "new"):
        for path in glob.glob(os.path.join(argv[1], f"{side}-*.json")):
            i = re.search(r"-(\d+)\.json$", path)
            if i:
                rounds.setdefault(int(i.group(1)), {})[side] = load(path)
    pairs = [r for _, r in sorted(rounds.items()) if "old" in r and "new" in r]
    names = sorted(set.intersection(*(set(r["old"]) & set(r["new"]) for r in pairs))) if pairs else []
    if not names:
        print("compare_runs: no benchmark found in both old-N.json and new-N.json", file=sys.stderr)
        return 2
    print(f"{'benchmark':<26} {'old ns/step':>12} {'new ns/step':>12} {'old/new':>8} {'per round':>10}"
          f"   rounds  per-round ratios min-max")
    for name in names:
        old = [statistics.median(r["old"][name]) for r in pairs]
        new = [statistics.median(r["new"][name]) for r in pairs]
        ratios = [o / n for o, n in zip(old, new)]
        mo, mn = statistics.median(old), statistics.median(new)
        print(f"{name:<26} {mo:>12,.0f} {mn:>12,.0f} {mo / mn:>7.2f}x {statistics.median(ratios):>9.2f}x"
              f"   {len(pairs):>6}  {min(ratios):.2f}-{max(ratios):.2f}")
    print("old/new: ratio of the medians; per round: median of the ratios of the two runs of one round "
          "(the fairer figure when the machine's load changes during the comparison)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
