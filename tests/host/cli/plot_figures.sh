#!/bin/sh
# scripts/plot-figures.py on a real (small) experiment folder: a short training run with validation, its
# evaluation beside the reference driver, and an untrained network. Every figure is a PNG, the numbers
# in metrics.csv are the eval documents' own, and bad input exits 2 naming the problem.
# Usage: plot_figures.sh path/to/cpsdrive path/to/scripts/plot-figures.py
set -eu
cpsdrive=$1
plot=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "plot_figures: $*" >&2; exit 1; }
mkdir -p "$work/res/runs" "$work/res/eval"
"$cpsdrive" train --steps 30000 --learning-starts 5000 --envs 4 --max-steps 400 --eval-every 10000 \
  --eval-episodes 1 --out "$work/res/runs/ddqn" --quiet > /dev/null
# gamma 0.9: a 50-step discount horizon, so 400-step episodes give overestimation samples.
"$cpsdrive" eval --weights "$work/res/runs/ddqn/weights.img" --episodes 2 --max-steps 400 --q-episodes 1 --gamma 0.9 \
  --quiet --json > "$work/res/eval/ddqn.json"
"$cpsdrive" eval --untrained --episodes 2 --max-steps 400 --q-episodes 1 --gamma 0.9 --no-reference --quiet --json \
  > "$work/res/eval/untrained.json"
/usr/bin/python3 "$plot" "$work/res" > "$work/out" || fail "plot-figures failed: $(cat "$work/out")"
for f in fig5_collision_rate fig6_behaviour_similarity fig7_distance fig8_speed_regulation fig9_total_reward \
         fig10_timesteps learning_curves overestimation validation_curves; do
  png="$work/res/figures/$f.png"
  [ -s "$png" ] || fail "no $f.png"
  [ "$(head -c 8 "$png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "$f.png is not a PNG"
done
ls "$work/res/figures" | grep -q tmp && fail "a temporary file was left"
# metrics.csv holds the eval document's collision rate for ddqn over all weathers, unchanged.
want=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["collision_rate"])' "$work/res/eval/ddqn.json")
got=$(awk -F, '$1 == "ddqn" && $2 == "all" {print $3}' "$work/res/figures/metrics.csv")
[ "$want" = "$got" ] || fail "metrics.csv has collision rate '$got' for ddqn, the eval document '$want'"
grep -q '^reference,all,' "$work/res/figures/metrics.csv" || fail "no reference row in metrics.csv"
# Bad input: exit 2 with the problem named.
rc=0
/usr/bin/python3 "$plot" "$work/nothing" 2> "$work/err" || rc=$?
[ "$rc" -eq 2 ] && grep -q "no eval folder" "$work/err" || fail "a missing folder: rc $rc, $(cat "$work/err")"
printf '{"command": "drive"}' > "$work/res/eval/bad.json"
rc=0
/usr/bin/python3 "$plot" "$work/res" 2> "$work/err" || rc=$?
[ "$rc" -eq 2 ] && grep -q "bad.json' is not a \`cpsdrive eval --json\` document" "$work/err" ||
  fail "a foreign JSON: rc $rc, $(cat "$work/err")"
echo "plot_figures: ok"
