"""scripts/converge-validation.py on three fabrics at three coarse grids (one
fabric on its own grids): each fabric's readings are clothsim's, the
converged DC follows the script's rule (the finest reading and the spread of
the three finest where they do not fall monotonically, Richardson where they
do), and the MAE is that of the converged readings."""
import json
import os
import subprocess
import sys

clothsim, table, script = sys.argv[1], sys.argv[2], sys.argv[3]
environment = dict(os.environ, CLOTHSIM=clothsim)
run = subprocess.run(["/usr/bin/python3", script, table, "11,13,15", "10=11,15,13", "--", "--duration", "4",
                      "--threads", "1"], capture_output=True, text=True, env=environment)
if run.returncode != 0:
    sys.exit("converge-validation.py failed (%d): %s" % (run.returncode, run.stderr[-2000:]))
study = json.loads(run.stdout.strip().splitlines()[-1])
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


fabrics = study["fabrics"]
check([f["fabric"] for f in fabrics] == ["Fabric 2", "Fabric 8", "Fabric 21"], "fabrics %r" % fabrics)
check([f["resolutions"] for f in fabrics] == [[11, 13, 15], [11, 15, 13], [11, 13, 15]], "grids %r" % fabrics)
# Each reading is what clothsim --validate reads for the whole table at that grid.
whole = subprocess.run([clothsim, "--validate", table, "--resolution", "13", "13", "--duration", "4",
                        "--threads", "1", "--quiet"], capture_output=True, text=True)
at13 = [r["simulated_dc"] for r in json.loads(whole.stdout.strip().splitlines()[-1])["fabrics"]]
check(all(abs(f["dc"][f["resolutions"].index(13)] - dc) < 1e-9 for f, dc in zip(fabrics, at13)),
      "13 x 13 readings %r against --validate's %r" % ([f["dc"] for f in fabrics], at13))
for f in fabrics:
    h = [0.36 / (n - 1) for n in f["resolutions"]]
    dc = f["dc"]
    if f["order"] is None:
        check(f["converged_dc"] == dc[-1] and abs(f["uncertainty"] - (max(dc) - min(dc))) < 1e-12,
              "%s: without an order, the finest reading and the spread: %r" % (f["fabric"], f))
    else:
        p = f["order"]
        check((dc[0] - dc[1]) * (dc[1] - dc[2]) > 0 and 0.5 <= p <= 4.0, "%s: order %r" % (f["fabric"], f))
        ratio = (h[0] ** p - h[1] ** p) / (h[1] ** p - h[2] ** p)
        check(abs(ratio - (dc[0] - dc[1]) / (dc[1] - dc[2])) < 1e-6, "%s: the order does not fit" % f["fabric"])
mae = sum(abs(f["converged_dc"] - f["measured_dc"]) for f in fabrics) / len(fabrics)
check(abs(mae - study["mean_absolute_error"]) < 1e-12, "MAE %r, recomputed %r" % (study["mean_absolute_error"], mae))
if failures:
    sys.exit("\n".join(failures))
print("converge-validation: %s" % ", ".join("%s %.3f" % (f["fabric"], f["converged_dc"]) for f in fabrics))
