"""The source under MPI: pvbatch on 2 ranks outputs the cloth once.

    pvpython TestClothPiecesMPI.py PLUGIN reference FOLDER [distributed]       (one process)
    mpiexec -n 2 pvbatch TestClothPiecesMPI.py PLUGIN check FOLDER [distributed]

`reference` writes the whole cloth of each scene below, as one process computes
it, to FOLDER/<scene>.vtp. `check` runs the same scenes through pvbatch's
parallel pipeline (the script runs on rank 0, the pipeline on every rank) and
checks, for each: the two ranks' pieces have the same field data, equal to the
single-process run's; the pieces appended on rank 0, their ghost cells
removed and coincident points merged, have the single-process run's point and
cell counts; the points no piece marks as another's (vtkGhostType
DUPLICATEPOINT), in rank order, are the single-process run's particles, within
1e-12 m. The scenes: the hanging cloth, and a sheet dropped on a Sphere source
on the Obstacles input (which every rank must ask for whole, or each would
drape over its own piece of the sphere). Testing/Plugin/TestClothPieces.cxx
checks the pieces themselves in one process.

With `distributed`, the scenes run with the explicit integrators, which split
the cloth's rows across the ranks (each rank simulates its own rows and a halo,
README "Parallel runs (MPI)"): the same checks, and the field data says that 2
ranks computed the cloth (ComputingRanks; 1 in the single-process reference)
and that halo rows were sent (HaloBytesSent), entries left out of the
comparison with the reference. Otherwise every rank runs the whole simulation
(the default implicit integrator), and says 1."""
import os
import sys

from paraview import servermanager
from paraview.vtk import vtkMultiProcessController
from vtkmodules.vtkCommonDataModel import vtkDataSetAttributes, vtkPolyData
from vtkmodules.vtkFiltersCore import vtkCleanPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

import ClothTestSupport as support

support.load_plugin()
from paraview.simple import ClothSimulation, Sphere  # noqa: E402

checks = support.Checks()
TOLERANCE = 1e-12  # m, and relative for the other arrays
TIME = 0.2  # s


DISTRIBUTED = len(sys.argv) == 5 and sys.argv[4] == "distributed"
# The field entries that say how the cloth was computed, not what it is.
HOW_COMPUTED = ("ComputingRanks", "HaloBytesSent")


def scenes():
    """name -> the source, configured; the Sphere obstacle is created with it."""
    if DISTRIBUTED:
        yield "hanging-explicit-euler", lambda: ClothSimulation(
            Obstacles=[], Scene="Hanging Cloth", Material="Custom", Resolution=[9, 13], Spacing=1.0 / 12,
            Integrator="Explicit Euler", BiasBendingRatio=0.5, kBending=[0.2, 0.2], kShear=0.5, Duration=TIME,
            OutputInterval=0.1)
        yield "sheet-on-sphere-leapfrog", lambda: ClothSimulation(
            Obstacles=[Sphere(Center=[0.0, 0.0, -0.16], Radius=0.15, ThetaResolution=24, PhiResolution=24)],
            Scene="Horizontal Sheet", Material="Custom", Resolution=[11, 11], Spacing=0.04, ViscousDamping=3.0,
            Integrator="Leapfrog", Duration=TIME, OutputInterval=0.1)
        yield "sphere-drape-rk4", lambda: ClothSimulation(
            Obstacles=[], Scene="Drape Over Sphere", Material="Custom", Resolution=[11, 11], Spacing=0.04,
            ViscousDamping=3.0, Integrator="RK4", Duration=TIME, OutputInterval=0.1)
        return
    yield "hanging", lambda: ClothSimulation(Obstacles=[], Scene="Hanging Cloth", Material="Custom",
                                             Resolution=[9, 13], Spacing=1.0 / 12, Duration=TIME,
                                             OutputInterval=0.1)
    yield "sheet-on-sphere", lambda: ClothSimulation(
        Obstacles=[Sphere(Center=[0.0, 0.0, -0.16], Radius=0.15, ThetaResolution=24, PhiResolution=24)],
        Scene="Horizontal Sheet", Material="Custom", Resolution=[11, 11], Spacing=0.04, ViscousDamping=3.0,
        Duration=TIME, OutputInterval=0.1)


