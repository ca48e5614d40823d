"""pvpython: the virtual KES bending test as a ParaView user runs it. The Wool
preset is bent through the KES cycle; the loop on the second output port is
saved with ParaView's own CSV writer and read back as a Material File, and the
fabric it gives (field data kBending, dBending) is wool's weft B and 2HB within
5 %: the virtual instrument's output is a measured loop the simulator accepts."""
import os
import tempfile

from paraview import servermanager
import ClothTestSupport as support

support.load_plugin()
from paraview.simple import *  # noqa: E402,F403
checks = support.Checks()

kes = ClothSimulation(Scene="KES Bending Test (Weft)", Material="Wool", Resolution=[9, 5],
                      Duration=1.0, OutputInterval=0.25)
kes.UpdatePipeline(1.0)
specimen = servermanager.Fetch(kes)
fd = specimen.GetFieldData()
b, hb = fd.GetArray("B").GetValue(0), fd.GetArray("2HB").GetValue(0)
checks.check(abs(b - 0.08) < 0.004, "wool weft B = 0.08 gf cm^2/cm, read %g" % b)
checks.check(abs(hb - 0.03) < 0.0015, "wool weft 2HB = 0.03 gf cm/cm, read %g" % hb)

loop = servermanager.Fetch(kes, idx=1)
checks.check(loop.GetNumberOfRows() == 401, "the whole cycle on port 1, %d rows" % loop.GetNumberOfRows())

folder = tempfile.mkdtemp()
path = os.path.join(folder, "wool-weft-loop.csv")
SaveData(path, proxy=OutputPort(kes, 1), Precision=10)
checks.check(os.path.exists(path), "ParaView wrote the loop as CSV")

# Obstacles=[]: paraview.simple would connect the active source (the KES
# specimen) to the new cloth's Obstacles input.
cloth = ClothSimulation(Obstacles=[], Resolution=[9, 9], Spacing=0.125, Duration=0.1, OutputInterval=0.1,
                        MaterialFile=path)
with support.CapturedErrors() as errors:
    cloth.UpdatePipeline(0.0)
    fabric = servermanager.Fetch(cloth).GetFieldData()
checks.check(errors.text == "", "the saved loop is accepted as a Material File (got %r)" % errors.text[:300])
k = fabric.GetArray("kBending")
d = fabric.GetArray("dBending")
if k is not None and d is not None:
    for component in (0, 1):
        checks.check(abs(k.GetComponent(0, component) - 0.08) < 0.004,
                     "fitted k = B %g, wool's weft 0.08" % k.GetComponent(0, component))
        checks.check(abs(-2.0 * d.GetComponent(0, component) - 0.03) < 0.0015,
                     "fitted 2|d| = 2HB %g, wool's weft 0.03" % (-2.0 * d.GetComponent(0, component)))
else:
    checks.check(False, "no kBending/dBending field data")
checks.check(fabric.GetArray("LoopFitRmsError") is not None, "the fit's error is reported")
os.unlink(path)
os.rmdir(folder)
checks.finish()
