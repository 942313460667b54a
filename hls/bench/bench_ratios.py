#!/usr/bin/env python3
"""Side-by-side ratios of one cpsdrive-hls-bench run (Google Benchmark JSON on stdin or a file).

Prints, for each pair measured in the same run (CPU time; the median when the run has
repetitions), the fixed-point C-simulation time against the
Eigen float golden model's, and exits 1 if the forward pass is more than LIMIT times slower
(default 3, the kernel's goal).
"""
import json
import sys


def main(argv):
    limit = 3.0
    args = [a for a in argv[1:]]
    if args and args[0].startswith("--limit="):
        limit = float(args.pop(0).split("=", 1)[1])
    try:
        data = json.load(open(args[0]) if args else sys.stdin)
    except (OSError, json.JSONDecodeError) as err:
        print(f"bench_ratios: cannot read benchmark JSON: {err}", file=sys.stderr)
        return 2
    # With --benchmark_repetitions the medians are used; otherwise the single runs.
    times, medians = {}, {}
    for b in data.get("benchmarks", []):
        if b.get("run_type", "iteration") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[b["run_name"]] = (b["cpu_time"], b["time_unit"])
        else:
            times[b.get("run_name", b["name"])] = (b["cpu_time"], b["time_unit"])
    times.update(medians)
    rows = [("forward", "BM_forward_fixed_csim", "BM_forward_eigen_float")]
    for batch in (1, 32, 64):
        rows.append((f"train step, batch {batch}", f"BM_train_step_fixed_csim/{batch}",
                     f"BM_train_step_eigen_float/{batch}"))
    print(f"{'operation':<22} {'fixed C-sim':>14} {'Eigen float':>14} {'ratio':>7}")
    forward_ratio = None
    for label, fx, fl in rows:
        if fx not in times or fl not in times:
            print(f"bench_ratios: missing {fx} or {fl} in the run", file=sys.stderr)
            return 2
        (t_fx, unit), (t_fl, unit_fl) = times[fx], times[fl]
        if unit != unit_fl:
            print("bench_ratios: time units differ", file=sys.stderr)
            return 2
        ratio = t_fx / t_fl
        if forward_ratio is None:
            forward_ratio = ratio
        print(f"{label:<22} {t_fx:>11.3f} {unit} {t_fl:>11.3f} {unit} {ratio:>6.2f}x")
    ok = forward_ratio <= limit
    print(f"forward ratio {forward_ratio:.2f}x {'<=' if ok else '>'} {limit:g}x: {'PASS' if ok else 'FAIL'}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
