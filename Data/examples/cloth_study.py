"""Parameter studies of the Cloth Simulation source, spread over the MPI ranks
of pvbatch: a table of cases in, one row of results per case out.

    import cloth_study
    cloth_study.load_plugin(PLUGIN)
    names, cases = cloth_study.read_cases("cases.csv")
    rows = cloth_study.run_study(names, cases)      # the rows on rank 0, None elsewhere
    if rows is not None:
        cloth_study.write_csv(names, rows, "out.csv")
        table = cloth_study.results_table(names, rows)  # a vtkTable

study.py is the command line on top of it. A case is a row of the cases CSV:
a `case` column (its name) and columns named as the source's properties
(README, "Properties": `C0`, `Resolution`, `Scene`, `Material`, ...), each cell
as the property takes it: a number, several separated by spaces for a vector
(`33 33`), a menu's label (`Hanging Cloth`) or a file name; an empty cell
leaves the property at its default. Lines starting with # are comments. Each
case runs to its Duration, in a source of its own (created, set, run, deleted).

Results, one row per case in the cases' order: `case`, the case's inputs as
written, `status` (`ok` or `failed`), `message` (the source's error for a
failed case, e.g. a bad property value, or its warnings), `rank` (which ran
it), `wall_s` (its seconds), then every field array of the cloth at the end,
named as in the source's field data (README, "Output": `SimulationTime`,
`StepCount`, `KineticEnergy`, `PotentialEnergy`, `MaxStrain`,
`DrapeCoefficient` for the Cusick test, ...; a pair as `kBending Weft`,
`kBending Warp`); an output named as an input column gets ` (output)`. A
failed case has empty outputs; it does not stop the others.

How the cases are spread: under `mpiexec -n N pvbatch --symmetric`, each rank
runs this script itself and takes the cases k with k mod N = its rank
(round-robin, in the cases' order), then rank 0 gathers every rank's rows
(vtkMultiProcessController, the MPI controller pvbatch started). Without
MPI (pvpython, or pvbatch on one process) the one process runs them all. Why
--symmetric and why not the pipeline: pvbatch without it runs the script on
rank 0 only, and every ParaView pipeline update there (UpdatePipeline, Fetch)
runs on all ranks together, each rank computing the same case (the source's
pieces, README "Parallel runs"), so N ranks would be no faster than one.
With --symmetric each rank's ParaView session is its own: the case's source
is a proxy of that rank alone, its properties are set through the proxy
(menus by label, as in any pvpython script), and its VTK algorithm
(GetClientSideObject) is updated directly, as one whole piece (piece 0 of 1),
without the servermanager's collective update or data information. Running
`clothsim` once per case instead would need each property's name mapped to
a command-line flag and its JSON's fields to the source's. mpi4py is not
needed. The cases' cost decides the balance: round-robin suits cases of
similar cost.

Threads: each rank runs its cases with Core's thread pool, OMP_NUM_THREADS
threads (all cores when unset): with N ranks on C cores, C / N each.
"""
import csv
import json
import math
import re
import time

from paraview import servermanager, simple
from paraview.modules.vtkRemotingCore import vtkProcessModule
from paraview.vtk import vtkMultiProcessController, vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkCommonCore import (VTK_DOUBLE, VTK_FLOAT, vtkDoubleArray, vtkIntArray, vtkLogger, vtkStringArray,
                                      vtkUnsignedCharArray)
from vtkmodules.vtkCommonDataModel import vtkTable

CASE = "case"  # the column naming each case
RESULT_COLUMNS = ("status", "message", "rank", "wall_s")
GATHER_TAG = 1717  # the message tag of the rows sent to rank 0


class StudyError(Exception):
    """A table of cases the study cannot run at all (not one case's failure)."""


def load_plugin(path):
    """Loads the Cloth Simulation plugin in this process (each rank loads its own)."""
    simple.LoadPlugin(path, remote=False, ns=vars(simple))


def read_cases(path):
    """The property columns and the cases of a cases CSV: (names, [(case name, {property: text})]).
    Checks the header against the source's properties: an unknown column, a
    missing or repeated case column, or an input (Obstacles) is a StudyError."""
    with open(path, newline="", encoding="utf-8") as f:
        rows = [r for r in csv.reader(line for line in f if not line.lstrip().startswith("#")) if any(c.strip() for c in r)]
    if not rows:
        raise StudyError("%s: no header and no cases" % path)
    header = [c.strip() for c in rows[0]]
    if header.count(CASE) != 1:
        raise StudyError("%s: the header needs one column '%s' naming each case, got %s" % (path, CASE, header))
    names = [c for c in header if c != CASE]
    reserved = [c for c in names if c in RESULT_COLUMNS]
    if reserved:
        raise StudyError("%s: %s name result columns, not properties" % (path, ", ".join(reserved)))
    check_property_names(names, path)
    cases = []
    for line, row in enumerate(rows[1:], start=2):
        if len(row) > len(header):
            raise StudyError("%s: case %d has %d cells, the header %d" % (path, line - 1, len(row), len(header)))
        cells = dict(zip(header, [c.strip() for c in row] + [""] * (len(header) - len(row))))
        name = cells.pop(CASE) or "case %d" % (line - 1)
        cases.append((name, cells))
    if len(set(name for name, _ in cases)) != len(cases):
        raise StudyError("%s: two cases have the same name" % path)
    return names, cases


