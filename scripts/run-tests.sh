#!/usr/bin/env bash
# The whole test suite: install, build, then every ctest test under a virtual X
# display (the regression image and the pvpython play test render), then the
# sanitizer stage (scripts/run-sanitizer-tests.sh). Both stages run; the exit
# status is that of the first that failed.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build_dir=${BUILD_DIR:-build}
status=0
# ctest runs as many tests at once as there are cores; one thread each (Core's
# pool reads OMP_NUM_THREADS) keeps them from oversubscribing the cores, so
# that a test's time is its own. Tests that need two threads set them.
# -noreset: by default Xvfb resets itself whenever its last client leaves, and
# a test that opens its window during that reset is refused ("bad X server
# connection ... Aborting"): the pvpython tests that aborted now and then at
# start, each time as another test's X client ended.
(cd "$build_dir" && OMP_NUM_THREADS=1 xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
  ctest --output-on-failure --timeout 900 -j "$(nproc)") || status=$?
bash scripts/run-sanitizer-tests.sh || { rc=$?; [ "$status" -ne 0 ] || status=$rc; }
exit "$status"
