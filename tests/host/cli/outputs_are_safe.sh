#!/bin/sh
# Output files as the commands treat them (issue 9, base/atomic_file.hpp's rule): a refused run of
# any command that writes a file (drive, render, record, eval, train, can-dump, can-bench, the C-sim
# bench) leaves an existing output untouched, an unwritable output is an error naming it, a replaced
# file keeps its mode, a FIFO stays a FIFO and gets the data, a directory is refused by name, and no
# temp file is ever left beside the output.
# Usage: outputs_are_safe.sh path/to/cpsdrive path/to/cpsdrive-hls-csim
set -eu
cpsdrive=$1
csim=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "outputs_are_safe: $*" >&2; exit 1; }
no_temp_files() { ! ls "$work" | grep -q '\.tmp'; }

# 1. can-dump that cannot open its interface (no such interface here, or no CAN at all) must not
#    truncate the log it was asked to write.
printf 'keep me\n' > "$work/old.log"
if "$cpsdrive" can-dump --interface nosuchcan9 --out "$work/old.log" 2> "$work/err"; then
  fail "can-dump on a missing interface exited 0"
fi
[ "$(cat "$work/old.log")" = "keep me" ] || fail "can-dump truncated the existing log before failing"

# 2. drive replaces an existing 0600 file and keeps its mode.
printf 'old\n' > "$work/demo.csv"
chmod 600 "$work/demo.csv"
"$cpsdrive" drive --steps 20 --quiet --out "$work/demo.csv" > /dev/null
[ "$(stat -c %a "$work/demo.csv")" = 600 ] || fail "drive reset the mode to $(stat -c %a "$work/demo.csv")"
head -1 "$work/demo.csv" | grep -q ',' || fail "drive did not write its CSV"

# 3. drive into a FIFO: the reader gets the CSV, the FIFO is still a FIFO.
mkfifo "$work/pipe"
cat "$work/pipe" > "$work/from_pipe" &
reader=$!
"$cpsdrive" drive --steps 20 --quiet --out "$work/pipe" > /dev/null
wait "$reader"
[ -p "$work/pipe" ] || fail "drive replaced the FIFO with a regular file"
cmp -s "$work/from_pipe" "$work/demo.csv" || fail "the FIFO's reader got something else than the file"

# 4. A directory as the output is refused by name, exit 1, nothing written into it.
mkdir "$work/dir"
if "$cpsdrive" drive --steps 5 --quiet --out "$work/dir" 2> "$work/err"; then fail "drive into a directory exited 0"; fi
grep -q "dir': is a directory" "$work/err" || fail "unclear error for a directory: $(cat "$work/err")"
if "$csim" --states 10 --dump "$work/dir" > /dev/null 2> "$work/err"; then fail "csim --dump into a directory passed"; fi
[ -z "$(ls "$work/dir")" ] || fail "something was written into the directory"

