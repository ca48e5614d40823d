#!/usr/bin/env bash
# The whole test suite: install, build, then every ctest test under a virtual X
# display (the regression image and the pvpython play test render).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build_dir=${BUILD_DIR:-build}
cd "$build_dir"
# ctest runs as many tests at once as there are cores; one OpenMP thread each
# keeps them from oversubscribing the cores (spinning OpenMP threads that share a
# core slow a test down several times). Tests that need two threads set them.
export OMP_NUM_THREADS=1
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure --timeout 900 -j "$(nproc)"
