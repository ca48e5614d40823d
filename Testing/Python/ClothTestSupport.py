"""Helpers shared by the pvpython tests: load the plugin given on the command
line, capture VTK error messages, report failures with a non-zero exit."""
import sys

from paraview.vtk import vtkOutputWindow, vtkStringOutputWindow


def load_plugin():
    """Loads the plugin library named by argv[1] into the caller's namespace."""
    # Imported here: paraview.simple starts a ParaView session (an MPI
    # singleton), which a plain-Python test driver that launches mpiexec
    # itself must not be.
    from paraview import simple

    if len(sys.argv) < 2:
        sys.exit("usage: pvpython %s /path/to/ClothSimulation.so" % sys.argv[0])
    simple.LoadPlugin(sys.argv[1], remote=False, ns=vars(simple))


class CapturedErrors:
    """Within the block, VTK messages go to a string instead of the terminal
    (pvpython's own print also goes through the output window, so the original
    window is put back on exit)."""

    def __enter__(self):
        self._saved = vtkOutputWindow.GetInstance()
        self._window = vtkStringOutputWindow()
        vtkOutputWindow.SetInstance(self._window)
        self.text = ""
        return self

    def __exit__(self, *exc):
        self.text = self._window.GetOutput()
        vtkOutputWindow.SetInstance(self._saved)
        return False


class Checks:
    def __init__(self):
        self.failures = []

    def check(self, condition, message):
        if not condition:
            self.failures.append(message)
            print("FAIL: " + message)

    def finish(self):
        if self.failures:
            print("%d check(s) failed" % len(self.failures))
            sys.exit(1)
        print("all checks passed")
