"""pvpython: load the plugin, set C0, play three animation steps and check that
StepCount grows incrementally and the cloth hangs below its pins."""
import math

from paraview import servermanager
import ClothTestSupport as support

support.load_plugin()  # before the import below, so it brings ClothSimulation along
from paraview.simple import *  # noqa: E402,F403
checks = support.Checks()

cloth = ClothSimulation(Scene="Hanging Cloth", Material="Custom", Resolution=[17, 17], Spacing=1.0 / 16, Duration=1.0,
                        OutputInterval=0.05)
cloth.C0 = 1500.0
view = CreateRenderView()
Show(cloth, view)
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
checks.check(abs(scene.EndTime - 1.0) < 1e-12, "animation ends at Duration (got %s)" % scene.EndTime)
checks.check(len(cloth.TimestepValues) == 21, "21 output times (got %d)" % len(cloth.TimestepValues))


def field(data, name):
    return data.GetFieldData().GetArray(name).GetValue(0)


previous_steps = 0
for frame in range(1, 4):
    scene.GoToNext()
    Render(view)
    data = servermanager.Fetch(cloth)
    time = field(data, "SimulationTime")
    steps = field(data, "StepCount")
    cloth.UpdatePropertyInformation()
    computed = cloth.GetPropertyValue("StepsComputed")
    checks.check(abs(time - 0.05 * frame) < 1e-12, "frame %d at t = %g (got %g)" % (frame, 0.05 * frame, time))
    checks.check(steps > previous_steps, "StepCount grows (%d after %d)" % (steps, previous_steps))
    checks.check(computed == steps, "incremental: %d steps computed for StepCount %d" % (computed, steps))
    previous_steps = steps

# The cloth hangs below its pins: every free particle below the pinned corners.
pinned = data.GetPointData().GetArray("Pinned")
points = data.GetPoints()
pin_z = max(points.GetPoint(p)[2] for p in range(data.GetNumberOfPoints()) if pinned.GetValue(p))
free_z = [points.GetPoint(p)[2] for p in range(data.GetNumberOfPoints()) if not pinned.GetValue(p)]
checks.check(pin_z == 1.0, "pins stay at z = 1 m (got %r)" % pin_z)
checks.check(max(free_z) < pin_z, "free particles hang below the pins")
checks.check(min(free_z) < 0.0, "the cloth sagged below its initial bottom (min z %g)" % min(free_z))
checks.check(all(math.isfinite(z) for z in free_z), "no NaN")
checks.finish()
