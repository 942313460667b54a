#!/bin/sh
# Output files as the commands treat them (issue 9, base/atomic_file.hpp's rule): a refused run
# leaves an existing output untouched, a replaced file keeps its mode, a FIFO stays a FIFO and gets
# the data, a directory is refused by name, and no temp file is ever left beside the output.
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

no_temp_files || fail "temp files left: $(ls "$work")"
echo "outputs_are_safe: ok"
