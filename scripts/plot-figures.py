#!/usr/bin/python3
"""The paper's six figures, the learning curves and the overestimation plot, from an experiment folder.

Input (what scripts/paper-experiment.sh writes, or any folder of the same shape):
  RESULTS/eval/<policy>.json   `cpsdrive eval --json` documents; each has the agent's metrics (overall
                               and per weather) and, where evaluated, the reference driver's under
                               "reference". Policy names are the file names (ddqn, dqn, ...).
  RESULTS/runs/<run>/progress.csv  `cpsdrive train`'s progress samples (learning curves), optional.
  RESULTS/runs/<run>/validation.csv  its validations (collision rate, overestimation, ...), optional.
Output (RESULTS/figures/, each PNG written to a temporary name and renamed, so a reader never sees
half a file): fig5_collision_rate.png, fig6_behaviour_similarity.png, fig7_distance.png,
fig8_speed_regulation.png, fig9_total_reward.png, fig10_timesteps.png, learning_curves.png,
overestimation.png, validation_curves.png (from RESULTS/runs/<run>/validation.csv: collision rate,
behaviour similarity and overestimation over the course of training), and metrics.csv / metrics.md
with every number plotted.

Usage: /usr/bin/python3 scripts/plot-figures.py RESULTS [--policies ddqn,dqn,...]
Exit 2 on a bad command line or unreadable input, naming the file.
"""
import csv
import json
import os
import sys

WEATHERS = ("clear", "rain", "fog")
# The paper's Figs. 5-10, in its order: key in the eval JSON, axis label, file name.
FIGURES = [
    ("collision_rate", "collision rate (collided / episodes)", "fig5_collision_rate.png"),
    ("behaviour_similarity", "behaviour similarity (Eq. 16)", "fig6_behaviour_similarity.png"),
    ("distance_m", "distance per episode (m)", "fig7_distance.png"),
    ("speed_std", "speed std (m/s), lower is steadier", "fig8_speed_regulation.png"),
    ("total_reward", "total reward per episode (Eq. 19)", "fig9_total_reward.png"),
    ("timesteps", "timesteps per episode (20 ms steps)", "fig10_timesteps.png"),
]
LABELS = {"ddqn": "DDQN", "dqn": "DQN", "ddqn_paper12": "DDQN, paper's 12 inputs",
          "ddqn_demos": "DDQN with demonstrations (DQfD)", "untrained": "untrained network",
          "reference": "reference driver", "ddqn_fixed": "DDQN, fixed-point kernel",
          "reference_discrete": "reference driver rounded to the nine actions"}


def fail(msg):
    print(f"plot-figures: {msg}", file=sys.stderr)
    sys.exit(2)


def load_evals(folder, wanted):
    evals = {}
    eval_dir = os.path.join(folder, "eval")
    if not os.path.isdir(eval_dir):
        fail(f"no eval folder in '{folder}'")
    for name in sorted(os.listdir(eval_dir)):
        if not name.endswith(".json"):
            continue
        policy = name[:-5]
        if wanted and policy not in wanted:
            continue
        path = os.path.join(eval_dir, name)
        try:
            with open(path) as f:
                doc = json.load(f)
        except (OSError, ValueError) as e:
            fail(f"cannot read '{path}': {e}")
        if doc.get("command") != "eval":
            fail(f"'{path}' is not a `cpsdrive eval --json` document")
        evals[policy] = doc
        if "reference" in doc and "reference" not in evals:
            evals["reference"] = doc["reference"]
    if not evals:
        fail(f"no eval documents in '{eval_dir}'")
    missing = [p for p in wanted if p not in evals]
    if missing:
        fail(f"no eval document for {', '.join(missing)} in '{eval_dir}'")
    return evals


def value(doc, weather, key):
    part = doc if weather == "all" else doc.get(weather)
    if part is None or key not in part:
        return None, None
    sd = part.get(key + "_sd")
    return part[key], sd


