"""Example pvpython parameter study: how far the hanging cloth sags, and how much
it stretches, for several values of C0 (J).

    pvpython Data/examples/c0_study.py build/lib/paraview-5.11/plugins/ClothSimulation/ClothSimulation.so [N]

N is the grid resolution (default 33). Prints one line per C0: the lowest point
(m, pins at z = 1 m), the largest segment strain and the steps taken for 1 s.
"""
import sys

from paraview import simple, servermanager

simple.LoadPlugin(sys.argv[1], remote=False, ns=vars(simple))
n = int(sys.argv[2]) if len(sys.argv) > 2 else 33

cloth = simple.ClothSimulation(Scene="Hanging Cloth", Material="Custom", Resolution=[n, n], Spacing=1.0 / (n - 1),
                               Duration=1.0, OutputInterval=0.5)
print("%10s %12s %12s %10s" % ("C0 (J)", "min z (m)", "max strain", "steps"))
for c0 in (250.0, 500.0, 1000.0, 2000.0, 4000.0):
    cloth.C0 = c0
    cloth.UpdatePipeline(1.0)
    data = servermanager.Fetch(cloth)
    fields = data.GetFieldData()
    print("%10g %12.4f %12.4f %10d" % (c0, data.GetBounds()[4],
                                      fields.GetArray("MaxStrain").GetValue(0),
                                      fields.GetArray("StepCount").GetValue(0)))
