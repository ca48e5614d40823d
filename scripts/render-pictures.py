"""The README's pictures, rendered by the project itself (pvbatch, under Xvfb):

    xvfb-run -a pvbatch scripts/render-pictures.py PLUGIN OUTDIR [--coarse]

or `bash scripts/render-pictures.sh [--coarse] [OUTDIR]`, which finds the
plugin and the display. Writes into OUTDIR (docs/images for the README):

  default-t0.png, default-t1.png, default-t2.png   the default scene (a cotton
      sheet dropped onto a ball) at t = 0, 0.5 s and its last time, 2 s
  cusick-cotton.png, cusick-wool.png   the Cusick drape of two shipped fabrics
      seen from above, with their drape coefficients
  double-tray.png    the double tray (self-collision on) at its last time
  kes-loop.png       the virtual KES bending test's loop of cotton in a Line Chart
  energy.png         kinetic and potential energy of the default scene over
      time, with Plot Global Variables Over Time

--coarse runs every scene on a coarse grid (CI checks that the script still
works, not what the pictures show); the committed pictures come from the full
run. Each picture is checked to be non-empty here before the script exits 0.
"""
import argparse
import os
import sys

from paraview import simple, servermanager

from cloth_views import chart_axes, drape_coefficient_text, from_above, grey, kes_bending_chart, strain_colouring
from cloth_views import three_quarter

IMAGE_SIZE = [480, 360]


def parse_arguments():
    parser = argparse.ArgumentParser(description="Render the README's pictures.")
    parser.add_argument("plugin", help="path to ClothSimulation.so")
    parser.add_argument("outdir", help="folder the PNGs go in")
    parser.add_argument("--coarse", action="store_true", help="coarse grids, for CI")
    return parser.parse_args()


def field_value(source, name, time):
    """A field-data value of the cloth at `time`."""
    source.UpdatePipeline(time)
    return servermanager.Fetch(source).GetFieldData().GetArray(name).GetValue(0)


def new_render_view():
    view = simple.CreateRenderView()
    view.ViewSize = IMAGE_SIZE
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    # ParaView 5.11 draws the background from its palette unless told not to.
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    return view


def show_scene(source, view, strain_range):
    """The cloth coloured by Strain over a fixed range (the same in every
    frame, so the pictures compare), and the scene's obstacles in grey."""
    cloth = simple.Show(simple.OutputPort(source, 0), view)
    lut = strain_colouring(cloth, view, strain_range, grow=False)
    lut.ApplyPreset("Viridis (matplotlib)", True)  # True: over the range just set
    bar = simple.GetScalarBar(lut, view)
    bar.Title = "Strain"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0.1, 0.1, 0.1]
    grey(simple.Show(simple.OutputPort(source, 2), view))
    return cloth


def save(view, outdir, name, written):
    path = os.path.join(outdir, name)
    simple.SaveScreenshot(path, view, ImageResolution=IMAGE_SIZE)
    written.append(path)


def default_scene(args, written):
    cloth = simple.ClothSimulation(Obstacles=[])  # every other property at its default
    if args.coarse:
        cloth.Resolution = [17, 17]
        cloth.Spacing = 1.0 / 16
    end = cloth.Duration
    view = new_render_view()
    show_scene(cloth, view, (0.0, 0.03))
    three_quarter(view, [0.0, 0.0, -0.1], 2.6)
    for k, t in enumerate((0.0, 0.5, end)):
        view.ViewTime = t
        simple.Render(view)
        save(view, args.outdir, "default-t%d.png" % k, written)
    simple.Delete(view)
    return cloth


def cusick(args, written):
    for material, name in (("Cotton", "cotton"), ("Wool", "wool")):
        n = 21 if args.coarse else 61
        cusick = simple.ClothSimulation(Obstacles=[], Scene="Cusick Drape Test", Material=material,
                                        Resolution=[n, n], Duration=1.0 if args.coarse else 3.0, OutputInterval=0.1)
        end = cusick.Duration
        view = new_render_view()
        show_scene(cusick, view, (0.0, 0.03))
        from_above(view, 0.17)
        dc = drape_coefficient_text(cusick, view, "%s: DC = " % material, name="DC " + material)
        simple.GetDisplayProperties(dc, view).Color = [0.1, 0.1, 0.1]
        view.ViewTime = end
        simple.Render(view)
        print("render-pictures: %s Cusick DC %.3f at %g s" % (material, field_value(cusick, "DrapeCoefficient", end), end))
        save(view, args.outdir, "cusick-%s.png" % name, written)
        simple.Delete(view)


def double_tray(args, written):
    n = 17 if args.coarse else 65
    tray = simple.ClothSimulation(Obstacles=[], Scene="Double Tray", SelfCollision=1, Resolution=[n, n],
                                  Spacing=1.0 / (n - 1))
    view = new_render_view()
    show_scene(tray, view, (0.0, 0.03))
    three_quarter(view, [0.0, 0.0, -0.12], 2.5)
    view.ViewTime = tray.Duration
    simple.Render(view)
    save(view, args.outdir, "double-tray.png", written)
    simple.Delete(view)


def kes_loop(args, written):
    test = simple.ClothSimulation(Obstacles=[], Scene="KES Bending Test (Weft)",
                                  Resolution=[5, 5] if args.coarse else [9, 9], Duration=1.0,
                                  OutputInterval=0.05 if args.coarse else 0.01)
    chart = simple.CreateView("XYChartView")
    chart.ViewSize = IMAGE_SIZE
    chart.ViewTime = test.Duration
    kes_bending_chart(test, chart)
    chart.ChartTitle = "Virtual KES bending test, cotton (weft)"
    simple.Render(chart)
    save(chart, args.outdir, "kes-loop.png", written)
    simple.Delete(chart)


def energy(cloth, args, written):
    # The energies are field data: ParaView 5.11's Plot Data Over Time offers
    # points, cells and rows only; Plot Global Variables Over Time reads field data.
    over_time = simple.PlotGlobalVariablesOverTime(Input=cloth)
    chart = simple.CreateView("XYChartView")
    chart.ViewSize = IMAGE_SIZE
    line = simple.Show(over_time, chart)
    line.UseIndexForXAxis = 0
    line.XArrayName = "Time"
    line.SeriesVisibility = ["KineticEnergy", "PotentialEnergy"]
    chart_axes(chart, "time (s)", "energy (J)", "Default scene: Plot Global Variables Over Time")
    simple.Render(chart)
    save(chart, args.outdir, "energy.png", written)
    simple.Delete(chart)


def drawn_fraction(path):
    """The share of the picture's pixels that differ from its corner pixel
    (the background): 0 for an empty view."""
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy

    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    pixels = vtk_to_numpy(reader.GetOutput().GetPointData().GetScalars())[:, :3]
    return float((abs(pixels.astype(int) - pixels[0].astype(int)).sum(axis=1) > 30).mean())


def main():
    args = parse_arguments()
    simple.LoadPlugin(args.plugin, remote=False, ns=vars(simple))
    os.makedirs(args.outdir, exist_ok=True)
    written = []
    cloth = default_scene(args, written)
    energy(cloth, args, written)
    cusick(args, written)
    double_tray(args, written)
    kes_loop(args, written)
    empty = []
    for path in written:
        drawn = drawn_fraction(path) if os.path.isfile(path) else 0.0
        print("render-pictures: wrote %s (%.0f%% drawn)" % (path, 100 * drawn))
        if drawn < 0.01:
            empty.append(path)
    if empty:
        print("render-pictures: error: empty or missing: %s" % ", ".join(empty), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
