"""The looks shared by the README pictures (render-pictures.py) and the example
states (make-example-states.py): Strain colouring, grey obstacles, the cameras
and the KES loop chart. The GUI does the same on its own on first show
(Plugin/pqClothViewBehavior.h)."""
from paraview import simple

GREY = [0.65, 0.65, 0.68]
KES_BENDING_X = "curvature [1/cm]"
KES_BENDING_Y = "moment [gf*cm/cm]"


def strain_colouring(representation, view, strain_range=(0.0, 0.02), grow=True):
    """Colour by Strain over `strain_range`; with `grow`, the map grows with the
    data at every time step (a sheet at rest at t = 0 has zero Strain)."""
    simple.ColorBy(representation, ("POINTS", "Strain"))
    lut = simple.GetColorTransferFunction("Strain")
    lut.AutomaticRescaleRangeMode = "Grow and update every timestep" if grow else "Never"
    lut.RescaleTransferFunction(*strain_range)
    representation.SetScalarBarVisibility(view, True)
    return lut


def grey(representation):
    representation.ColorArrayName = ["POINTS", ""]
    representation.DiffuseColor = GREY
    representation.AmbientColor = GREY


def three_quarter(view, focal, distance):
    """From the front right, a little above, z up."""
    view.CameraFocalPoint = focal
    view.CameraPosition = [focal[0] + 0.55 * distance, focal[1] - 0.75 * distance, focal[2] + 0.45 * distance]
    view.CameraViewUp = [0.0, 0.0, 1.0]


def from_above(view, half_height):
    """Straight down in parallel projection: the Cusick drape's shadow."""
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraPosition = [0.0, 0.0, 1.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelProjection = 1
    view.CameraParallelScale = half_height


def drape_coefficient_text(cusick, view, prefix, name="DC"):
    """The drape coefficient at the view's time, as text in the view."""
    dc = simple.AnnotateGlobalData(registrationName=name, Input=cusick, SelectArrays="DrapeCoefficient",
                                   Prefix=prefix, Format="%.3f")
    text = simple.Show(dc, view)
    text.WindowLocation = "Upper Left Corner"
    text.FontSize = 16
    return dc


def chart_axes(chart, bottom, left, title=""):
    chart.BottomAxisTitle = bottom
    chart.LeftAxisTitle = left
    chart.ChartTitle = title


def kes_bending_chart(kes, chart):
    """The bending loop (port 1) against curvature, not the row index."""
    loop = simple.Show(simple.OutputPort(kes, 1), chart)
    loop.UseIndexForXAxis = 0
    loop.XArrayName = KES_BENDING_X
    loop.SeriesVisibility = [KES_BENDING_Y]
    chart_axes(chart, "curvature (1/cm)", "moment per width (gf cm/cm)")
    return loop