def save(fig, path):
    tmp = path + ".tmp-%d.png" % os.getpid()
    fig.savefig(tmp, dpi=110, bbox_inches="tight")
    os.replace(tmp, path)


def bar_figure(plt, evals, key, ylabel, path, order):
    groups = [w for w in WEATHERS if any(value(evals[p], w, key)[0] is not None for p in order)] + ["all"]
    width = 0.8 / max(1, len(order))
    fig, ax = plt.subplots(figsize=(8, 4.2))
    for k, policy in enumerate(order):
        xs, ys, es = [], [], []
        for g, w in enumerate(groups):
            v, sd = value(evals[policy], w, key)
            if v is None:
                continue
            xs.append(g + (k - (len(order) - 1) / 2) * width)
            ys.append(v)
            es.append(sd or 0.0)
        ax.bar(xs, ys, width, yerr=es if any(es) else None, capsize=3, label=LABELS.get(policy, policy))
    ax.set_xticks(range(len(groups)))
    ax.set_xticklabels(groups)
    ax.set_xlabel("weather")
    ax.set_ylabel(ylabel)
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8, bbox_to_anchor=(1.01, 1.0), loc="upper left")  # beside the bars, never on them
    save(fig, path)
    plt.close(fig)


def learning_curves(plt, folder, path):
    runs_dir = os.path.join(folder, "runs")
    if not os.path.isdir(runs_dir):
        return False
    fig, ax = plt.subplots(figsize=(8, 4.2))
    drawn = False
    for run in sorted(os.listdir(runs_dir)):
        p = os.path.join(runs_dir, run, "progress.csv")
        if not os.path.isfile(p):
            continue
        xs, ys = [], []
        with open(p) as f:
            for row in csv.DictReader(f):
                try:
                    xs.append(float(row["env_steps"]) / 1e6)
                    ys.append(float(row["recent_mean_return"]))
                except (KeyError, ValueError):
                    fail(f"'{p}' is not a `cpsdrive train` progress.csv")
        if xs:
            ax.plot(xs, ys, label=LABELS.get(run, run))
            drawn = True
    if not drawn:
        plt.close(fig)
        return False
    ax.set_xlabel("environment steps (millions)")
    ax.set_ylabel("mean return of the last 100 training episodes")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, path)
    plt.close(fig)
    return True


def read_validation(path):
    rows = []
    with open(path) as f:
        for row in csv.DictReader(f):
            try:
                rows.append({k: float(row[k]) for k in ("env_steps", "collision_rate", "behaviour_similarity",
                                                         "overestimation", "mean_predicted_q")})
            except (KeyError, ValueError):
                fail(f"'{path}' is not a `cpsdrive train` validation.csv")
    return rows


def validation_curves(plt, folder, path):
    """Per run, from runs/*/validation.csv: the greedy network's collision rate, behaviour similarity
    and overestimation (predicted Q minus the realized discounted return) over the course of training."""
    runs_dir = os.path.join(folder, "runs")
    if not os.path.isdir(runs_dir):
        return False
    curves = {}
    for run in sorted(os.listdir(runs_dir)):
        p = os.path.join(runs_dir, run, "validation.csv")
        if os.path.isfile(p):
            rows = read_validation(p)
            if rows:
                curves[run] = rows
    if not curves:
        return False
    fig, axes = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    for run, rows in curves.items():
        xs = [r["env_steps"] / 1e6 for r in rows]
        label = LABELS.get(run, run)
        axes[0].plot(xs, [r["collision_rate"] for r in rows], label=label)
        axes[1].plot(xs, [r["behaviour_similarity"] for r in rows], label=label)
        axes[2].plot(xs, [r["overestimation"] for r in rows], label=label)
    axes[0].set_ylabel("collision rate")
    axes[1].set_ylabel("behaviour similarity")
    axes[2].set_ylabel("overestimation\n(predicted Q - realized return)")
    axes[2].axhline(0.0, color="black", linewidth=0.8)
    axes[2].set_yscale("symlog", linthresh=1.0)  # runs differ by orders of magnitude
    axes[2].set_xlabel("environment steps (millions)")
    axes[0].set_title("validation of the greedy network during training (held-out seeds)")
    for ax in axes:
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    save(fig, path)
    plt.close(fig)
    return True


