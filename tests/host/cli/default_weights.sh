#!/bin/sh
# The committed default weights (host/weights/) reproduce their recorded evaluation bit for bit: the
# same `cpsdrive eval` on the same small fixed seed set gives the same metrics as the file recorded
# beside the weights (host/weights/<network>.eval.json, written by scripts/record-default-weights.sh).
# Usage: default_weights.sh path/to/cpsdrive path/to/weights.img path/to/recorded.eval.json NETWORK
set -eu
cpsdrive=$1
weights=$2
recorded=$3
network=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The recorded command line is in the file itself, so the test and the recording cannot drift apart.
args=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["reproduce_with"])' "$recorded")
# shellcheck disable=SC2086  # the recorded arguments are words
"$cpsdrive" eval --weights "$weights" --network "$network" $args --quiet --json > "$work/now.json"
/usr/bin/python3 - "$recorded" "$work/now.json" <<'PY'
import json, sys
recorded, now = (json.load(open(p)) for p in sys.argv[1:3])
keys = ["episodes", "collision_rate", "behaviour_similarity", "distance_m", "speed_std", "total_reward",
        "timesteps", "mean_speed_mps", "speed_ratio", "ends", "mean_predicted_q", "mean_discounted_return"]
bad = []
for scope in [None, "clear", "rain", "fog"]:
    r = recorded if scope is None else recorded[scope]
    n = now if scope is None else now[scope]
    for k in keys:
        if k in r and r[k] != n.get(k):
            bad.append(f"{scope or 'all'}.{k}: recorded {r[k]!r}, now {n.get(k)!r}")
if bad:
    sys.exit("default weights do not reproduce their recorded metrics:\n  " + "\n  ".join(bad))
print(f"default weights reproduce {len(keys)} metrics x 4 scopes")
PY
