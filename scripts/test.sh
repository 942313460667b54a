#!/usr/bin/env bash
# The whole test suite: set up (Debian packages included), then build and run every test,
# once in the release build and once under AddressSanitizer + UBSan, then the fuzz stage (every
# fuzz target for a bounded time, scripts/fuzz.sh, docs/fuzzing.md). Non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
start=$(date +%s)
for preset in default asan; do
  echo "=== preset $preset: build"
  scripts/build.sh "$preset"
  echo "=== preset $preset: test"
  ctest --preset "$preset" --no-tests=error --output-on-failure
done
echo "=== all presets passed in $(( $(date +%s) - start )) s"
fuzz_start=$(date +%s)
scripts/fuzz.sh  # the CI budget: its default seconds per target
echo "=== fuzz stage passed in $(( $(date +%s) - fuzz_start )) s"
