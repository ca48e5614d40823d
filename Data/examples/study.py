"""A parameter study of the Cloth Simulation source from a CSV of cases,
spread over the MPI ranks of pvbatch (cloth_study.py says how and why).

    mpiexec -n N pvbatch --symmetric Data/examples/study.py CASES.csv OUT.csv [--plugin PLUGIN]
    pvpython Data/examples/study.py CASES.csv OUT.csv [--plugin PLUGIN]       (one process)

CASES.csv: a `case` column naming each case and one column per property of
the source (its name as in the README's property table), e.g.

    case,Scene,Material,Resolution,Spacing,Duration,C0
    cotton-17,Hanging Cloth,Cotton,17 17,0.0625,0.2,
    stiff,Hanging Cloth,Custom,17 17,0.0625,0.2,4000

OUT.csv gets one row per case, in the cases' order: the inputs, status
(ok / failed), message, rank, wall_s and the cloth's field data at the
case's Duration; OUT.vtt (beside it) the same as a vtkTable. Each case prints
a line of progress as it ends; rank 0 prints a summary. Exit status 0 when the
study ran (failed cases are rows, not errors), 1 when it could not (a bad
cases file, pvbatch on several ranks without --symmetric). PLUGIN defaults to
the build tree's build/lib/paraview-5.11/plugins/ClothSimulation/ClothSimulation.so.
"""
import argparse
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cloth_study  # noqa: E402

from vtkmodules.vtkIOXML import vtkXMLTableWriter  # noqa: E402

BUILT_PLUGIN = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "build", "lib", "paraview-5.11",
                            "plugins", "ClothSimulation", "ClothSimulation.so")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("cases", help="the cases, a CSV")
    parser.add_argument("out", help="the results, a CSV (and a .vtt beside it)")
    parser.add_argument("--plugin", default=os.path.normpath(BUILT_PLUGIN), help="ClothSimulation.so")
    args = parser.parse_args()
    if not os.path.isfile(args.plugin):
        sys.exit("study: no plugin at %s (build the project, or give --plugin)" % args.plugin)
    start = time.perf_counter()
    try:
        size = cloth_study.ranks()[1]
        cloth_study.load_plugin(args.plugin)
        names, cases = cloth_study.read_cases(args.cases)
        rows = cloth_study.run_study(names, cases)
    except (cloth_study.StudyError, OSError) as e:
        sys.exit("study: %s" % e)
    if rows is None:
        return  # another rank's rows went to rank 0
    cloth_study.write_csv(names, rows, args.out)
    writer = vtkXMLTableWriter()
    writer.SetInputData(cloth_study.results_table(names, rows))
    vtt = os.path.splitext(args.out)[0] + ".vtt"
    writer.SetFileName(vtt)
    if not writer.Write():
        sys.exit("study: could not write %s" % vtt)
    failed = sum(1 for r in rows if r["status"] != "ok")
    print("study: %d cases on %d rank%s, %d ok, %d failed, %.2f s; wrote %s and %s"
          % (len(rows), size, "s" if size > 1 else "", len(rows) - failed, failed, time.perf_counter() - start,
             args.out, vtt), flush=True)


main()
