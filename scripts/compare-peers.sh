#!/usr/bin/env bash
# Peer benchmark (a benchmark, not a test: CI does not run it). One simulated
# second of the hanging cloth (1 m x 1 m, N x N particles, its two top corners
# pinned) in Blender's cloth modifier (Debian's blender, quality 5, default
# cloth settings; Benchmarks/peers/blender_hanging_cloth.py) and in clothsim
# (the cotton preset, its default integrator and step), side by side: each
# size is run REPEATS times, alternating the two programs, and the fastest of
# each is compared (these machines are shared and noisy; the fastest run is the
# one least disturbed). Prints each run's wall time and, per size, the ratio.
# Run it on an otherwise idle machine.
#
#   bash scripts/compare-peers.sh            # 65 and 129, 3 repeats, all cores
#   SIZES="65" REPEATS=5 THREADS=1 bash scripts/compare-peers.sh
#   EXTRA="--integrator semi-implicit-euler --max-dt 0.01" bash scripts/compare-peers.sh
set -euo pipefail
cd "$(dirname "$0")/.."

sizes=${SIZES:-"65 129"}
repeats=${REPEATS:-3}
threads=${THREADS:-$(nproc)}
extra=${EXTRA:-}
build_dir=${BUILD_DIR:-build}

if ! command -v blender >/dev/null 2>&1; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "compare-peers: blender is not installed and this is not root; apt-get install blender" >&2
    exit 1
  fi
  echo "compare-peers: installing Debian's blender" >&2
  DEBIAN_FRONTEND=noninteractive apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends blender
fi
if [ ! -x "$build_dir/bin/clothsim" ]; then
  bash scripts/build.sh
fi

# The JSON value of key $2 in the one-line JSON object $1.
json() {
  python3 -c 'import json, sys; print(json.loads(sys.argv[1])[sys.argv[2]])' "$1" "$2"
}

echo "machine: $(nproc) cores, threads: $threads, $(blender --version 2>/dev/null | head -1)"
for n in $sizes; do
  spacing=$(python3 -c "print(1.0 / ($n - 1))")
  best_blender=""
  best_cloth=""
  for ((r = 1; r <= repeats; r++)); do
    line=$(blender -b --factory-startup -t "$threads" --python Benchmarks/peers/blender_hanging_cloth.py -- "$n" 1 \
      2>/dev/null | grep '^{"peer"')
    wall=$(json "$line" wall_s)
    echo "${n}x${n} run $r: blender  $wall s"
    best_blender=$(python3 -c "print(min(float('$wall'), float('${best_blender:-inf}')))")
    # shellcheck disable=SC2086 # EXTRA holds several options
    line=$("$build_dir/bin/clothsim" --scene hanging --resolution "$n" "$n" --spacing "$spacing" --preset cotton --duration 1 \
      --no-output --quiet --threads "$threads" $extra | tail -1)
    wall=$(json "$line" wall_s)
    echo "${n}x${n} run $r: clothsim $wall s ($(json "$line" integrator), $(json "$line" steps) steps," \
      "$(json "$line" newton_iterations) Newton and $(json "$line" solver_iterations) CG iterations," \
      "$(json "$line" rejected_steps) halved)"
    best_cloth=$(python3 -c "print(min(float('$wall'), float('${best_cloth:-inf}')))")
  done
  python3 -c "print('${n}x${n}: Blender %.2f s, clothsim %.2f s, clothsim / Blender = %.2f' % ($best_blender, $best_cloth, $best_cloth / $best_blender))"
done
