"""The study drivers from Python: the same studies, files and numbers as the command line's."""
import csv
import os
import tempfile

import numpy

from . import _core


def _grid_item(key, values):
    """A grid axis as `--grid` takes it: a string as written ("1:0.5:3"), else the values
    joined, vectors by ';' and their components by ','."""
    if isinstance(values, str):
        return f"{key}={values}"
    texts = []
    vectors = any(isinstance(v, (list, tuple)) for v in values)
    for v in values:
        if isinstance(v, (list, tuple)):
            texts.append(",".join(_number_text(c) for c in v))
        else:
            texts.append(_number_text(v))
    return f"{key}={(';' if vectors else ',').join(texts)}"


def _number_text(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    return repr(value) if isinstance(value, (int, float)) else str(value)


def read_table(path):
    """A CSV table of a study (runs.csv) as {column: numpy array}: float64 where every field of the
    column is a number or empty (NaN), else text."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    table = {}
    for i, name in enumerate(header):
        fields = [row[i] for row in body]
        try:
            table[name] = numpy.array([float(v) if v != "" else numpy.nan for v in fields], dtype=numpy.float64)
        except ValueError:
            table[name] = numpy.array(fields, dtype=str)
    return table


class Study:
    """A finished study: runs (its rows of runs.csv, or of metrics.csv for a comparison, as
    {column: array}), the number of runs and of failed runs, and folder (None when it ran in a
    temporary folder)."""

    def __init__(self, tally, runs, folder):
        self.count = tally["runs"]
        self.failed = tally["failed"]
        self.runs = runs
        self.folder = folder

    def to_pandas(self):
        import pandas
        return pandas.DataFrame(self.runs)

    def __repr__(self):
        return f"<usvtrack.Study {self.count} runs, {self.failed} failed>"


def _study(run, table, out, force, prefix):
    """Runs a driver into out (None: a temporary folder) and reads its table back."""
    if out is None:
        with tempfile.TemporaryDirectory(prefix=prefix) as folder:
            tally = run(folder, "owned")
            return Study(tally, read_table(os.path.join(folder, table)), None)
    folder = os.fspath(out)
    tally = run(folder, "replace" if force else "fresh")
    return Study(tally, read_table(os.path.join(folder, table)), folder)


def compare(scenario, controllers, out=None, force=False, jobs=0, quiet=True):
    """`usvtrack compare` of the scenario for each of controllers (names, or "name[key=value,...]"
    variants, as --controllers lists them): the same disturbance and initial state for each. Its
    rows are those of metrics.csv; table.md and one run folder per controller are in the folder."""
    controllers = list(controllers)
    return _study(lambda folder, mode: _core.run_compare(scenario, controllers, folder, mode, jobs, quiet),
                  "metrics.csv", out, force, "usvtrack-compare-")


def sweep(scenario, grid, out=None, force=False, jobs=0, quiet=True):
    """`usvtrack sweep` of the scenario over grid {key: values} (the Cartesian product, as
    repeated --grid options; values a list, or a string in --grid's syntax). jobs: threads (0:
    every core). out: the study's folder (None: a temporary one, removed once runs.csv is read)."""
    grids = [_grid_item(key, values) for key, values in grid.items()]
    return _study(lambda folder, mode: _core.run_sweep(scenario, grids, folder, mode, jobs, quiet),
                  "runs.csv", out, force, "usvtrack-sweep-")
