"""pvpython opens the .pvd series clothsim wrote (the main job's output): every
output time is there, with the arrays and field data of the source, and the
last frame matches clothsim's JSON summary."""
import json
import sys

from paraview import servermanager
from paraview.simple import PVDReader, UpdatePipeline

import ClothTestSupport as support

pvd, summary_file = sys.argv[1], sys.argv[2]
checks = support.Checks()
with open(summary_file) as f:
    summary = json.loads(f.read().strip().splitlines()[-1])

reader = PVDReader(FileName=pvd)
times = list(reader.TimestepValues)
checks.check(len(times) == summary["frames"], "%d frames in the .pvd, clothsim wrote %d" % (len(times), summary["frames"]))
checks.check(abs(times[-1] - summary["simulated_s"]) < 1e-9, "last time %r" % times[-1])
UpdatePipeline(time=times[-1], proxy=reader)
data = servermanager.Fetch(reader)
checks.check(data.GetNumberOfPoints() == summary["particles"], "particles %d" % data.GetNumberOfPoints())
for name in ("Velocity", "Force", "Strain", "Pinned"):
    checks.check(data.GetPointData().GetArray(name) is not None, "point array %s" % name)
steps = data.GetFieldData().GetArray("StepCount").GetValue(0)
checks.check(steps == summary["steps"], "StepCount %d vs %d" % (steps, summary["steps"]))
checks.check(abs(data.GetBounds()[4] - summary["min_z"]) < 1e-8 * abs(summary["min_z"]), "min z matches")
checks.finish()
