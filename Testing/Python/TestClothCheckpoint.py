"""Checkpoint and resume in ParaView: a source with CheckpointFile and
CheckpointInterval writes the run's state on schedule even when the animation
jumps to a later time; a second source with ResumeFrom offers the time steps
from the checkpoint's time on and gives, at the last one, the very positions
(bit for bit) of the source that never stopped; a checkpoint of another
resolution is refused with an error naming it and no output."""
import os
import tempfile

import ClothTestSupport as support

support.load_plugin()  # before the import below, so it brings ClothSimulation along
from paraview import servermanager  # noqa: E402
from paraview.simple import *  # noqa: E402,F403
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

checks = support.Checks()
folder = tempfile.mkdtemp()
ckp = os.path.join(folder, "drape.ckp")
common = dict(Obstacles=[], Resolution=[13, 13], Spacing=1.0 / 12, Duration=1.0, OutputInterval=0.1)

writer = ClothSimulation(CheckpointFile=ckp, CheckpointInterval=0.5, **common)
with support.CapturedErrors() as errors:
    writer.UpdatePipeline(0.7)  # a jump past the checkpoint time: written at 0.5 on the way
checks.check(errors.text == "", "the checkpointing run: %s" % errors.text[:300])
checks.check(os.path.exists(ckp), "the checkpoint is written at 0.5 s on the way to 0.7 s")

# The uninterrupted run of the comparison stops at 0.5 s on its way, as the
# writer did: runs that land on the same times take the same steps (a run
# that jumps from 0 to 1 s takes others, and a drape's folds are sensitive to
# them).
stopping = ClothSimulation(**common)
stopping.UpdatePipeline(0.5)
stopping.UpdatePipeline(1.0)
x_stopping = vtk_to_numpy(servermanager.Fetch(stopping).GetPoints().GetData()).copy()

resumed = ClothSimulation(ResumeFrom=ckp, **common)
times = list(resumed.TimestepValues)
checks.check(abs(times[0] - 0.5) < 1e-12 and abs(times[-1] - 1.0) < 1e-12 and len(times) == 6,
             "the resumed source offers 0.5 .. 1 s: %r" % times)
with support.CapturedErrors() as errors:
    resumed.UpdatePipeline(1.0)
checks.check(errors.text == "", "the resumed run: %s" % errors.text[:300])
x_resumed = vtk_to_numpy(servermanager.Fetch(resumed).GetPoints().GetData()).copy()
checks.check(x_resumed.tobytes() == x_stopping.tobytes(),
             "resumed and uninterrupted differ at 1 s by up to %g m" % abs(x_resumed - x_stopping).max())

# Asking a resumed source for a time before its checkpoint gives the checkpoint's state.
resumed.UpdatePipeline(0.2)
field = servermanager.Fetch(resumed).GetFieldData()
checks.check(abs(field.GetArray("SimulationTime").GetValue(0) - 0.5) < 1e-12, "before the checkpoint: its time")

other = ClothSimulation(ResumeFrom=ckp, **dict(common, Resolution=[15, 13]))
with support.CapturedErrors() as errors:
    other.UpdatePipeline(1.0)
checks.check("Resolution is 13 13 there, 15 13 here" in errors.text, "another resolution is refused: %s" % errors.text[:400])
checks.check(servermanager.Fetch(other).GetNumberOfPoints() == 0, "and gives no output")
# The KES instruments have no checkpoints: said, not ignored.
kes = ClothSimulation(Scene="KES Bending Test (Weft)", ResumeFrom=ckp)
with support.CapturedErrors() as errors:
    kes.UpdatePipeline(0.0)
checks.check("the KES tests are quasi-static instruments without checkpoints" in errors.text,
             "a KES scene refuses ResumeFrom: %s" % errors.text[:300])
checks.finish()
