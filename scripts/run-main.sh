#!/usr/bin/env bash
# The main job: install, build, and simulate the default scene headless: a 1 m
# cotton sheet (65 x 65 particles) dropped onto a ball, draping into folds over
# 2 s (README, "The default scene"). Writes results/sphere-drape.pvd, one .vtp per
# output time in results/sphere-drape/, and the ball as
# results/sphere-drape-obstacles.vtp. Extra arguments go to clothsim (see:
# build/bin/clothsim --help), e.g. --scene double-tray --self-collision.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
build_dir=${BUILD_DIR:-build}
if [ -n "${OUTPUT:-}" ]; then
  set -- --output "$OUTPUT" "$@"
fi
"$build_dir/bin/clothsim" "$@"