def field_values(data):
    """The field data as {name: tuple of values} (strings for text arrays)."""
    fd = data.GetFieldData()
    values = {}
    for k in range(fd.GetNumberOfArrays()):
        a = fd.GetAbstractArray(k)
        values[a.GetName()] = tuple(a.GetVariantValue(i).ToString() if not a.IsNumeric() else a.GetVariantValue(i).ToDouble()
                                    for i in range(a.GetNumberOfValues()))
    return values


def same_fields(a, b, tolerance):
    """Field values equal, numbers within `tolerance` relative (NaN equals NaN)."""
    if a.keys() != b.keys():
        return False
    for name in a:
        if len(a[name]) != len(b[name]):
            return False
        for x, y in zip(a[name], b[name]):
            if isinstance(x, float):
                if not (x == y or (x != x and y != y) or abs(x - y) <= tolerance * max(1.0, abs(x))):
                    return False
            elif x != y:
                return False
    return True


def ghost_flags(attributes):
    ghosts = attributes.GetArray(vtkDataSetAttributes.GhostArrayName())
    return [int(ghosts.GetValue(i)) for i in range(ghosts.GetNumberOfTuples())] if ghosts else None


def write_reference(folder):
    for name, make in scenes():
        cloth = make()
        cloth.UpdatePipeline(TIME)
        writer = vtkXMLPolyDataWriter()
        writer.SetInputData(servermanager.Fetch(cloth))
        writer.SetFileName(os.path.join(folder, name + ".vtp"))
        writer.SetDataModeToBinary()
        checks.check(writer.Write() == 1, "%s: the reference is written" % name)


