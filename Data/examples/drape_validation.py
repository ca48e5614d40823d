"""Example pvpython drape validation: the Cusick test of every fabric of a measured
table (Data/validation/*.csv) through the ParaView source, against the measured
drape coefficient, as `clothsim --validate` runs it in C++.

    pvpython Data/examples/drape_validation.py PLUGIN TABLE.csv [N [MAX_TIME [FIRST_K]]]

PLUGIN is build/lib/paraview-5.11/plugins/ClothSimulation/ClothSimulation.so, N
the particles across the specimen (default 41), MAX_TIME the longest drape in
seconds (default 6), FIRST_K how many of the table's fabrics to run (default all).
Prints one line per fabric, then one JSON line: measured and simulated DC and
nodes per fabric, when each settled, the mean absolute error and Spearman's rank
correlation.

Each row becomes a .kes material file with the table's own values and units
(the plugin converts them, Core/Materials/Material.h), the drapemeter's diameters
become CusickSpecimenDiameter and CusickSupportDiameter, and the drape is read
every 0.1 s until it has settled as runCusickTest reads it
(Core/Instruments/CusickInstrument.h): DC changed by less than 0.002 since the
last reading and the overhang's rms speed (DrapeRmsSpeed) below 1 mm/s.
"""
import csv
import json
import os
import re
import sys
import tempfile

from paraview import simple, servermanager

from rank_correlation import spearman

# The settled criterion of CusickSettling (Core/Instruments/CusickInstrument.h).
READING_INTERVAL = 0.1  # s
DC_CHANGE = 0.002
RMS_SPEED = 1e-3  # m/s

# The drapemeter columns' units in m (FabricTable.h); without them the source's
# own CusickSpecimenDiameter and CusickSupportDiameter stand (30 / 18 cm).
LENGTH_UNITS = {"cm": 0.01, "m": 1.0}


def read_table(path):
    """The table's source, its columns (name, unit) and rows, ignored columns dropped."""
    source, ignored, lines = "", [], []
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("# source:"):
                source = line[len("# source:"):].strip()
            elif line.startswith("# ignore:"):
                ignored = [c.strip() for c in line[len("# ignore:"):].split(",")]
            elif not line.startswith("#") and line.strip():
                lines.append(line)
    rows = list(csv.reader(lines))
    columns = [re.match(r"\s*([^\[]+?)\s*(?:\[(.*)\])?\s*$", c).groups(default="") for c in rows[0]]
    keep = [k for k, (name, _) in enumerate(columns) if name not in ignored]
    return source, [columns[k] for k in keep], [[r[k] for k in keep] for r in rows[1:]]


def material_file(folder, source, columns, row):
    """The row as a .kes material file (values and units as printed); its fabric's drape columns."""
    drape = {"DC": None, "nodes": None}
    lines = ["source = " + source]
    for (name, unit), value in zip(columns, row):
        if name == "fabric":
            lines.append("name = " + value)
            fabric = value
        elif name == "G":
            lines += ["G_warp = %s %s" % (value, unit), "G_weft = %s %s" % (value, unit)]
        elif name == "DC":
            drape["DC"] = float(value) * (0.01 if unit == "%" else 1.0)
        elif name == "nodes":
            drape["nodes"] = int(value)
        elif name in ("specimen", "support"):
            drape[name] = float(value) * LENGTH_UNITS[unit]
        else:
            lines.append("%s = %s %s" % (name, value, unit))
    path = os.path.join(folder, re.sub(r"\W+", "_", fabric) + ".kes")
    with open(path, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    return fabric, path, drape


def settling_tolerance(cloth, n):
    """NewtonTolerance as runCusickTest tightens it: Newton stops once no particle
    moves more than NewtonTolerance x Spacing in an iteration, which leaves up to
    that over a step of velocity noise; at most a tenth of the settling speed's
    move over the longest step, at least 1e-5."""
    needed = 0.1 * RMS_SPEED * cloth.MaxTimeStep / (cloth.CusickSpecimenDiameter / (n - 1))
    return min(cloth.NewtonTolerance, max(needed, 1e-5))


def settled_drape(cloth, max_time):
    """Reads the drape every READING_INTERVAL until it has settled: (DC, nodes, t, settled)."""
    previous, readings = None, int(round(max_time / READING_INTERVAL))
    for k in range(1, readings + 1):
        t = k * READING_INTERVAL
        cloth.UpdatePipeline(t)
        fields = servermanager.Fetch(cloth).GetFieldData()
        dc = fields.GetArray("DrapeCoefficient").GetValue(0)
        nodes = int(fields.GetArray("DrapeNodes").GetValue(0))
        speed = fields.GetArray("DrapeRmsSpeed").GetValue(0)
        if previous is not None and abs(dc - previous) < DC_CHANGE and speed < RMS_SPEED:
            return dc, nodes, t, True
        previous = dc
    return dc, nodes, t, False


def main():
    simple.LoadPlugin(sys.argv[1], remote=False, ns=vars(simple))
    table = sys.argv[2]
    n = int(sys.argv[3]) if len(sys.argv) > 3 else 41
    max_time = float(sys.argv[4]) if len(sys.argv) > 4 else 6.0
    if max_time < READING_INTERVAL:
        sys.exit("MAX_TIME must be at least one reading interval, %g s" % READING_INTERVAL)
    source, columns, rows = read_table(table)
    if len(sys.argv) > 5:
        rows = rows[: int(sys.argv[5])]
    if not rows:
        sys.exit("%s: no fabrics to run" % table)
    results = []
    with tempfile.TemporaryDirectory() as folder:
        for row in rows:
            fabric, path, drape = material_file(folder, source, columns, row)
            cloth = simple.ClothSimulation(Scene="Cusick Drape Test", Resolution=[n, n], MaterialFile=path,
                                           Duration=max_time, OutputInterval=READING_INTERVAL)
            if "specimen" in drape:
                cloth.CusickSpecimenDiameter = drape["specimen"]
            if "support" in drape:
                cloth.CusickSupportDiameter = drape["support"]
            cloth.NewtonTolerance = settling_tolerance(cloth, n)
            dc, nodes, t, settled = settled_drape(cloth, max_time)
            simple.Delete(cloth)
            results.append({"fabric": fabric, "measured_dc": drape["DC"], "simulated_dc": dc,
                            "measured_nodes": drape["nodes"], "nodes": nodes, "settled": settled, "settled_s": t})
            print("%-12s measured DC %.3f  simulated %.3f  %2d nodes  %s at %.1f s" % (
                fabric, drape["DC"], dc, nodes, "settled" if settled else "not settled", t), flush=True)
    measured = [r["measured_dc"] for r in results]
    simulated = [r["simulated_dc"] for r in results]
    error = sum(abs(s - m) for s, m in zip(simulated, measured)) / len(results)
    print(json.dumps({"validate": table, "resolution": n, "fabric_count": len(results),
                      "settled_count": sum(r["settled"] for r in results), "mean_absolute_error": error,
                      "rank_correlation": spearman(simulated, measured), "fabrics": results}))


main()
