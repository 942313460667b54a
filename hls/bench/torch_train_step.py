#!/usr/bin/python3
"""The PyTorch anchor of the training-step benchmarks: the same Double-DQN update in PyTorch.

One update = the step cpsdrive's kernel and trainer take: a 16-32-32-9 ReLU network, the Double-DQN
target (online argmax, target-network value, terminal mask), the Huber loss on the taken actions,
backward, and the optimizer step. Two variants:
  --optimizer sgd-momentum   the kernel benchmark's exact step (cpsdrive-hls-bench's
                             BM_train_step_*: lr 1e-3, momentum 0.9, gamma 0.99, no target update)
  --optimizer adam --tau T   the trainer's whole update: Adam, then the soft target update
                             target <- T * online + (1 - T) * target (T = 1: a hard copy)

It runs on one thread (torch.set_num_threads(1), like the single-threaded C++ side) and prints
Google Benchmark JSON, so that hls/bench/bench_ratios.py and the side-by-side script can read it
next to cpsdrive's own figures; the BLAS PyTorch calls is named in the context (Debian's python3-
torch uses whatever libblas.so.3 the alternatives system points to: OpenBLAS with
libopenblas0-pthread installed, the slow reference BLAS otherwise).

PyTorch is an optional benchmark dependency, never part of the test command:
  apt-get install python3-torch libopenblas0-pthread
  python3 hls/bench/torch_train_step.py --optimizer adam --tau 0.005 > torch.json
"""
import argparse
import json
import os
import platform
import statistics
import sys
import time

DIMS = (16, 32, 32, 9)


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--optimizer", choices=("sgd-momentum", "adam"), default="sgd-momentum")
    p.add_argument("--tau", type=float, default=None,
                   help="soft target update after each step (1 = hard copy); default: none")
    p.add_argument("--batches", default="1,32,64", help="comma-separated batch sizes")
    p.add_argument("--min-time", type=float, default=0.5,
                   help="seconds of updates per repetition (default 0.5)")
    p.add_argument("--repetitions", type=int, default=5)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args(argv)
    try:
        a.batches = [int(b) for b in a.batches.split(",")]
    except ValueError:
        p.error(f"--batches: expected comma-separated integers, got '{a.batches}'")
    if any(b < 1 or b > 65536 for b in a.batches):
        p.error("--batches: every size must be in [1, 65536]")
    if a.tau is not None and not 0.0 < a.tau <= 1.0:
        p.error(f"--tau: must be in (0, 1], got {a.tau}")
    if a.min_time <= 0 or a.repetitions < 1:
        p.error("--min-time must be > 0 and --repetitions >= 1")
    return a


def cpu_name():
    try:
        with open("/proc/cpuinfo") as info:
            for line in info:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.machine()


def blas_name(torch):
    # torch.__config__.show() names the BLAS PyTorch was built against; the library actually
    # loaded is what /proc/self/maps shows after the first matrix product.
    loaded = set()
    try:
        with open("/proc/self/maps") as maps:
            for line in maps:
                path = line.split()[-1]
                if "blas" in os.path.basename(path).lower():
                    loaded.add(os.path.realpath(path))
    except OSError:
        pass
    return ", ".join(sorted(loaded)) or "unknown"


def build(torch, seed, optimizer):
    torch.manual_seed(seed)
    layers = []
    for i in range(len(DIMS) - 1):
        layers.append(torch.nn.Linear(DIMS[i], DIMS[i + 1]))
        if i + 2 < len(DIMS):
            layers.append(torch.nn.ReLU())
    online = torch.nn.Sequential(*layers)
    target = torch.nn.Sequential(*[type(m)(m.in_features, m.out_features) if isinstance(m, torch.nn.Linear)
                                   else torch.nn.ReLU() for m in layers])
    target.load_state_dict(online.state_dict())
    if optimizer == "adam":
        opt = torch.optim.Adam(online.parameters(), lr=1e-3)
    else:
        opt = torch.optim.SGD(online.parameters(), lr=1e-3, momentum=0.9)
    return online, target, opt


def make_batch(torch, batch, seed):
    g = torch.Generator().manual_seed(seed)
    s = torch.rand(batch, DIMS[0], generator=g) * 2 - 1
    s2 = torch.rand(batch, DIMS[0], generator=g) * 2 - 1
    a = torch.randint(0, DIMS[-1], (batch,), generator=g)
    r = torch.rand(batch, generator=g) * 2 - 1
    done = torch.zeros(batch)
    return s, a, r, s2, done


def update(torch, online, target, opt, batch, gamma, tau):
    s, a, r, s2, done = batch
    with torch.no_grad():
        a_star = online(s2).argmax(dim=1, keepdim=True)
        y = r + gamma * (1.0 - done) * target(s2).gather(1, a_star).squeeze(1)
    q = online(s).gather(1, a.unsqueeze(1)).squeeze(1)
    loss = torch.nn.functional.smooth_l1_loss(q, y)  # Huber with threshold 1
    opt.zero_grad(set_to_none=True)
    loss.backward()
    opt.step()
    if tau is not None:
        with torch.no_grad():
            for pt, po in zip(target.parameters(), online.parameters()):
                pt.mul_(1.0 - tau).add_(po, alpha=tau)
    return loss


def main(argv):
    args = parse_args(argv)
    try:
        import torch
    except ImportError:
        print("torch_train_step: PyTorch is not installed (apt-get install python3-torch "
              "libopenblas0-pthread)", file=sys.stderr)
        return 2
    torch.set_num_threads(1)
    name = "BM_train_step_pytorch" if args.optimizer == "sgd-momentum" else "BM_trainer_update_pytorch"
    results = []
    for b in args.batches:
        online, target, opt = build(torch, args.seed, args.optimizer)
        batch = make_batch(torch, b, args.seed + b)
        for _ in range(50):  # warm-up: allocator, autograd graph caches
            update(torch, online, target, opt, batch, 0.99, args.tau)
        per_update = []
        for _ in range(args.repetitions):
            n = 0
            t0 = time.process_time()
            while True:
                for _ in range(20):
                    update(torch, online, target, opt, batch, 0.99, args.tau)
                n += 20
                elapsed = time.process_time() - t0
                if elapsed >= args.min_time:
                    break
            per_update.append(elapsed / n * 1e6)
            results.append({"name": f"{name}/{b}", "run_name": f"{name}/{b}", "run_type": "iteration",
                            "iterations": n, "cpu_time": per_update[-1], "real_time": per_update[-1],
                            "time_unit": "us"})
        median = statistics.median(per_update)
        results.append({"name": f"{name}/{b}_median", "run_name": f"{name}/{b}", "run_type": "aggregate",
                        "aggregate_name": "median", "iterations": args.repetitions, "cpu_time": median,
                        "real_time": median, "time_unit": "us"})
        print(f"torch_train_step: batch {b}: {median:.2f} us per update (median of {args.repetitions})",
              file=sys.stderr)
    doc = {"context": {"executable": "torch_train_step.py", "torch": torch.__version__,
                       "blas": blas_name(torch), "threads": torch.get_num_threads(),
                       "optimizer": args.optimizer, "tau": args.tau, "host_name": platform.node(),
                       "cpu": cpu_name()},
           "benchmarks": results}
    json.dump(doc, sys.stdout, indent=1)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
