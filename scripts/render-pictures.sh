#!/usr/bin/env bash
# The README's pictures (scripts/render-pictures.py) under Xvfb:
#   bash scripts/render-pictures.sh [--coarse] [OUTDIR]
# OUTDIR defaults to docs/images; --coarse runs every scene on a coarse grid
# (what CI checks). Needs the build (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
coarse=()
if [ "${1:-}" = "--coarse" ]; then
  coarse=(--coarse)
  shift
fi
outdir=${1:-docs/images}
plugin=${BUILD_DIR:-build}/lib/paraview-5.11/plugins/ClothSimulation/ClothSimulation.so
exec xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvbatch --force-offscreen-rendering \
  scripts/render-pictures.py "$plugin" "$outdir" "${coarse[@]}"
