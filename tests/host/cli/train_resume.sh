#!/bin/sh
# `cpsdrive train`'s configuration files, checkpoints and interruption (docs/training.md):
#  - config.toml, which every run writes, read back with --config trains the same network;
#  - validation (--eval-every) picks weights.img without changing the training (last.img);
#  - a run resumed from its checkpoint ends with the same bytes as the one that never stopped;
#  - SIGINT stops a run with exit 130 and a checkpoint, which resumes;
#  - a resume with other settings, and bad configuration files, are refused by name.
# Usage: train_resume.sh path/to/cpsdrive
set -eu
cpsdrive=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "train_resume: $*" >&2; exit 1; }
same() { cmp -s "$1" "$2" || fail "$1 and $2 differ ($3)"; }
# progress.csv without its steps/s column (a wall-clock rate)
rates_out() { cut -d, -f1-5,7- "$1"; }

cat > "$work/small.toml" <<'TOML'
# a small run: 4 envs of 300-step episodes (small enough for the ASan build too)
[train]
steps = 16000
learning-starts = 2000
eval-every = 8000
eval-episodes = 1
select-episodes = 2
envs = 4
max-steps = 300
TOML
"$cpsdrive" train --config "$work/small.toml" --out "$work/a" --quiet > /dev/null
for f in weights.img last.img backend.state episodes.csv progress.csv validation.csv config.toml train.json; do
  [ -s "$work/a/$f" ] || fail "train did not write $f"
done
[ "$(wc -l < "$work/a/validation.csv")" -eq 3 ] || fail "expected a header and 2 validation rows"
grep -q '^lr = 0.0001$' "$work/a/config.toml" || fail "config.toml lacks the default lr"
grep -q '^steps = 16000$' "$work/a/config.toml" || fail "config.toml lacks the file's steps"

# 1. The written config trains the same network.
"$cpsdrive" train --config "$work/a/config.toml" --out "$work/b" --quiet > /dev/null
same "$work/a/last.img" "$work/b/last.img" "config.toml read back"
same "$work/a/weights.img" "$work/b/weights.img" "config.toml read back"
# A flag on the command line wins over the file.
"$cpsdrive" train --config "$work/small.toml" --lr 0.001 --out "$work/lr" --quiet > /dev/null
grep -q '^lr = 0.001$' "$work/lr/config.toml" || fail "--lr on the command line did not win over the file"
cmp -s "$work/a/last.img" "$work/lr/last.img" && fail "another lr trained the same network"

# eval reads the run's config.toml: the task's settings (max-steps 300 here) and the network, nothing
# of train's own (steps, lr, ...).
"$cpsdrive" eval --config "$work/a/config.toml" --weights "$work/a/weights.img" --episodes 1 --q-episodes 0 \
  --no-reference --quiet --json > "$work/eval.json"
/usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); sys.exit(0 if d["timesteps"] <= 300 else 1)' \
  "$work/eval.json" || fail "eval --config did not take the run's max-steps"
printf '[train]\nsteps = 5\n[drive]\n' > "$work/mixed.toml"
if "$cpsdrive" eval --config "$work/mixed.toml" --untrained --episodes 1 --quiet 2> "$work/err"; then
  fail "eval accepted a [drive] section"
fi
grep -q "section \[drive\] is not this command's" "$work/err" || fail "eval [drive]: $(cat "$work/err")"

# 2. Validation does not perturb training.
"$cpsdrive" train --config "$work/small.toml" --eval-every 0 --out "$work/noval" --quiet > /dev/null
same "$work/a/last.img" "$work/noval/last.img" "validation changed the training"

# 3. Checkpoint at 8000 (the only one of a 16000-step run), resume into another folder.
"$cpsdrive" train --config "$work/small.toml" --checkpoint-every 8000 --out "$work/c" --quiet > /dev/null
same "$work/a/last.img" "$work/c/last.img" "checkpointing changed the training"
[ -s "$work/c/checkpoint.bin" ] || fail "no checkpoint.bin"
"$cpsdrive" train --config "$work/small.toml" --resume "$work/c/checkpoint.bin" --out "$work/d" --quiet > /dev/null
for f in weights.img last.img backend.state episodes.csv validation.csv; do
  same "$work/a/$f" "$work/d/$f" "resumed run"
done
rates_out "$work/a/progress.csv" > "$work/pa"
rates_out "$work/d/progress.csv" > "$work/pd"
same "$work/pa" "$work/pd" "resumed progress.csv"