def check_property_names(names, where):
    """Every name is a property of the source that a case can set."""
    probe = simple.ClothSimulation(Obstacles=[])
    try:
        known = [p for p in probe.ListProperties()
                 if p != "Obstacles" and not probe.GetProperty(p).SMProperty.GetInformationOnly()]
        unknown = [n for n in names if n not in known]
        if "Obstacles" in names:
            raise StudyError("%s: Obstacles is the source's input, not a property a case can set" % where)
        if unknown:
            raise StudyError("%s: no property %s of the Cloth Simulation source (its properties: %s)"
                             % (where, ", ".join(repr(n) for n in unknown), ", ".join(known)))
        if len(set(names)) != len(names):
            raise StudyError("%s: a property column is repeated" % where)
    finally:
        simple.Delete(probe)


def property_value(prop, name, text):
    """The value to give property `name` (a servermanager property) for the
    cell `text`; ValueError naming the property when the text does not fit."""
    sm = prop.SMProperty
    if isinstance(prop, servermanager.EnumerationProperty):
        if text not in prop.Available:  # a menu's label, which may hold spaces
            raise ValueError("%s: %r is not one of %s" % (name, text, ", ".join(prop.Available)))
        return text
    if sm.IsA("vtkSMStringVectorProperty"):
        return text  # a file name, which may hold spaces
    tokens = text.split()
    count = sm.GetNumberOfElements()
    if len(tokens) != count:
        raise ValueError("%s takes %d value%s, got %r" % (name, count, "s" if count > 1 else "", text))
    convert, kind = (int, "an integer") if sm.IsA("vtkSMIntVectorProperty") else (float, "a number")
    values = []
    for token in tokens:
        try:
            values.append(convert(token))
        except ValueError:
            raise ValueError("%s expects %s, got %r" % (name, kind, token)) from None
    return values if count > 1 else values[0]


def source_messages(text, kind):
    """The messages of the VTK output window's `text` of `kind` (ERROR or
    Warning) that the source itself gave, without the file, line and object
    address; the pipeline's own 'returned failure' echo left out."""
    found = re.findall(r"%s: In [^\n]*\n(\w+) \(0x[0-9a-fA-F]+\): (.*?)\n\n" % kind, text, re.S)
    return [message.strip() for cls, message in found if cls == "vtkClothSimulation"]


def field_outputs(data):
    """The cloth's field data as {column: value}: numbers as floats, or ints
    for integer arrays (StepCount), a pair's components as 'name component',
    text as str."""
    fd = data.GetFieldData()
    values = {}
    for k in range(fd.GetNumberOfArrays()):
        a = fd.GetAbstractArray(k)
        name = a.GetName()
        if not a.IsNumeric():
            values[name] = a.GetVariantValue(0).ToString() if a.GetNumberOfValues() else ""
            continue
        components = a.GetNumberOfComponents()
        integral = a.GetDataType() not in (VTK_FLOAT, VTK_DOUBLE)
        for c in range(components):
            label = name if components == 1 else "%s %s" % (name, a.GetComponentName(c) or c)
            value = a.GetComponent(0, c) if a.GetNumberOfTuples() else math.nan
            values[label] = int(value) if integral and math.isfinite(value) else value
    return values


def run_case(name, inputs, rank=0):
    """Runs one case in this process: a source of its own with the inputs
    ({property: text}, empty text for the default) set, advanced to its
    Duration as one whole piece. Its result row (a dict)."""
    row = {CASE: name}
    row.update(inputs)
    row.update(status="failed", message="", rank=rank, wall_s=0.0)
    start = time.perf_counter()
    cloth = simple.ClothSimulation(Obstacles=[])
    saved = vtkOutputWindow.GetInstance()
    window = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(window)  # pvpython's own print goes here too: nothing printed until restored
    # The source's error is the row's message: not on stderr as well, with the
    # executive's dump of the failed request after it.
    verbosity = vtkLogger.GetCurrentVerbosityCutoff()
    vtkLogger.SetStderrVerbosity(vtkLogger.VERBOSITY_OFF)
    try:
        for prop_name, text in inputs.items():
            if text:
                cloth.SetPropertyWithName(prop_name, property_value(cloth.GetProperty(prop_name), prop_name, text))
        cloth.UpdateVTKObjects()
        algorithm = cloth.GetClientSideObject()
        done = algorithm.UpdateTimeStep(cloth.Duration, 0, 1, 0)
        output = algorithm.GetOutputDataObject(0)
    except (ValueError, TypeError) as e:  # a cell the property cannot take
        done, output, row["message"] = 0, None, str(e)
    except Exception as e:  # anything else ends this case, not the rank's others (and not the gather)
        done, output, row["message"] = 0, None, "%s: %s" % (type(e).__name__, e)
    finally:
        vtkLogger.SetStderrVerbosity(verbosity)
        vtkOutputWindow.SetInstance(saved)
        simple.Delete(cloth)
    text = window.GetOutput()
    errors = source_messages(text, "ERROR")
    if done and not errors and output is not None and output.GetNumberOfPoints() > 0:
        row["status"] = "ok"
        row["message"] = "; ".join(source_messages(text, "Warning"))
        for column, value in field_outputs(output).items():
            # The fabric in use (kBending, ...) is reported under the property's own name.
            row[column + " (output)" if column in inputs else column] = value
    elif not row["message"]:
        row["message"] = "; ".join(errors) or "the source gave no output (%s)" % text.strip()[:300]
    row["wall_s"] = time.perf_counter() - start
    return row


