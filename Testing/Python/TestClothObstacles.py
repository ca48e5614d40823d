"""pvpython: obstacles from the pipeline, as a ParaView user connects them. A
Sphere source on the Obstacles input: the Horizontal Sheet drapes over it, a
thickness above its surface, with Contact marked. An animated obstacle (a
Programmable Filter moving a Plane up with time): the cloth follows it even
when the animation jumps straight to the last time. The Cusick scene reports
its drape coefficient and nodes."""
from paraview import servermanager
import ClothTestSupport as support

support.load_plugin()
from paraview.simple import *  # noqa: E402,F403
checks = support.Checks()


def field(data, name):
    array = data.GetFieldData().GetArray(name)
    return array.GetValue(0) if array else float("nan")


# A sheet dropped on a Sphere source (ParaView's own, 32 x 32 facets).
sphere = Sphere(Center=[0.0, 0.0, -0.13], Radius=0.12, ThetaResolution=32, PhiResolution=32)
cloth = ClothSimulation(Obstacles=[sphere], Scene="Horizontal Sheet", Material="Custom", Resolution=[17, 17], Spacing=1.0 / 32,
                        ViscousDamping=3.0, C3=0.6, Duration=1.5, OutputInterval=0.1)
checks.check(cloth.Thickness == 0.005 and list(cloth.Friction) == [0.3, 0.25],
             "Thickness and Friction default to 5 mm and (0.3, 0.25)")
with support.CapturedErrors() as errors:
    cloth.UpdatePipeline(1.5)
checks.check("ERROR" not in errors.text, "the drape runs: " + errors.text)
out = servermanager.Fetch(cloth)
thickness = cloth.Thickness
checks.check(field(out, "MinObstacleDistance") >= 0.9 * thickness,
             "no particle inside the thickness: %g m" % field(out, "MinObstacleDistance"))
checks.check(field(out, "ContactCount") > 20, "the sheet lies on the sphere: %g contacts" % field(out, "ContactCount"))
contact = out.GetPointData().GetArray("Contact")
checks.check(contact is not None and contact.GetRange()[1] == 1, "the Contact point array marks them")
top = out.GetPoint(8 * 17 + 8)[2]
checks.check(abs(top - (-0.13 + 0.12 + thickness)) < 2e-3, "the centre rests on the sphere's top, z = %g" % top)
checks.check(out.GetPoint(0)[2] < -0.13, "the corners hang below its equator")

# An animated obstacle: a plane rising at 0.2 m/s, in a Programmable Filter
# that reads the time it is asked for.
plane = Plane(Origin=[-0.5, -0.5, 0.0], Point1=[0.5, -0.5, 0.0], Point2=[-0.5, 0.5, 0.0])
lift = ProgrammableFilter(Input=plane)
lift.RequestInformationScript = """
from paraview.vtk import vtkStreamingDemandDrivenPipeline as sddp
self.GetOutputInformation(0).Set(sddp.TIME_RANGE(), [0.0, 10.0], 2)
"""
lift.Script = """
from paraview.vtk import vtkStreamingDemandDrivenPipeline as sddp
info = self.GetOutputInformation(0)
t = info.Get(sddp.UPDATE_TIME_STEP()) if info.Has(sddp.UPDATE_TIME_STEP()) else 0.0
result = self.GetOutputDataObject(0)
result.ShallowCopy(self.GetInputDataObject(0, 0))
points = result.GetPoints()
moved = points.NewInstance()
moved.DeepCopy(points)
for k in range(moved.GetNumberOfPoints()):
    x, y, z = moved.GetPoint(k)
    moved.SetPoint(k, x, y, -0.02 + 0.2 * t)
result.SetPoints(moved)
"""
carried = ClothSimulation(Obstacles=[lift], Scene="Horizontal Sheet", Material="Custom", Resolution=[9, 9], Spacing=1.0 / 16,
                          ViscousDamping=3.0, Duration=1.0, OutputInterval=0.1)
with support.CapturedErrors() as errors:
    carried.UpdatePipeline(1.0)
checks.check("ERROR" not in errors.text, "the lifted sheet runs: " + errors.text)
out = servermanager.Fetch(carried)
expected = -0.02 + 0.2 * 1.0 + carried.Thickness
for k in (0, 40, 80):
    z = out.GetPoint(k)[2]
    checks.check(abs(z - expected) < 1e-3, "the rising plane carries particle %d to z = %g (got %g)" % (k, expected, z))

# The Cusick drape test in ParaView: its coefficient and nodes in the field data.
# paraview.simple connects the active source (here the last cloth) to a new
# proxy's first input: Obstacles=[] says there is none.
cusick = ClothSimulation(Obstacles=[], Scene="Cusick Drape Test", Resolution=[21, 21], Material="Wool",
                         Integrator="Semi-Implicit Euler", MaxTimeStep=0.01, Duration=1.0, OutputInterval=0.5)
cusick.UpdatePipeline(1.0)
out = servermanager.Fetch(cusick)
dc = field(out, "DrapeCoefficient")
checks.check(0.0 < dc < 1.0, "the drape coefficient is within (0, 1): %g" % dc)
checks.check(field(out, "DrapeNodes") >= 3, "the drape has folds: %g nodes" % field(out, "DrapeNodes"))
checks.check(out.GetNumberOfCells() < 20 * 20, "only the specimen's cells are output: %d" % out.GetNumberOfCells())
checks.finish()