def check_scene(name, cloth, reference):
    ranks = [servermanager.Fetch(cloth, rank) for rank in (0, 1)]
    ref_fields = field_values(reference)
    # vtkXMLPolyDataWriter writes the data's time as a field array of its own.
    ref_fields.pop("TimeValue", None)
    for rank, piece in enumerate(ranks):
        checks.check(0 < piece.GetNumberOfPoints() < reference.GetNumberOfPoints(),
                     "%s: rank %d outputs a piece of the cloth, %d of its %d points"
                     % (name, rank, piece.GetNumberOfPoints(), reference.GetNumberOfPoints()))
        checks.check(ghost_flags(piece.GetPointData()) is not None and ghost_flags(piece.GetCellData()) is not None,
                     "%s: rank %d marks its ghost points and cells" % (name, rank))
    checks.check(same_fields(field_values(ranks[0]), field_values(ranks[1]), 0.0),
                 "%s: the same field data on both ranks" % name)
    fields = field_values(ranks[1])
    expected_ranks = 2 if DISTRIBUTED else 1
    checks.check(fields.get("ComputingRanks") == (expected_ranks,) and ref_fields.get("ComputingRanks") == (1,),
                 "%s: ComputingRanks %s on 2 ranks (expected %d), %s on one process"
                 % (name, fields.get("ComputingRanks"), expected_ranks, ref_fields.get("ComputingRanks")))
    checks.check((fields.get("HaloBytesSent", (0,))[0] > 0) == DISTRIBUTED,
                 "%s: HaloBytesSent %s" % (name, fields.get("HaloBytesSent")))
    for entry in HOW_COMPUTED:
        fields.pop(entry, None)
        ref_fields.pop(entry, None)
    differ = sorted(k for k in ref_fields if not same_fields({k: ref_fields[k]}, {k: fields.get(k, ())}, TOLERANCE))
    checks.check(fields.keys() == ref_fields.keys() and not differ,
                 "%s: the field data is the single-process run's (differ: %s)" % (name, ", ".join(differ)))

    # The pieces appended on rank 0, as servermanager.Fetch gathers them.
    merged = servermanager.Fetch(cloth)
    point_ghosts = ghost_flags(merged.GetPointData())
    cell_ghosts = ghost_flags(merged.GetCellData())
    if point_ghosts is None or cell_ghosts is None:
        checks.check(False, "%s: the appended pieces keep vtkGhostType" % name)
        return
    owned = [p for p, flag in enumerate(point_ghosts) if not flag & vtkDataSetAttributes.DUPLICATEPOINT]
    owned_cells = sum(1 for flag in cell_ghosts if not flag & vtkDataSetAttributes.DUPLICATECELL)
    checks.check(len(owned) == reference.GetNumberOfPoints(),
                 "%s: the points no rank marks as another's are the cloth's %d, got %d"
                 % (name, reference.GetNumberOfPoints(), len(owned)))
    checks.check(owned_cells == reference.GetNumberOfCells(), "%s: the cells that are no ghosts are the cloth's %d, got %d"
                 % (name, reference.GetNumberOfCells(), owned_cells))
    # Merged: ghost cells out, the points the ranks share merged into one.
    without_ghosts = vtkPolyData()
    without_ghosts.DeepCopy(merged)
    without_ghosts.RemoveGhostCells()
    clean = vtkCleanPolyData()
    clean.SetInputData(without_ghosts)
    clean.SetTolerance(0.0)
    clean.ConvertPolysToLinesOff()
    clean.ConvertLinesToPointsOff()
    clean.PointMergingOn()
    clean.Update()
    one = clean.GetOutput()
    checks.check(one.GetNumberOfPoints() == reference.GetNumberOfPoints()
                 and one.GetNumberOfCells() == reference.GetNumberOfCells(),
                 "%s: merged, %d points and %d cells, one process: %d and %d"
                 % (name, one.GetNumberOfPoints(), one.GetNumberOfCells(), reference.GetNumberOfPoints(),
                    reference.GetNumberOfCells()))
    if len(owned) != reference.GetNumberOfPoints():
        return
    # The owned points in rank order are the particles in grid order.
    moved = max(abs(merged.GetPoint(p)[c] - reference.GetPoint(k)[c]) for k, p in enumerate(owned) for c in range(3))
    checks.check(moved <= TOLERANCE, "%s: positions within %g m of one process's, differ by %g m" % (name, TOLERANCE, moved))
    ref_pd = reference.GetPointData()
    for a in range(ref_pd.GetNumberOfArrays()):
        ref_array = ref_pd.GetArray(a)
        array = merged.GetPointData().GetArray(ref_array.GetName())
        if array is None:
            checks.check(False, "%s: point array %s kept" % (name, ref_array.GetName()))
            continue
        scale = max(1.0, max(abs(v) for v in ref_array.GetRange(-1)))
        worst = max(abs(array.GetComponent(p, c) - ref_array.GetComponent(k, c))
                    for k, p in enumerate(owned) for c in range(ref_array.GetNumberOfComponents()))
        checks.check(worst <= TOLERANCE * scale, "%s: %s within %g of one process's, differs by %g"
                     % (name, ref_array.GetName(), TOLERANCE * scale, worst))
    print("%s: %d points, %d cells on %d + %d points of the two ranks; positions differ by at most %g m"
          % (name, len(owned), owned_cells, ranks[0].GetNumberOfPoints(), ranks[1].GetNumberOfPoints(), moved))


def check_ranks(folder):
    size = vtkMultiProcessController.GetGlobalController().GetNumberOfProcesses()
    if size != 2:
        sys.exit("check: run on 2 MPI ranks (mpiexec -n 2 pvbatch ...), not %d" % size)
    for name, make in scenes():
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(folder, name + ".vtp"))
        reader.Update()
        reference = reader.GetOutput()
        if reference.GetNumberOfPoints() == 0:
            sys.exit("%s: no reference in %s: run the reference mode first" % (name, folder))
        cloth = make()
        with support.CapturedErrors() as errors:
            cloth.UpdatePipeline(TIME)
        checks.check("ERROR" not in errors.text, "%s runs: %s" % (name, errors.text))
        check_scene(name, cloth, reference)


if len(sys.argv) not in (4, 5) or sys.argv[2] not in ("reference", "check") or \
        (len(sys.argv) == 5 and not DISTRIBUTED):
    sys.exit(__doc__)
os.makedirs(sys.argv[3], exist_ok=True)
(write_reference if sys.argv[2] == "reference" else check_ranks)(sys.argv[3])
checks.finish()
