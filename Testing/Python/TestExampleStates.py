"""The example state files of Data/examples load in pvpython (LoadState, the
plugin loaded) without errors, and each cloth source, updated to its last
time, produces its points and what the state shows: the sheet draped over the
Ball on its Obstacles input, the Cusick drape's coefficient as text, the KES
loop in a Line Chart against curvature.

    pvpython TestExampleStates.py PLUGIN EXAMPLES_DIR
"""
import os
import sys

import ClothTestSupport as support

support.load_plugin()  # before the import below, so it brings ClothSimulation along
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F403

examples = sys.argv[2]
checks = support.Checks()


def load(name):
    """Loads the state; its cloth source at the state's last time."""
    ResetSession()
    with support.CapturedErrors() as errors:
        LoadState(os.path.join(examples, name))
        cloth = [s for s in GetSources().values() if s.GetXMLName() == "ClothSimulation"]
        checks.check(len(cloth) == 1, "%s: one Cloth Simulation, found %d" % (name, len(cloth)))
        source = cloth[0]
        last = source.TimestepValues[-1]
        checks.check(abs(GetAnimationScene().EndTime - last) < 1e-9, "%s: the animation ends at %g s" % (name, last))
        source.UpdatePipeline(last)
        data = servermanager.Fetch(source)
    checks.check("ERROR" not in errors.text, "%s loads and runs without errors: %s" % (name, errors.text[:500]))
    checks.check(data.GetNumberOfPoints() > 0, "%s: the cloth has points at %g s" % (name, last))
    return source, data, last


source, sheet, last = load("sphere-drape-obstacles-input.pvsm")
ball = FindSource("Ball")
checks.check(ball is not None and list(source.Obstacles) == [ball], "the Ball is the sheet's Obstacles input")
top = ball.Center[2] + ball.Radius
checks.check(sheet.GetBounds()[5] < top + 0.02 and sheet.GetBounds()[4] < top - 0.1,
             "the sheet lies on the ball (top %.3f m) and hangs below it: z in [%.3f, %.3f]" %
             (top, sheet.GetBounds()[4], sheet.GetBounds()[5]))

source, drape, last = load("cusick-drape.pvsm")
dc = drape.GetFieldData().GetArray("DrapeCoefficient").GetValue(0)
text = FindSource("DC")
text.UpdatePipeline(last)
shown = servermanager.Fetch(text).GetValue(0, 0).ToString()
checks.check(0.0 < dc < 1.0 and ("%.3f" % dc) in shown, "the Cusick DC %.3f is the text shown: %r" % (dc, shown))
checks.check(servermanager.Fetch(source, idx=2).GetNumberOfPoints() > 0,
             "the support disc is on the Obstacles port")

source, specimen, last = load("kes-bending-loop.pvsm")
charts = [v for v in GetViews() if v.GetXMLName() == "XYChartView"]
checks.check(len(charts) == 1, "one Line Chart in the KES state")
loop = GetDisplayProperties(OutputPort(source, 1), charts[0]) if charts else None
checks.check(loop is not None and loop.UseIndexForXAxis == 0 and loop.XArrayName == "curvature [1/cm]",
             "the loop is plotted against curvature")
rows = servermanager.Fetch(source, idx=1).GetNumberOfRows()
checks.check(rows > 50, "the loop has its cycle's rows at %g s: %d" % (last, rows))
checks.finish()
