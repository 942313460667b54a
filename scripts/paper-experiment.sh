#!/usr/bin/env bash
# The paper's experiment end to end: train the driving controller in every configuration the README's
# table compares, evaluate each on unseen seeds in every weather beside the reference driver, and draw
# the paper's figures (scripts/plot-figures.py). Everything goes into one results folder:
#   runs/<name>/   cpsdrive train --out (weights.img, progress.csv, episodes.csv, train.json)
#   eval/<name>.json   cpsdrive eval --json (the reference driver inside ddqn.json)
#   figures/       fig5..fig10, learning_curves.png, overestimation.png, metrics.csv, metrics.md
# Configurations: ddqn (the default), dqn (plain DQN target), ddqn_paper12 (the paper's 12 inputs),
# ddqn_fixed (trained through the fixed-point kernel), and the untrained network as a yardstick.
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

# name | train flags (the eval gets the network flag too)
configs=(
  "ddqn|"
  "dqn|--algo dqn"
  "ddqn_paper12|--network paper12"
  "ddqn_fixed|--backend fixed --n-step 1"
)
wanted() { [ -z "$only" ] || [[ ",$only," == *",$1,"* ]]; }
network_of() { [[ "$1" == *"--network paper12"* ]] && echo "--network paper12" || echo ""; }

for c in "${configs[@]}"; do
  name="${c%%|*}"
  flags="${c#*|}"
  wanted "$name" || continue
  echo "=== $name: train ($flags${steps:+ --steps $steps})"
  # shellcheck disable=SC2086
  "$cpsdrive" train $flags ${steps:+--steps "$steps"} --out "$out/runs/$name"
  echo "=== $name: eval ($episodes episodes per weather)"
  ref_flag="--no-reference"
  [ "$name" = ddqn ] && ref_flag=""
  backend_flag=""
  [[ "$flags" == *"--backend fixed"* ]] && backend_flag="--backend fixed"
  # shellcheck disable=SC2046,SC2086
  "$cpsdrive" eval --weights "$out/runs/$name/weights.img" $(network_of "$flags") $backend_flag \
    --episodes "$episodes" $ref_flag --json > "$out/eval/$name.json.tmp"
  mv "$out/eval/$name.json.tmp" "$out/eval/$name.json"
done
if wanted untrained; then
  echo "=== untrained network: eval"
  "$cpsdrive" eval --untrained --init-seed 0 --episodes "$episodes" --no-reference --json > "$out/eval/untrained.json.tmp"
  mv "$out/eval/untrained.json.tmp" "$out/eval/untrained.json"
fi
/usr/bin/python3 scripts/plot-figures.py "$out"