# 5. Every command that writes a file, refused (bad command line: exit 2; runtime failure: exit 1),
#    leaves the existing output as it was: same bytes, same mode, same modification time.
keeps() {  # keeps EXPECTED_EXIT FILE COMMAND...: run COMMAND, then check its exit code and FILE.
  expected=$1 file=$2
  shift 2
  before=$(stat -c '%a %Y %s' "$file")
  cp "$file" "$work/expected"
  set +e
  "$@" > /dev/null 2> "$work/err"
  code=$?
  set -e
  [ "$code" = "$expected" ] || fail "'$*' exited $code, expected $expected: $(cat "$work/err")"
  [ -s "$work/err" ] || fail "'$*' failed without a message"
  cmp -s "$file" "$work/expected" || fail "'$*' changed $file"
  [ "$(stat -c '%a %Y %s' "$file")" = "$before" ] || fail "'$*' touched $file"
}
printf 'previous output\n' > "$work/kept"
chmod 640 "$work/kept"
touch -d '2020-01-01 00:00:00' "$work/kept"
keeps 2 "$work/kept" "$cpsdrive" drive --steps 0 --out "$work/kept"
keeps 2 "$work/kept" "$cpsdrive" drive --weather snow --out "$work/kept"
keeps 2 "$work/kept" "$cpsdrive" drive --track nowhere --out "$work/kept"
keeps 2 "$work/kept" "$cpsdrive" can-dump --seconds -1 --out "$work/kept"
keeps 1 "$work/kept" "$cpsdrive" can-dump --interface nosuchcan9 --out "$work/kept"
keeps 2 "$work/kept" "$cpsdrive" can-bench --round-trips 0 --json-file "$work/kept"
keeps 1 "$work/kept" "$cpsdrive" can-bench --interface nosuchcan9 --round-trips 4 --json-file "$work/kept"
keeps 2 "$work/kept" "$cpsdrive" record --steps 0 --out "$work/kept"
keeps 2 "$work/kept" "$cpsdrive" record --weather fog,fog --out "$work/kept"
keeps 2 "$work/kept" "$cpsdrive" eval --episodes 0 --untrained --csv "$work/kept"
keeps 1 "$work/kept" "$cpsdrive" eval --weights "$work/no-such.img" --episodes 1 --csv "$work/kept"
keeps 1 "$work/kept" "$cpsdrive" eval --weights "$work/kept" --episodes 1 --csv "$work/kept"
keeps 2 "$work/kept" "$csim" --states 0 --dump "$work/kept"
keeps 2 "$work/kept" "$csim" --perturb-golden 90000:1 --dump "$work/kept"
mkdir "$work/frames"
cp "$work/kept" "$work/frames/frame_00000.png"
cp "$work/kept" "$work/frames/overview.png"
touch -d '2020-01-01 00:00:00' "$work/frames/frame_00000.png" "$work/frames/overview.png"
for frame in frame_00000.png overview.png; do
  keeps 2 "$work/frames/$frame" "$cpsdrive" render --steps 5 --size 1x1 --out "$work/frames"
  keeps 2 "$work/frames/$frame" "$cpsdrive" render --steps 5 --every 0 --out "$work/frames"
done

# train refuses a bad line or unreadable demonstrations before it writes into --out.
mkdir "$work/run"
cp "$work/kept" "$work/run/weights.img"
touch -d '2020-01-01 00:00:00' "$work/run/weights.img"
keeps 2 "$work/run/weights.img" "$cpsdrive" train --steps 1000 --envs 0 --out "$work/run"
keeps 1 "$work/run/weights.img" "$cpsdrive" train --steps 1000 --demos "$work/kept" --quiet --out "$work/run"

# 6. Output files that cannot be written are errors that name the file: exit 1, never 0.
# (The C-sim bench reports every check, this one too, on stdout: the name may be on either stream.)
write_fails() {  # write_fails WHAT COMMAND...
  what=$1
  shift
  if "$@" > "$work/out" 2> "$work/err"; then fail "'$*' exited 0 writing to $what"; fi
  cat "$work/out" "$work/err" | grep -q "$what" || fail "'$*' did not name $what: $(cat "$work/err")"
}
write_fails /dev/full "$cpsdrive" drive --steps 5 --quiet --out /dev/full
write_fails /dev/full "$csim" --states 3 --dump /dev/full
write_fails "$work/kept/sub" "$cpsdrive" render --steps 5 --quiet --out "$work/kept/sub"
write_fails "$work/no/such/dir/x.csv" "$cpsdrive" drive --steps 5 --quiet --out "$work/no/such/dir/x.csv"
write_fails /dev/full "$cpsdrive" record --steps 50 --quiet --out /dev/full
write_fails /dev/full "$cpsdrive" eval --untrained --episodes 1 --weather clear --max-steps 20 --q-episodes 0 --quiet \
  --csv /dev/full

no_temp_files || fail "temp files left: $(ls "$work")"
echo "outputs_are_safe: ok"
