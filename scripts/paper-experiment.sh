#!/usr/bin/env bash
# The paper's experiment end to end (docs/training.md, "Results"): train the driving controller in
# every configuration of the results table, evaluate each on unseen seeds in every weather beside the
# reference driver, and draw the paper's figures (scripts/plot-figures.py). Into one results folder:
#   demos.bin          cpsdrive record: ten hours of the reference driver (for ddqn_demos)
#   runs/<name>/       cpsdrive train --out (weights.img, validation.csv, progress.csv, config.toml, ...)
#   eval/<name>.json   cpsdrive eval --json (each with the reference driver on the same seeds)
#   figures/           fig5..fig10, learning_curves.png, validation_curves.png, overestimation.png,
#                      metrics.csv, metrics.md
# Configurations: ddqn, ddqn_s1, ddqn_s2 (the defaults, seeds 0-2), dqn, dqn_s1, dqn_s2 (plain DQN),
# ddqn_paper12 (the paper's 12 inputs), ddqn_demos (DQfD on the recorded demonstrations), ddqn_fixed
# (trained through the fixed-point kernel), and as yardsticks the untrained network and the reference
# driver rounded to the nine actions. About 40 minutes on 2 cores (the fixed-point run is 9 of them).
# Usage: scripts/paper-experiment.sh [--out DIR] [--steps N] [--episodes N] [--only a,b,...]
#   (defaults: results/, the train command's default steps, 100 episodes per weather)
set -euo pipefail
cd "$(dirname "$0")/.."
out=results
steps=""
episodes=100
only=""
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --episodes) episodes="$2"; shift 2 ;;
    --only) only="$2"; shift 2 ;;
    *) echo "paper-experiment: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
case "$episodes" in ''|*[!0-9]*) echo "paper-experiment: --episodes must be a whole number" >&2; exit 2 ;; esac
if [ -n "$steps" ]; then
  case "$steps" in *[!0-9]*) echo "paper-experiment: --steps must be a whole number" >&2; exit 2 ;; esac
fi
cpsdrive=build/default/host/cpsdrive
[ -x "$cpsdrive" ] || { echo "paper-experiment: build first (scripts/build.sh default)" >&2; exit 1; }
mkdir -p "$out/runs" "$out/eval"

# name | train flags
configs=(
  "ddqn|"
  "ddqn_s1|--seed 1"
  "ddqn_s2|--seed 2"
  "dqn|--algo dqn"
  "dqn_s1|--algo dqn --seed 1"
  "dqn_s2|--algo dqn --seed 2"
  "ddqn_paper12|--network paper12"
  "ddqn_demos|--demos $out/demos.bin --pretrain-steps 20000 --margin 0.5 --demo-fraction 0.5"
  "ddqn_fixed|--backend fixed --n-step 1 --lr 0.01"
)
wanted() { [ -z "$only" ] || [[ ",$only," == *",$1,"* ]]; }
# An output appears only when it is complete (a temp name, then renamed).
json_to() { "$@" > "$json_target.tmp" && mv "$json_target.tmp" "$json_target"; }

if wanted ddqn_demos && [ ! -f "$out/demos.bin" ]; then
  echo "=== record: ten hours of the reference driver"
  "$cpsdrive" record --steps 1800000 --out "$out/demos.bin"
fi
for c in "${configs[@]}"; do
  name="${c%%|*}"
  flags="${c#*|}"
  wanted "$name" || continue
  echo "=== $name: train ($flags${steps:+ --steps $steps})"
  # shellcheck disable=SC2086
  "$cpsdrive" train $flags ${steps:+--steps "$steps"} --out "$out/runs/$name"
  echo "=== $name: eval ($episodes episodes per weather)"
  json_target="$out/eval/$name.json" json_to "$cpsdrive" eval --config "$out/runs/$name/config.toml" \
    --weights "$out/runs/$name/weights.img" --episodes "$episodes" --json
done
if wanted untrained; then
  echo "=== untrained network: eval"
  json_target="$out/eval/untrained.json" json_to "$cpsdrive" eval --untrained --init-seed 0 \
    --episodes "$episodes" --no-reference --json
fi
if wanted reference_discrete; then
  echo "=== the reference driver rounded to the nine actions: eval"
  json_target="$out/eval/reference_discrete.json" json_to "$cpsdrive" eval --policy reference-discrete \
    --episodes "$episodes" --no-reference --json
fi
/usr/bin/python3 scripts/plot-figures.py "$out"
