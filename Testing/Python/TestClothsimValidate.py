"""clothsim --validate end to end on three fabrics of a measured table, on a
coarse grid: every fabric is run and settles, the reported mean absolute
error and rank correlation are those of the reported rows (recomputed here),
the fabric scales (--M, --F) apply to the tables' fabrics as to any fabric in
use, the input band (--input-band) brackets each DC between the fabric with
softer and stiffer B and G, and scripts/plot-validation.py turns the report
into a PNG."""
import json
import os
import subprocess
import sys
import tempfile

# The example's Spearman (plain Python), against clothsim's C++ figure.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data", "examples"))
from rank_correlation import spearman  # noqa: E402

clothsim, table, plot = sys.argv[1], sys.argv[2], sys.argv[3]
run = subprocess.run([clothsim, "--validate", table, "--resolution", "15", "15", "--check-resolution", "11",
                      "--duration", "4", "--threads", "1", "--quiet", "--input-band", "0.3"],
                     capture_output=True, text=True)
failures = []
if run.returncode != 0:
    sys.exit("clothsim failed (%d): %s" % (run.returncode, run.stderr[-2000:]))
report = json.loads(run.stdout.strip().splitlines()[-1])
rows = report["fabrics"]


def check(condition, message):
    if not condition:
        failures.append(message)


check([r["fabric"] for r in rows] == ["Fabric 2", "Fabric 8", "Fabric 21"], "the three fabrics, in order: %r" % rows)
check(report["fabric_count"] == 3 and report["settled_count"] == 3, "all three run and settle: %r" % report)
check(all(0.0 < r["simulated_dc"] < 1.0 and 0.0 < r["check_dc"] < 1.0 for r in rows), "DCs in (0, 1): %r" % rows)
mae = sum(abs(r["simulated_dc"] - r["measured_dc"]) for r in rows) / len(rows)
check(abs(mae - report["mean_absolute_error"]) < 1e-8, "MAE %r, recomputed %r" % (report["mean_absolute_error"], mae))
rho = spearman([r["simulated_dc"] for r in rows], [r["measured_dc"] for r in rows])
check(abs(rho - report["rank_correlation"]) < 1e-8, "rank correlation %r, recomputed %r" % (report["rank_correlation"], rho))
# The input band: B and G 30 % down and up, the same drapes as --M and --F
# at 0.7 and 1.3 give; the band spans the three DCs (on this coarse grid the
# node count changes with the stiffness, so the DC is not monotonic in it).
check(report["input_band"] == 0.3, "input_band %r" % report.get("input_band"))
scaled = {}
for factor in ("0.7", "1.3"):
    alone = subprocess.run([clothsim, "--validate", table, "--resolution", "15", "15", "--duration", "4",
                            "--threads", "1", "--quiet", "--M", factor, "--F", factor], capture_output=True, text=True)
    check(alone.returncode == 0, "clothsim --M --F %s failed: %s" % (factor, alone.stderr[-2000:]))
    if alone.returncode == 0:
        scaled[factor] = [f["simulated_dc"] for f in json.loads(alone.stdout.strip().splitlines()[-1])["fabrics"]]
for k, r in enumerate(rows):
    softer, stiffer = r["softer_stiffer_dc"]
    check(len(scaled) == 2 and abs(softer - scaled["0.7"][k]) < 1e-9 and abs(stiffer - scaled["1.3"][k]) < 1e-9,
          "%s: softer and stiffer DC %r, --M --F runs %r" % (r["fabric"], r["softer_stiffer_dc"], scaled))
    check(r["band_dc"] == [min(softer, stiffer, r["simulated_dc"]), max(softer, stiffer, r["simulated_dc"])],
          "%s: band %r" % (r["fabric"], r["band_dc"]))
    check(r["band_dc"][1] - r["band_dc"][0] > 0.01, "%s: the band has no width: %r" % (r["fabric"], r["band_dc"]))
    low, high = r["band_dc"]
    check(r["inside_band"] == (low <= r["measured_dc"] <= high), "%s: inside_band %r" % (r["fabric"], r["inside_band"]))
check(report["inside_band_count"] == sum(r["inside_band"] for r in rows), "inside_band_count %r" % report)
for wrong in (["--input-band", "1.5", "--validate", table], ["--input-band", "0.1"], ["--check-resolution", "21"]):
    refused = subprocess.run([clothsim] + wrong, capture_output=True, text=True)
    check(refused.returncode == 2 and wrong[0] in refused.stderr,
          "%r: exit %d, %s" % (wrong, refused.returncode, refused.stderr[-300:]))
# --F 0 takes the shear out of every table fabric: a weave free to shear
# drapes into a cone, far lower (it was ignored before, silently).
unsheared = subprocess.run([clothsim, "--validate", table, "--resolution", "15", "15", "--duration", "4",
                            "--threads", "1", "--quiet", "--F", "0"], capture_output=True, text=True)
check(unsheared.returncode == 0, "clothsim --F 0 failed: %s" % unsheared.stderr[-2000:])
if unsheared.returncode == 0:
    free = json.loads(unsheared.stdout.strip().splitlines()[-1])["fabrics"]
    check(all(f["simulated_dc"] < r["simulated_dc"] - 0.02 for f, r in zip(free, rows)),
          "--F 0 must lower every DC: %r against %r" % ([f["simulated_dc"] for f in free],
                                                        [r["simulated_dc"] for r in rows]))
# The scatter plot of the report.
with tempfile.TemporaryDirectory() as folder:
    report_path, png = os.path.join(folder, "report.json"), os.path.join(folder, "report.png")
    with open(report_path, "w") as f:
        f.write(run.stdout)
    plotted = subprocess.run(["/usr/bin/python3", plot, report_path, png], capture_output=True, text=True)
    check(plotted.returncode == 0, "the plot script failed: %s" % plotted.stderr[-1000:])
    check(os.path.exists(png) and os.path.getsize(png) > 1000, "no PNG written")
    if os.path.exists(png):
        with open(png, "rb") as f:
            check(f.read(8) == b"\x89PNG\r\n\x1a\n", "not a PNG")
if failures:
    sys.exit("\n".join(failures))
print("validate: 3 fabrics, MAE %.4f, rank correlation %.3f" % (mae, rho))
