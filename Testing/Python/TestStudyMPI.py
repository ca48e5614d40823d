"""The distributed study (Data/examples/study.py, cloth_study.py): the same
ten cases on one process and on 2 MPI ranks give the same table.

    python3 TestStudyMPI.py MPIEXEC PVPYTHON PVBATCH STUDY CASES PLUGIN FOLDER

MPIEXEC is the launcher with its flags, ';'-separated (ctest passes a CMake
list). Runs the study with PVPYTHON (one process) and with MPIEXEC PVBATCH
--symmetric (2 ranks), and checks: both tables have a row per case in the
cases' order, equal in every column but rank and wall_s (the cases run
deterministically wherever they run); on 2 ranks both ranks ran cases,
round-robin; the bad case (C0 = -5) failed with the source's error in its
row and empty outputs while every other case ran; the .vtt beside each CSV
holds the same table. And pvbatch on 2 ranks without --symmetric refuses to
start, saying why."""
import csv
import os
import subprocess
import sys
import time

from vtkmodules.vtkIOXML import vtkXMLTableReader

import ClothTestSupport as support

checks = support.Checks()
BAD_CASE = "hanging-bad-c0"
BAD_MESSAGE = "C0 must be a finite number > 0 (got -5)"
VARYING = ("rank", "wall_s")  # where the run is, not what it computes


TIMEOUT = 120  # s: a study of these cases takes under 30 s; one that hangs (a rank never gathered) fails


def run(command, what):
    start = time.perf_counter()
    try:
        done = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=TIMEOUT)
    except subprocess.TimeoutExpired as e:
        output = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
        done = subprocess.CompletedProcess(command, -1, "still running after %d s, stopped\n%s" % (TIMEOUT, output))
    print("%s: exit %d in %.1f s\n%s" % (what, done.returncode, time.perf_counter() - start, done.stdout[-3000:]))
    return done


def read_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    return rows[0], [dict(zip(rows[0], r)) for r in rows[1:]]


def check_vtt(csv_path, header, rows, what):
    """The .vtt beside the CSV: the same columns and, as text, the same cells."""
    reader = vtkXMLTableReader()
    reader.SetFileName(os.path.splitext(csv_path)[0] + ".vtt")
    reader.Update()
    table = reader.GetOutput()
    names = [table.GetColumnName(c) for c in range(table.GetNumberOfColumns())]
    checks.check(names == header, "%s: the .vtt has the CSV's columns" % what)
    checks.check(table.GetNumberOfRows() == len(rows), "%s: the .vtt has %d rows" % (what, len(rows)))
    if names != header or table.GetNumberOfRows() != len(rows):
        return
    for k, row in enumerate(rows):
        for c, name in enumerate(names):
            value = table.GetValue(k, c)
            cell = row[name]
            if value.IsString():
                same = value.ToString() == cell
            else:
                number = value.ToDouble()
                same = (cell == "" and number != number) or (cell != "" and number == float(cell))
            checks.check(same, "%s: .vtt row %d, %s: %r against the CSV's %r" % (what, k, name, value.ToString(), cell))


def main():
    if len(sys.argv) != 8:
        sys.exit(__doc__)
    mpiexec, pvpython, pvbatch, study, cases, plugin, folder = sys.argv[1:]
    mpiexec = mpiexec.split(";")
    os.makedirs(folder, exist_ok=True)
    one, two = os.path.join(folder, "one-rank.csv"), os.path.join(folder, "two-ranks.csv")
    for path in (one, two):
        if os.path.exists(path):
            os.unlink(path)
    with open(cases, encoding="utf-8") as f:
        names = [r[0] for r in csv.reader(line for line in f if not line.startswith("#"))][1:]

    done = run([pvpython, study, cases, one, "--plugin", plugin], "one process")
    checks.check(done.returncode == 0, "one process: the study runs")
    done = run(mpiexec + [pvbatch, "--symmetric", study, cases, two, "--plugin", plugin], "2 ranks")
    checks.check(done.returncode == 0, "2 ranks: the study runs")
    for rank in (0, 1):
        checks.check("[rank %d/2] case" % rank in done.stdout, "2 ranks: rank %d prints its cases' progress" % rank)
    if not (os.path.exists(one) and os.path.exists(two)):
        checks.check(False, "both studies wrote their tables")
        checks.finish()

    header, rows = read_csv(one)
    header2, rows2 = read_csv(two)
    checks.check([r["case"] for r in rows] == names and [r["case"] for r in rows2] == names,
                 "a row per case, in the cases' order")
    checks.check(header == header2, "the same columns on 1 and 2 ranks")
    for a, b in zip(rows, rows2):
        differ = [c for c in header if c not in VARYING and a.get(c) != b.get(c)]
        checks.check(not differ, "case %s: the same on 1 and 2 ranks (differ: %s)" % (a["case"], ", ".join(differ)))
    checks.check([r["rank"] for r in rows] == ["0"] * len(rows), "one process: all cases on rank 0")
    checks.check([r["rank"] for r in rows2] == [str(k % 2) for k in range(len(rows2))],
                 "2 ranks: the cases round-robin over both ranks")

    outputs = header[header.index("wall_s") + 1:]
    checks.check("StepCount" in outputs and "KineticEnergy" in outputs and "DrapeCoefficient" in outputs,
                 "the outputs include the step count, the energies and the drape coefficient")
    for row in rows2:
        if row["case"] == BAD_CASE:
            checks.check(row["status"] == "failed" and BAD_MESSAGE in row["message"],
                         "the bad case failed with the source's error: %r %r" % (row["status"], row["message"]))
            checks.check(all(row[c] == "" for c in outputs), "and has no outputs")
        else:
            checks.check(row["status"] == "ok" and int(row["StepCount"]) > 0 and float(row["wall_s"]) > 0.0,
                         "case %s ran: %r %r" % (row["case"], row["status"], row["message"]))
            if row["Scene"] == "Cusick Drape Test":
                checks.check(0.0 < float(row["DrapeCoefficient"]) <= 1.0, "case %s: a drape coefficient" % row["case"])
    check_vtt(one, header, rows, "one process")
    check_vtt(two, header2, rows2, "2 ranks")

    # Without --symmetric only rank 0 would run the script: refused, with the fix.
    done = run(mpiexec + [pvbatch, study, cases, os.path.join(folder, "refused.csv"), "--plugin", plugin],
               "2 ranks without --symmetric")
    checks.check(done.returncode != 0 and "start it with --symmetric" in done.stdout,
                 "without --symmetric the study refuses to start and says why")
    checks.finish()


main()