def overestimation(plt, evals, path, order):
    have = [p for p in order if "mean_predicted_q" in evals[p] and evals[p].get("q_samples", 0) > 0]
    if not have:
        return False
    fig, ax = plt.subplots(figsize=(6, 4))
    xs = range(len(have))
    ax.bar([x - 0.2 for x in xs], [evals[p]["mean_predicted_q"] for p in have], 0.4, label="predicted Q(s, a)")
    ax.bar([x + 0.2 for x in xs], [evals[p]["mean_discounted_return"] for p in have], 0.4,
           label="realized discounted return")
    ax.set_xticks(list(xs))
    ax.set_xticklabels([LABELS.get(p, p) for p in have], fontsize=8)
    ax.set_ylabel("value (reward units)")
    ax.set_title("overestimation: predicted Q against the return then obtained")
    ax.grid(axis="y", alpha=0.3)
    ax.legend(fontsize=8)
    save(fig, path)
    plt.close(fig)
    return True


def write_tables(evals, order, folder):
    keys = [k for k, _, _ in FIGURES] + ["mean_speed_mps", "speed_ratio", "overestimation"]
    rows = []
    for policy in order:
        for w in WEATHERS + ("all",):
            vals = [value(evals[policy], w, k)[0] for k in keys]
            if all(v is None for v in vals):
                continue
            rows.append([policy, w] + ["" if v is None else v for v in vals])
    csv_path = os.path.join(folder, "metrics.csv")
    tmp = csv_path + ".tmp-%d" % os.getpid()
    with open(tmp, "w", newline="") as f:
        wr = csv.writer(f)
        wr.writerow(["policy", "weather"] + keys)
        wr.writerows(rows)
    os.replace(tmp, csv_path)
    md_path = os.path.join(folder, "metrics.md")
    tmp = md_path + ".tmp-%d" % os.getpid()
    with open(tmp, "w") as f:
        f.write("| policy | weather | " + " | ".join(keys) + " |\n")
        f.write("|" + " --- |" * (len(keys) + 2) + "\n")
        for r in rows:
            cells = [LABELS.get(r[0], r[0]), r[1]] + [f"{v:.3f}" if isinstance(v, float) else str(v) for v in r[2:]]
            f.write("| " + " | ".join(cells) + " |\n")
    os.replace(tmp, md_path)


def main(argv):
    args = argv[1:]
    wanted = []
    if "--policies" in args:
        i = args.index("--policies")
        if i + 1 >= len(args):
            fail("--policies needs a comma-separated list")
        wanted = [p for p in args[i + 1].split(",") if p]
        del args[i:i + 2]
    if len(args) != 1 or args[0].startswith("-"):
        fail("usage: plot-figures.py RESULTS [--policies ddqn,dqn,...]")
    folder = args[0]
    evals = load_evals(folder, wanted)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        fail("matplotlib is missing (apt-get install python3-matplotlib)")
    order = wanted or [p for p in evals if p != "reference"]
    if "reference" in evals and "reference" not in order:
        order = order + ["reference"]
    out = os.path.join(folder, "figures")
    os.makedirs(out, exist_ok=True)
    for key, ylabel, name in FIGURES:
        bar_figure(plt, evals, key, ylabel, os.path.join(out, name), order)
    made = [name for _, _, name in FIGURES]
    if learning_curves(plt, folder, os.path.join(out, "learning_curves.png")):
        made.append("learning_curves.png")
    if overestimation(plt, evals, os.path.join(out, "overestimation.png"), [p for p in order if p != "reference"]):
        made.append("overestimation.png")
    if validation_curves(plt, folder, os.path.join(out, "validation_curves.png")):
        made.append("validation_curves.png")
    write_tables(evals, order, out)
    print(f"plot-figures: {len(made)} figures and metrics.csv/.md in {out}: {', '.join(made)}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
