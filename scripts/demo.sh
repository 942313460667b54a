#!/usr/bin/env bash
# The main job: set up everything (Debian packages included), build, and run it.
# Until the hardware-in-the-loop run exists, the main job is the DDQN accelerator's
# C-simulation test bench, which prints its report and exits non-zero on any failed check.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh default cpsdrive-hls-csim
exec build/default/hls/cpsdrive-hls-csim "$@"
