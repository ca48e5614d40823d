#!/usr/bin/env bash
# The distributed cloth's figures for the README: ROUNDS rounds (default 3) of
# the hanging cloth at each RESOLUTIONS (default "129 257") on 1 and 2 ranks,
# one thread each, for DURATION simulated seconds (default 0.005), each run's
# JSON line with the load average before it. Run it on a quiet machine.
set -euo pipefail
cd "$(dirname "$0")/../.."
rounds=${ROUNDS:-3}
duration=${DURATION:-0.005}
export OMP_NUM_THREADS=1
# As the MPI tests: shared memory between the ranks, nothing on the network.
export OMPI_MCA_btl=self,vader OMPI_MCA_oob_tcp_if_include=lo OMPI_MCA_btl_vader_single_copy_mechanism=none
script=Benchmarks/mpi/distributed_cloth.py
# The load average (which counts this script's own ranks too), and whatever
# else used more than 10 % of a core over the last half second (top's second
# sample).
machine() {
  echo "load $(cut -d' ' -f1-3 /proc/loadavg); busy: $(top -b -n 2 -d 0.5 |
    awk '/^top -/ {sample++} sample == 2 && $1 ~ /^[0-9]+$/ && $9 > 10 {printf "%s %s%% ", $12, $9}')"
}
for round in $(seq "$rounds"); do
  for n in ${RESOLUTIONS:-129 257}; do
    echo "round $round, 1 rank, $(machine)"
    pvbatch "$script" --resolution "$n" --duration "$duration" | grep '^{'
    echo "round $round, 2 ranks, $(machine)"
    mpiexec --allow-run-as-root --oversubscribe --bind-to none -n 2 \
      pvbatch "$script" --resolution "$n" --duration "$duration" | grep '^{'
  done
done
