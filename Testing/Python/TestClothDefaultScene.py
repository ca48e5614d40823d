"""The default scene as a script sees it: a real fabric (Cotton) dropped onto
the scene's ball, which is on the Obstacles output port; between the first and
the last output time the cloth's bounds change by more than 10 % of its size
(it falls and drapes), and it ends on the ball, not through it; another scene
brings its own obstacles to the port. On a coarse grid
over the default 1 m sheet; the GUI tests check the same scene on screen."""
import ClothTestSupport as support

support.load_plugin()  # before the import below, so it brings ClothSimulation along
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F403

checks = support.Checks()
cloth = ClothSimulation(Obstacles=[], Resolution=[17, 17], Spacing=1.0 / 16)
checks.check(cloth.Scene == "Drape Over Sphere" and cloth.Material == "Cotton",
             "the default is a Cotton drape over the sphere: %s, %s" % (cloth.Scene, cloth.Material))
times = cloth.TimestepValues
with support.CapturedErrors() as errors:
    cloth.UpdatePipeline(times[0])
    first = servermanager.Fetch(cloth).GetBounds()
    cloth.UpdatePipeline(times[-1])
    last = servermanager.Fetch(cloth).GetBounds()
    ball = servermanager.Fetch(cloth, idx=2)
checks.check(errors.text == "", "the default scene runs without errors: %s" % errors.text[:300])
size = max(first[1] - first[0], first[3] - first[2], first[5] - first[4])
change = max(abs(a - b) for a, b in zip(first, last))
checks.check(change > 0.1 * size, "the bounds change by %.3f m, more than 10 %% of the %.3f m sheet" % (change, size))
checks.check(ball.GetNumberOfPoints() > 0, "the ball is on the Obstacles port")
top = ball.GetBounds()[5]
checks.check(abs(ball.GetBounds()[1] - 0.25) < 1e-3 and abs(top - 0.25) < 1e-3, "a ball of radius 0.25 m at the origin")
checks.check(top < last[5] < top + 2 * cloth.Thickness, "the sheet's top rests on the ball: %.4f m" % last[5])

# Port 2 follows a change of scene (it is drawn once per build): the trays of
# the Double Tray span 0.4 of the 1 m sheet's width either side, tops at z = 0.
cloth.Scene = "Double Tray"
cloth.UpdatePipeline(times[1])
trays = servermanager.Fetch(cloth, idx=2).GetBounds()
# (The points are floats: 1e-6 m.)
checks.check(abs(trays[1] - 0.4) < 1e-6 and abs(trays[5]) < 1e-6, "the trays replace the ball: %s" % (trays,))
checks.finish()
