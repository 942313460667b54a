#!/usr/bin/env bash
# Commit a trained network as a default: copy its weight image, its settings (config.toml) and its
# training summary into host/weights/, and record its evaluation on a small fixed seed set, which
# tests/host/cli/default_weights.sh then reproduces bit for bit in every test run.
# Usage: scripts/record-default-weights.sh NETWORK RUN_DIR
#   NETWORK: default16 or paper12; RUN_DIR: a `cpsdrive train --out` folder of that network.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -eq 2 ] || { echo "usage: record-default-weights.sh NETWORK RUN_DIR" >&2; exit 2; }
network=$1
run=$2
case "$network" in default16|paper12) ;; *) echo "record-default-weights: NETWORK must be default16 or paper12" >&2; exit 2 ;; esac
for f in weights.img config.toml train.json; do
  [ -f "$run/$f" ] || { echo "record-default-weights: '$run/$f' is missing" >&2; exit 2; }
done
grep -q "^network = $network\$" "$run/config.toml" ||
  { echo "record-default-weights: '$run' was not trained with --network $network" >&2; exit 2; }
cpsdrive=build/default/host/cpsdrive
[ -x "$cpsdrive" ] || { echo "record-default-weights: build first (scripts/build.sh default)" >&2; exit 1; }
# The recorded seed set: 5 episodes per weather from the eval default seed base (unseen in training).
reproduce="--episodes 5 --q-episodes 2 --no-reference"
mkdir -p host/weights
cp "$run/weights.img" "host/weights/$network.img.tmp" && mv "host/weights/$network.img.tmp" "host/weights/$network.img"
cp "$run/config.toml" "host/weights/$network.toml"
# train.json names the run's own weight file: name the committed one instead (no machine's paths).
/usr/bin/python3 -c '
import json, sys
doc = json.load(open(sys.argv[1]))
doc["weights"] = "host/weights/" + sys.argv[2] + ".img"
json.dump(doc, open(sys.argv[3], "w"), indent=2)
open(sys.argv[3], "a").write("\n")' "$run/train.json" "$network" "host/weights/$network.train.json"
# shellcheck disable=SC2086
"$cpsdrive" eval --weights "host/weights/$network.img" --network "$network" $reproduce --quiet --json |
  /usr/bin/python3 -c '
import json, sys
doc = json.load(sys.stdin)
doc["reproduce_with"] = sys.argv[1]
doc["weights"] = "host/weights/" + sys.argv[2] + ".img"
doc.pop("wall_seconds", None)
json.dump(doc, sys.stdout, indent=2, sort_keys=True)
print()' "$reproduce" "$network" > "host/weights/$network.eval.json.tmp"
mv "host/weights/$network.eval.json.tmp" "host/weights/$network.eval.json"
echo "record-default-weights: host/weights/$network.{img,toml,train.json,eval.json}"
