"""Writes the example ParaView state files of Data/examples (README, "Example
states"), each a small pipeline a user opens with File > Load State (the plugin
loaded) or in pvpython with LoadState:

  sphere-drape-obstacles-input.pvsm  a Horizontal Sheet dropped onto a Sphere
      source connected to the Obstacles input
  cusick-drape.pvsm   the Cusick drape test of cotton seen from above, its drape
      coefficient shown as text (Annotate Global Data)
  kes-bending-loop.pvsm   the virtual KES bending test of cotton, the specimen in
      a render view and its loop in a Line Chart, moment against curvature

    pvpython scripts/make-example-states.py PLUGIN [OUTDIR]

OUTDIR defaults to Data/examples. The states hold no file paths: any checkout
opens them. Regenerate them with this script after a property is renamed.
"""
import os
import sys

from paraview import simple

from cloth_views import drape_coefficient_text, from_above, grey, kes_bending_chart, strain_colouring, three_quarter

def fresh_session():
    simple.ResetSession()
    return simple.GetActiveViewOrCreate("RenderView")


def show_cloth(source, view):
    strain_colouring(simple.Show(simple.OutputPort(source, 0), view), view)


def save_state(path, view):
    """The animation over the source's output times, the view active, saved."""
    simple.GetAnimationScene().UpdateAnimationUsingDataTimeSteps()
    simple.SetActiveView(view)
    simple.SaveState(path)


def sphere_drape_with_obstacle_input(path):
    view = fresh_session()
    ball = simple.Sphere(registrationName="Ball", Center=[0.0, 0.0, -0.2], Radius=0.2, ThetaResolution=48,
                         PhiResolution=24)
    cloth = simple.ClothSimulation(registrationName="Sheet", Obstacles=[ball], Scene="Horizontal Sheet",
                                   Resolution=[33, 33], Spacing=1.0 / 32, Duration=2.0)
    grey(simple.Show(ball, view))
    show_cloth(cloth, view)
    three_quarter(view, [0.0, 0.0, -0.15], 2.6)
    save_state(path, view)


def cusick_drape(path):
    view = fresh_session()
    cusick = simple.ClothSimulation(registrationName="Cusick", Obstacles=[], Scene="Cusick Drape Test",
                                    Material="Cotton", Resolution=[31, 31], Duration=3.0, OutputInterval=0.1)
    show_cloth(cusick, view)
    grey(simple.Show(simple.OutputPort(cusick, 2), view))
    drape_coefficient_text(cusick, view, "Drape coefficient DC = ")
    from_above(view, 0.18)
    save_state(path, view)


def kes_bending_loop(path):
    view = fresh_session()
    kes = simple.ClothSimulation(registrationName="KESBending", Obstacles=[], Scene="KES Bending Test (Weft)",
                                 Material="Cotton", Resolution=[9, 9], Duration=1.0, OutputInterval=0.01)
    show_cloth(kes, view)
    three_quarter(view, [0.0, 0.0, 0.0], 0.05)
    layout = simple.CreateLayout("KES bending test")
    layout.AssignView(0, view)
    layout.SplitHorizontal(0, 0.5)  # the render view moves to cell 1
    chart = simple.CreateView("XYChartView")
    layout.AssignView(2, chart)
    kes_bending_chart(kes, chart)
    save_state(path, view)


def main():
    if len(sys.argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    simple.LoadPlugin(sys.argv[1], remote=False, ns=vars(simple))
    outdir = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), "..", "Data", "examples")
    for name, make in (("sphere-drape-obstacles-input.pvsm", sphere_drape_with_obstacle_input),
                       ("cusick-drape.pvsm", cusick_drape), ("kes-bending-loop.pvsm", kes_bending_loop)):
        path = os.path.join(outdir, name)
        make(path)
        print("make-example-states: wrote %s" % os.path.normpath(path))
    return 0


if __name__ == "__main__":
    sys.exit(main())
