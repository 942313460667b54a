#!/usr/bin/env python3
"""cpsdrive's update steps against PyTorch's, from Google Benchmark JSON files of one session.

Reads any number of JSON files (cpsdrive-hls-bench, cpsdrive-rl-bench and torch_train_step.py
output, possibly several rounds of each, interleaved so machine noise hits both sides alike),
takes the median CPU time per benchmark over every file, and prints how many times faster than
PyTorch each cpsdrive step is, per batch size:

  kernel step (SGD momentum):   BM_train_step_eigen_float/B, BM_train_step_fixed_csim/B
                                against BM_train_step_pytorch/B
  trainer update (Adam + soft): BM_trainer_update_float/B, BM_trainer_update_fixed/B
                                against BM_trainer_update_pytorch/B

With --goal, exits 1 unless the trainer's float update is >= 5x faster than PyTorch and the
fixed-point update at least as fast (1x) at batch 32 and 64: issue 10's goal. Missing pairs are
reported and skipped (the goal then fails if a goal pair is missing).
"""
import json
import statistics
import sys

PAIRS = [
    ("kernel step, Eigen float", "BM_train_step_eigen_float", "BM_train_step_pytorch"),
    ("kernel step, fixed C-sim", "BM_train_step_fixed_csim", "BM_train_step_pytorch"),
    ("trainer update, float", "BM_trainer_update_float", "BM_trainer_update_pytorch"),
    ("trainer update, fixed", "BM_trainer_update_fixed", "BM_trainer_update_pytorch"),
]
GOALS = {("BM_trainer_update_float", 32): 5.0, ("BM_trainer_update_float", 64): 5.0,
         ("BM_trainer_update_fixed", 32): 1.0, ("BM_trainer_update_fixed", 64): 1.0}
SCALE = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}


def load(paths):
    samples = {}
    contexts = []
    for path in paths:
        try:
            with open(path) as f:
                doc = json.load(f)
        except (OSError, json.JSONDecodeError) as err:
            raise SystemExit(f"torch_ratios: cannot read {path}: {err}")
        contexts.append(doc.get("context", {}))
        for b in doc.get("benchmarks", []):
            if b.get("run_type", "iteration") == "aggregate":
                continue  # every repetition counts once; the median is taken here
            unit = b.get("time_unit", "ns")
            if unit not in SCALE:
                raise SystemExit(f"torch_ratios: {path}: unknown time unit {unit!r}")
            samples.setdefault(b.get("run_name", b["name"]), []).append(b["cpu_time"] * SCALE[unit])
    return {k: statistics.median(v) for k, v in samples.items()}, contexts


def main(argv):
    goal = "--goal" in argv
    paths = [a for a in argv[1:] if a != "--goal"]
    if not paths:
        print(__doc__, file=sys.stderr)
        return 2
    us, contexts = load(paths)
    for c in contexts:
        if "torch" in c:
            print(f"PyTorch {c['torch']}, {c.get('threads')} thread(s), BLAS {c.get('blas')}, CPU {c.get('cpu')}")
            break
    print(f"{'step':<28} {'batch':>5} {'cpsdrive us':>12} {'PyTorch us':>11} {'faster':>8}")
    met = True
    for label, ours, theirs in PAIRS:
        for batch in (1, 32, 64):
            a, b = us.get(f"{ours}/{batch}"), us.get(f"{theirs}/{batch}")
            need = GOALS.get((ours, batch))
            if a is None or b is None:
                if need is not None:
                    print(f"{label:<28} {batch:>5}   missing {ours}/{batch} or {theirs}/{batch}")
                    met = False
                continue
            ratio = b / a
            mark = ""
            if need is not None:
                ok = ratio >= need
                met = met and ok
                mark = f"  goal >= {need:g}x: {'met' if ok else 'NOT met'}"
            print(f"{label:<28} {batch:>5} {a:>12.2f} {b:>11.2f} {ratio:>7.2f}x{mark}")
    if goal:
        print(f"goal: {'met' if met else 'NOT met'}")
        return 0 if met else 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
