#!/bin/sh
# The committed seed corpus (tests/fuzz/corpus/) holds what fuzz_make_seeds writes today: a changed
# format (a state version, new action levels, a new parser) must come with regenerated seeds, or the
# fuzzer starts from inputs that are refused at the first field.
# Usage: seeds_are_current.sh path/to/fuzz_make_seeds path/to/tests/fuzz/corpus
set -eu
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$1" "$work" > /dev/null
stale=0
for dir in "$work"/*; do
  target=$(basename "$dir")
  for seed in "$dir"/*; do
    committed="$2/$target/$(basename "$seed")"
    if ! cmp -s "$seed" "$committed"; then
      echo "seeds_are_current: $target/$(basename "$seed") differs from what fuzz_make_seeds writes" >&2
      stale=1
    fi
  done
done
[ "$stale" -eq 0 ] || { echo "regenerate: fuzz_make_seeds tests/fuzz/corpus (docs/fuzzing.md)" >&2; exit 1; }
echo "seeds_are_current: ok"