def ranks():
    """(this rank, the number of ranks running the study). StudyError when
    pvbatch runs on several ranks without --symmetric: then only rank 0 runs
    this script, and it could not spread the cases."""
    controller = vtkMultiProcessController.GetGlobalController()
    size = controller.GetNumberOfProcesses() if controller else 1
    if size > 1 and not vtkProcessModule.GetProcessModule().GetSymmetricMPIMode():
        raise StudyError("pvbatch runs on %d ranks but this script on rank 0 only: start it with --symmetric "
                         "(mpiexec -n %d pvbatch --symmetric ...) so that every rank runs its share of the cases"
                         % (size, size))
    return (controller.GetLocalProcessId() if controller else 0), size


def print_progress(line):
    print(line, flush=True)


def run_study(names, cases, progress=print_progress):
    """Runs this rank's share of `cases` (read_cases), round-robin, printing a
    line per case with `progress`; gathers every rank's rows on rank 0. The
    rows in the cases' order on rank 0 (each a dict: see the module's text),
    None on the other ranks."""
    rank, size = ranks()
    mine = []
    for k in range(rank, len(cases), size):
        name, inputs = cases[k]
        row = run_case(name, {n: inputs.get(n, "") for n in names}, rank)
        row["index"] = k
        mine.append(row)
        outcome = "ok" if row["status"] == "ok" else "FAILED: " + row["message"]
        progress("[rank %d/%d] case %d/%d %s: %s (%.2f s)" % (rank, size, k + 1, len(cases), name, outcome,
                                                            row["wall_s"]))
    rows = gather(mine, rank, size)
    if rows is None:
        return None
    rows.sort(key=lambda r: r.pop("index"))
    return rows


def gather(rows, rank, size):
    """Every rank's rows on rank 0 (JSON through the MPI controller), None elsewhere."""
    if size == 1:
        return rows
    controller = vtkMultiProcessController.GetGlobalController()
    if rank != 0:
        data = json.dumps(rows).encode("utf-8")
        message = vtkUnsignedCharArray()
        message.SetNumberOfValues(len(data))
        for i, byte in enumerate(data):
            message.SetValue(i, byte)
        controller.Send(message, 0, GATHER_TAG)
        return None
    gathered = list(rows)
    for other in range(1, size):
        message = vtkUnsignedCharArray()
        controller.Receive(message, other, GATHER_TAG)
        gathered += json.loads(bytes(message.GetValue(i) for i in range(message.GetNumberOfValues())).decode("utf-8"))
    return gathered


def columns(names, rows):
    """The table's columns: case, the inputs, the result columns, then the
    outputs in the order the cases first give them."""
    fixed = [CASE] + list(names) + list(RESULT_COLUMNS)
    outputs = []
    for row in rows:
        outputs += [c for c in row if c not in fixed and c not in outputs]
    return fixed + outputs


def write_csv(names, rows, path):
    """The rows as CSV; numbers as Python writes them back exactly, an output a
    case does not have (a failed case's, or another scene's) empty."""
    header = columns(names, rows)
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        for row in rows:
            writer.writerow([repr(row[c]) if isinstance(row.get(c), float) else row.get(c, "") for c in header])


def results_table(names, rows):
    """The rows as a vtkTable: text columns as vtkStringArray, numbers as
    vtkDoubleArray (NaN where a case has none), rank as vtkIntArray."""
    result = vtkTable()
    for c in columns(names, rows):
        present = [row[c] for row in rows if c in row]
        numeric = c not in names and all(isinstance(v, (int, float)) for v in present)
        array = vtkIntArray() if c == "rank" else vtkDoubleArray() if numeric else vtkStringArray()
        array.SetName(c)
        array.SetNumberOfValues(len(rows))
        missing = math.nan if numeric else ""
        for k, row in enumerate(rows):
            value = row.get(c, missing)
            array.SetValue(k, value if numeric else str(value))
        result.AddColumn(array)
    return result
