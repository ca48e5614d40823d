#!/usr/bin/python3
"""The drape validation's convergence study: every fabric of a measured table
settled at several grids (clothsim --validate on a one-row copy of the table
per fabric and grid), with the converged DC and its uncertainty.

    converge-validation.py TABLE.csv N1,N2,N3 [FABRIC=N1,N2,...] [-- CLOTHSIM OPTIONS]

N1,N2,N3 are the resolutions every fabric runs at; FABRIC=... replaces them
for one fabric, named by the row's first column (F1, or the number of a
numbered table; its finest grid should reach a spacing of c/6 of its
bending length). The converged DC is the Richardson extrapolation of the
three finest grids where they fall monotonically at an order between 0.5 and
4, with its distance to the finest reading as the uncertainty; otherwise the
finest reading with the spread of the three finest as the uncertainty (the
Cusick DC moves as the number of folds changes). Prints one line per fabric
and the MAE and rank correlation of the converged readings; the last line is
the whole study as JSON. Options after -- go to clothsim (default
--duration 8)."""
import json
import os
import subprocess
import sys
import tempfile

# Spearman's rank correlation as clothsim computes it (ties at their mean rank).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data", "examples"))
from rank_correlation import spearman  # noqa: E402

def specimen_diameter(columns, values):
    """The specimen's diameter in m from a "specimen [cm]" (or [mm], [m]) column; 0.30 without one."""
    scale = {"[cm]": 0.01, "[mm]": 0.001, "[m]": 1.0}
    for name, value in zip(columns, values):
        words = name.split()
        if words and words[0] == "specimen" and len(words) > 1 and words[1] in scale:
            return float(value) * scale[words[1]]
    return 0.30


def one_row_tables(table, folder):
    """{fabric: (path of a copy of the table holding only that fabric's row, specimen diameter in m)}."""
    with open(table) as f:
        lines = f.read().splitlines()
    head = [k for k, line in enumerate(lines) if line and not line.startswith("#")][0]
    columns = lines[head].split(",")
    rows = {}
    for line in lines[head + 1:]:
        if line.strip():
            values = line.split(",")
            path = os.path.join(folder, "row%d.csv" % len(rows))
            with open(path, "w") as out:
                out.write("\n".join(lines[:head + 1] + [line]) + "\n")
            rows[values[0]] = (path, specimen_diameter(columns, values))
    return rows


def settled_dc(clothsim, table, resolution, options):
    run = subprocess.run([clothsim, "--validate", table, "--resolution", str(resolution), str(resolution),
                          "--quiet"] + options, capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit("clothsim failed on %s at %d: %s" % (table, resolution, run.stderr[-2000:]))
    row = json.loads(run.stdout.strip().splitlines()[-1])["fabrics"][0]
    return row


def observed_order(h, f):
    """p with (f1 - f2) / (f2 - f3) = (h1^p - h2^p) / (h2^p - h3^p), or None."""
    ratio = (f[0] - f[1]) / (f[1] - f[2])
    gap = lambda p: (h[0] ** p - h[1] ** p) / (h[1] ** p - h[2] ** p) - ratio  # noqa: E731
    low, high = 0.5, 4.0
    if gap(low) * gap(high) > 0:
        return None
    for _ in range(100):
        mid = 0.5 * (low + high)
        low, high = (low, mid) if gap(low) * gap(mid) <= 0 else (mid, high)
    return 0.5 * (low + high)


def converged(spacings, dcs):
    """(DC, uncertainty, order or None) from the three finest grids."""
    h, f = spacings[-3:], dcs[-3:]
    if len(f) == 3 and (f[0] - f[1]) * (f[1] - f[2]) > 0:
        p = observed_order(h, f)
        if p is not None:
            extrapolated = f[2] - (f[1] - f[2]) / (h[1] ** p - h[2] ** p) * h[2] ** p
            return extrapolated, abs(extrapolated - f[2]), p
    return f[-1], max(f) - min(f), None


def main(argv):
    options = ["--duration", "8"]
    if "--" in argv:
        options = argv[argv.index("--") + 1:]
        argv = argv[:argv.index("--")]
    if len(argv) < 2:
        sys.exit(__doc__)
    table, grids = argv[0], [int(n) for n in argv[1].split(",")]
    own = {a.split("=")[0]: [int(n) for n in a.split("=")[1].split(",")] for a in argv[2:]}
    clothsim = os.environ.get("CLOTHSIM", os.path.join(os.path.dirname(__file__), "..", "build", "bin", "clothsim"))
    study = []
    with tempfile.TemporaryDirectory() as folder:
        for fabric, (path, diameter) in one_row_tables(table, folder).items():
            resolutions = own.get(fabric, grids)  # by the table's first column
            rows = [settled_dc(clothsim, path, n, options) for n in resolutions]
            spacings = [diameter / (n - 1) for n in resolutions]
            dc, uncertainty, order = converged(spacings, [r["simulated_dc"] for r in rows])
            fabric = rows[0]["fabric"]
            study.append({"fabric": fabric, "measured_dc": rows[0]["measured_dc"], "resolutions": resolutions,
                          "dc": [r["simulated_dc"] for r in rows], "nodes": [r["nodes"] for r in rows],
                          "settled": [r["settled"] for r in rows], "converged_dc": dc, "uncertainty": uncertainty,
                          "order": order})
            print("%s: measured %.3f, %s, converged %.3f +/- %.3f%s" % (
                fabric, rows[0]["measured_dc"], ", ".join("%d: %.3f (%d)" % (n, r["simulated_dc"], r["nodes"])
                                                          for n, r in zip(resolutions, rows)),
                dc, uncertainty, "" if order is None else " (order %.2f)" % order), flush=True)
    measured = [s["measured_dc"] for s in study]
    simulated = [s["converged_dc"] for s in study]
    mae = sum(abs(a - b) for a, b in zip(simulated, measured)) / len(study)
    rho = spearman(simulated, measured)  # None where undefined, as clothsim's NaN
    print("converged: MAE %.3f, rank correlation %s over %d fabrics"
          % (mae, "n/a" if rho is None else "%.2f" % rho, len(study)))
    print(json.dumps({"table": table, "fabrics": study, "mean_absolute_error": mae, "rank_correlation": rho}))


if __name__ == "__main__":
    main(sys.argv[1:])
