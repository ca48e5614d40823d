"""pvpython: the study helper's reading of cases (Data/examples/cloth_study.py),
one process. A cases file the study cannot run (an unknown or information-only
column, no case column, a result column's name, two cases of one name, a row
too long) is refused naming the problem; a cell a property cannot take is
that case's failure, naming the property; an empty cell keeps the default;
a case runs to its Duration and reports the source's field data."""
import os
import sys
import tempfile

import ClothTestSupport as support

support.load_plugin()
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Data", "examples"))
import cloth_study  # noqa: E402

checks = support.Checks()


def refused(text, expected):
    with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
        f.write(text)
    try:
        cloth_study.read_cases(f.name)
        checks.check(False, "refused: %r" % text)
    except cloth_study.StudyError as e:
        checks.check(expected in str(e), "%r: the error says %r, got %r" % (text, expected, str(e)))
    finally:
        os.unlink(f.name)


refused("case,Foo\na,1\n", "no property 'Foo' of the Cloth Simulation source")
refused("case,StepsComputed\na,1\n", "no property 'StepsComputed'")  # information only
refused("C0\n1000\n", "needs one column 'case'")
refused("case,status\na,ok\n", "status name result columns")
refused("case,C0\na,1\na,2\n", "two cases have the same name")
refused("case,C0\na,1,2\n", "case 1 has 3 cells, the header 2")
refused("case,Obstacles\na,1\n", "Obstacles is the source's input")
refused("# only a comment\n", "no header and no cases")

with tempfile.NamedTemporaryFile("w", suffix=".csv", delete=False) as f:
    f.write("# comment\ncase,Resolution,C0\nsmall,9 9,\n,5 5,500\n")
names, cases = cloth_study.read_cases(f.name)
os.unlink(f.name)
checks.check(names == ["Resolution", "C0"], "the property columns: %r" % names)
checks.check(cases == [("small", {"Resolution": "9 9", "C0": ""}), ("case 2", {"Resolution": "5 5", "C0": "500"})],
             "the cases, an unnamed one numbered: %r" % cases)

base = {"Scene": "Hanging Cloth", "Resolution": "9 9", "Spacing": "0.125", "Duration": "0.08", "OutputInterval": "0.04"}
for cell, expected in [({"Resolution": "9"}, "Resolution takes 2 values, got '9'"),
                       ({"Resolution": "9 x"}, "Resolution expects an integer, got 'x'"),
                       ({"C0": "soft"}, "C0 expects a number, got 'soft'"),
                       ({"Scene": "Hanging"}, "Scene: 'Hanging' is not one of Hanging Cloth, "),
                       ({"MaterialFile": "/nonexistent/fabric.kes"}, "MaterialFile: /nonexistent/fabric.kes: cannot open"),
                       ({"Duration": "-1"}, "Duration must be a finite number > 0 (got -1)")]:
    row = cloth_study.run_case("bad", dict(base, **cell))
    checks.check(row["status"] == "failed" and expected in row["message"],
                 "%r: failed saying %r, got %r %r" % (cell, expected, row["status"], row["message"]))
    checks.check("StepCount" not in row, "%r: no outputs" % cell)

row = cloth_study.run_case("good", dict(base, C0="", Integrator=""))  # empty: the defaults
checks.check(row["status"] == "ok" and row["message"] == "", "a good case runs: %r" % row["message"])
checks.check(row.get("SimulationTime") == 0.08, "to its Duration: %r" % row.get("SimulationTime"))
checks.check(isinstance(row.get("StepCount"), int) and row["StepCount"] > 0, "StepCount, an integer: %r"
             % row.get("StepCount"))
checks.check(row.get("kBending Weft") is not None and row.get("Integrator (output)") == "Implicit Euler (Newton)",
             "a pair by component, an output named as an input apart: %r" % sorted(row))
checks.finish()
