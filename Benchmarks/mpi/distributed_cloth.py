"""The distributed cloth's scaling: the hanging cloth with an explicit
integrator, its rows split across the ranks of pvbatch (README, "Parallel runs
(MPI)", where the figures and the expectation for a cluster are).

    OMP_NUM_THREADS=1 pvbatch Benchmarks/mpi/distributed_cloth.py --resolution 129   (one rank)
    OMP_NUM_THREADS=1 mpiexec --allow-run-as-root --oversubscribe --bind-to none -n 2 \\
      pvbatch Benchmarks/mpi/distributed_cloth.py --resolution 129                   (two ranks)

Prints one JSON line: the ranks that computed the cloth (ComputingRanks), the
particles, the steps, the simulated and the wall seconds of the run (the
source built at t = 0 first, outside the clock), wall seconds per simulated
second, particle-steps per second, and the halo bytes the busiest rank sent per
step (HaloBytesSent over StepCount: the per-step exchanges of x, y, z, vx, vy,
vz and the one exchange of the output's arrays at the end) beside what one
exchange of two rows with one neighbour is, 2 x nx x 6 x 8 bytes."""
import argparse
import json
import os
import sys
import time

BUILT_PLUGIN = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build", "lib", "paraview-5.11",
                            "plugins", "ClothSimulation", "ClothSimulation.so")


def field(data, name):
    return data.GetFieldData().GetArray(name).GetValue(0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--resolution", type=int, default=129, help="particles along each side")
    parser.add_argument("--duration", type=float, default=0.005, help="simulated time, s")
    parser.add_argument("--integrator", default="Explicit Euler", help="Explicit Euler, Leapfrog or RK4")
    parser.add_argument("--plugin", default=os.path.normpath(BUILT_PLUGIN), help="ClothSimulation.so")
    args = parser.parse_args()
    if not os.path.isfile(args.plugin):
        sys.exit("distributed_cloth: no plugin at %s (build the project, or give --plugin)" % args.plugin)
    from paraview import servermanager, simple

    simple.LoadPlugin(args.plugin, remote=False, ns=vars(simple))
    # The default 1 m cloth's Spacing at any resolution (a larger cloth): the
    # stable step, and so the steps, stay those of 65 x 65.
    cloth = simple.ClothSimulation(Scene="Hanging Cloth", Resolution=[args.resolution, args.resolution],
                                   Spacing=1.0 / 64, Integrator=args.integrator, Duration=args.duration,
                                   OutputInterval=args.duration)
    cloth.UpdatePipeline(0.0)
    start = time.perf_counter()
    cloth.UpdatePipeline(args.duration)
    wall = time.perf_counter() - start
    data = servermanager.Fetch(cloth)
    steps = int(field(data, "StepCount"))
    particles = args.resolution * args.resolution
    print(json.dumps({
        "ranks": int(field(data, "ComputingRanks")),
        "resolution": args.resolution,
        "integrator": args.integrator,
        "particles": particles,
        "steps": steps,
        "simulated_s": field(data, "SimulationTime"),
        "wall_s": round(wall, 3),
        "wall_s_per_simulated_s": round(wall / args.duration, 1),
        "particle_steps_per_s": round(particles * steps / wall),
        "halo_bytes_per_step": round(field(data, "HaloBytesSent") / max(steps, 1)),
        "two_rows_bytes": 2 * args.resolution * 6 * 8,
    }))
    sys.stdout.flush()


main()