# 4. SIGINT: exit 130, a checkpoint and the hint, no final outputs; the checkpoint resumes (and a
#    resumed run stops the same way). Bit-identity after a stop is the C++ tests' (test_checkpoint.cpp:
#    the stop flag, then save and restore); here the run is long, so the signal always lands mid-run.
#    It is sent once a progress line is out (the handler is installed by then).
interrupt_after_progress() {  # interrupt_after_progress ERR_FILE PID
  tries=0
  until grep -q '^train: [0-9]*/3000000 steps' "$1"; do
    tries=$((tries + 1))
    [ "$tries" -lt 1200 ] || fail "no progress line within 120 s"
    sleep 0.1
  done
  kill -INT "$2"
  rc=0
  wait "$2" || rc=$?
  [ "$rc" -eq 130 ] || fail "an interrupted train exited $rc, expected 130: $(tail -3 "$1")"
}
"$cpsdrive" train --config "$work/small.toml" --steps 3000000 --eval-every 0 --out "$work/long" \
  > /dev/null 2> "$work/long.err" &
interrupt_after_progress "$work/long.err" $!
grep -q 'interrupted at [0-9]* steps; resume with --resume' "$work/long.err" || fail "no resume hint on stderr"
[ -s "$work/long/checkpoint.bin" ] || fail "no checkpoint after SIGINT"
[ -e "$work/long/weights.img" ] && fail "an interrupted run wrote final outputs"
first=$(sed -n 's/.*interrupted at \([0-9]*\) steps.*/\1/p' "$work/long.err")
cp "$work/long/checkpoint.bin" "$work/first.bin"
"$cpsdrive" train --config "$work/small.toml" --steps 3000000 --eval-every 0 --resume "$work/first.bin" \
  --out "$work/long" > /dev/null 2> "$work/long2.err" &
interrupt_after_progress "$work/long2.err" $!
grep -q "resumed from .*first.bin at $first steps" "$work/long2.err" || fail "not resumed at $first: $(head -2 "$work/long2.err")"
second=$(sed -n 's/.*interrupted at \([0-9]*\) steps.*/\1/p' "$work/long2.err")
[ "$second" -gt "$first" ] || fail "the resumed run did not go on ($first, then $second)"

# A resume with another total or another traffic is another run: refused, naming the setting.
if "$cpsdrive" train --config "$work/small.toml" --eval-every 0 --resume "$work/long/checkpoint.bin" \
     --out "$work/x" --quiet 2> "$work/err"; then
  fail "a resume with other settings was accepted"
fi
grep -q "total_timesteps=3000000" "$work/err" || fail "the refused resume did not name the setting: $(cat "$work/err")"
if "$cpsdrive" train --config "$work/small.toml" --steps 3000000 --eval-every 0 --traffic 2 \
     --resume "$work/long/checkpoint.bin" --out "$work/x" --quiet 2> "$work/err"; then
  fail "a resume with another traffic was accepted"
fi
grep -q "traffic = 6" "$work/err" || fail "the refused resume did not name traffic: $(cat "$work/err")"

# 5. Corrupt checkpoints and bad configuration files: clear errors, non-zero exits.
printf 'garbage' > "$work/bad.bin"
if "$cpsdrive" train --config "$work/small.toml" --resume "$work/bad.bin" --out "$work/x" --quiet 2> "$work/err"; then
  fail "a garbage checkpoint was accepted"
fi
grep -q "trainer checkpoint" "$work/err" || fail "garbage checkpoint: $(cat "$work/err")"
bad_config() {  # bad_config "file text" "expected message"
  printf '%s\n' "$1" > "$work/bad.toml"
  rc=0
  "$cpsdrive" train --config "$work/bad.toml" --out "$work/x" --quiet > /dev/null 2> "$work/err" || rc=$?
  [ "$rc" -eq 2 ] || fail "config '$1' exited $rc, expected 2"
  grep -qF -- "$2" "$work/err" || fail "config '$1': expected '$2' in: $(cat "$work/err")"
}
bad_config 'frobnicate = 3' "bad.toml:1: unknown setting 'frobnicate'"
bad_config 'lr = fast' "--lr"
bad_config 'lr 0.1' "bad.toml:1: expected 'name = value'"
bad_config '--lr = 0.1' "is not a setting name"
bad_config "$(printf 'steps = 10\nsteps = 20')" "bad.toml:2: 'steps' is set twice"
bad_config '[eval]' "section [eval] is not this command's"
bad_config 'per = maybe' "'per' is a switch"
rc=0
"$cpsdrive" train --config "$work/missing.toml" --out "$work/x" 2> "$work/err" || rc=$?
[ "$rc" -eq 2 ] && grep -q "missing.toml.*cannot open" "$work/err" || fail "a missing config: rc $rc, $(cat "$work/err")"
echo "train_resume: ok"
