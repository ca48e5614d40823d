#!/usr/bin/env bash
# The whole test suite: install, build, then every ctest test under a virtual X
# display (the regression image and the pvpython play test render).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build_dir=${BUILD_DIR:-build}
cd "$build_dir"
# ctest runs as many tests at once as there are cores; one thread each (Core's
# pool reads OMP_NUM_THREADS) keeps them from oversubscribing the cores, so
# that a test's time is its own. Tests that need two threads set them.
export OMP_NUM_THREADS=1
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure --timeout 900 -j "$(nproc)"
