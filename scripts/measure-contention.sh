#!/usr/bin/env bash
# Benchmark (not a test; CI does not run it): how much of its solo speed a
# clothsim run keeps when a second one shares the cores. Runs one clothsim
# alone, then two identical ones at once, each with all cores' threads (the
# situation of a ParaView session beside a parameter study), and prints their
# particle-steps per second and the ratio to the solo run. Run it on an
# otherwise idle machine; arguments go to clothsim.
#
#   bash scripts/measure-contention.sh
#   bash scripts/measure-contention.sh --preset cotton --duration 1 --resolution 33 33 --spacing 0.03125
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
if [ ! -x "$build_dir/bin/clothsim" ]; then
  bash scripts/build.sh
fi
args=("$@")
if [ ${#args[@]} -eq 0 ]; then
  args=(--preset cotton --duration 1)
fi
threads=${THREADS:-$(nproc)}

rate() {
  python3 -c 'import json, sys; d = json.loads(sys.argv[1]); print(d["particle_steps_per_s"], d["wall_s"])' "$1"
}
run() {
  "$build_dir/bin/clothsim" "${args[@]}" --no-output --quiet --threads "$threads" | tail -1
}

read -r solo solo_wall < <(rate "$(run)")
echo "solo:      $solo particle-steps/s ($solo_wall s wall)"
tmp=$(mktemp -d)
run > "$tmp/a" &
first=$!
run > "$tmp/b" &
second=$!
wait "$first" "$second"
for f in a b; do
  read -r shared shared_wall < <(rate "$(cat "$tmp/$f")")
  python3 -c "print('shared %s: %s particle-steps/s (%s s wall), %.0f %% of solo' % ('$f', '$shared', '$shared_wall', 100 * float('$shared') / float('$solo')))"
done
rm -rf "$tmp"
