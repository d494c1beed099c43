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


_INTEGER_COLUMNS = None


def _integer_columns():
    global _INTEGER_COLUMNS
    if _INTEGER_COLUMNS is None:
        _INTEGER_COLUMNS = frozenset(_core._integer_columns())
    return _INTEGER_COLUMNS


def read_table(path):
    """A CSV table of a study (runs.csv) as {column: numpy array}: int64 for the columns that hold
    integers (index, member, steps, rhs_evals, tolerance_crossings_*: _core._integer_columns()) when
    every field is one, float64 where every field is a number or empty (NaN), else text."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    table = {}
    for i, name in enumerate(header):
        fields = [row[i] for row in body]
        if name in _integer_columns() and all(v.lstrip("-").isdigit() for v in fields):
            table[name] = numpy.array([int(v) for v in fields], dtype=numpy.int64)
            continue
        try:
            table[name] = numpy.array([float(v) if v != "" else numpy.nan for v in fields], dtype=numpy.float64)
        except ValueError:
            table[name] = numpy.array(fields, dtype=str)
    return table


class Study:
    """A finished study: runs (its rows of runs.csv, or of metrics.csv for a comparison, as
    {column: array}), the number of runs and of failed runs, folder (None when it ran in a
    temporary folder) and tables, the study's other tables by file name (a Monte Carlo study's
    statistics.csv and envelope.csv)."""

    def __init__(self, tally, runs, folder, tables=None):
        self.count = tally["runs"]
        self.failed = tally["failed"]
        self.runs = runs
        self.folder = folder
        self.tables = tables or {}

    def to_pandas(self):
        import pandas
        return pandas.DataFrame(self.runs)

    def __repr__(self):
        return f"<usvtrack.Study {self.count} runs, {self.failed} failed>"


def _folder_mode(force, resume):
    if force and resume:
        raise _core.ConfigError("resume=True and force=True exclude each other: resume continues the study in "
                                "out, force starts it afresh")
    return "resume" if resume else "replace" if force else "fresh"


def _read_study(tally, folder, table, other_tables, keep):
    _core.open_finished_folder(os.fspath(folder))  # another process may have taken it since the call ended
    tables = {name: read_table(os.path.join(folder, name)) for name in other_tables
              if os.path.exists(os.path.join(folder, name))}
    return Study(tally, read_table(os.path.join(folder, table)), os.fspath(folder) if keep else None, tables)


def _study(run, table, out, force, resume, figures, prefix, other_tables=()):
    """Runs a driver into out (None: a temporary folder) and reads its tables back; with figures,
    draws them into out/figures/ as the command draws them."""
    if out is None:
        if resume:
            raise _core.ConfigError("resume=True: a study resumes from its folder; allowed: out=DIR of the "
                                    "interrupted study")
        if figures:
            raise _core.ConfigError("figures=True: the figures are drawn into the study's folder; allowed: "
                                    "out=DIR, or draw your own from the returned arrays")
        with tempfile.TemporaryDirectory(prefix=prefix) as folder:
            tally = run(folder, "owned")
            return _read_study(tally, folder, table, other_tables, keep=False)
    folder = os.fspath(out)
    tally = run(folder, _folder_mode(force, resume))
    if figures:
        draw_figures(folder)
    return _read_study(tally, folder, table, other_tables, keep=True)


def draw_figures(folder, script=None):
    """Draws the figures of a study's or a run's folder into folder/figures/ (PNG and SVG) with
    scripts/plot.py, as the commands do. Returns the files drawn; raises usvtrack.IoError when the
    script fails (its log is folder/figures/plot.log) and RuntimeError when no Python with
    matplotlib and numpy is found."""
    folder = os.fspath(folder)
    reason = _core.draw_figures(folder, "" if script is None else os.fspath(script))
    if reason is not None:
        raise RuntimeError(f"figures of {folder} not drawn: {reason}")
    figures = os.path.join(folder, "figures")
    return sorted(os.path.join(figures, f) for f in os.listdir(figures) if f.endswith((".png", ".svg")))


def compare(scenario, controllers, out=None, force=False, resume=False, jobs=0, quiet=True, figures=False):
    """`usvtrack compare` of the scenario for each of controllers (names, or "name[key=value,...]"
    variants, as --controllers lists them): the same disturbance and initial state for each. Its
    rows are those of metrics.csv; table.md and one run folder per controller are in the folder.
    The other arguments are sweep()'s."""
    controllers = list(controllers)
    return _study(lambda folder, mode: _core.run_compare(scenario, controllers, folder, mode, jobs, quiet),
                  "metrics.csv", out, force, resume, figures, "usvtrack-compare-")


def sweep(scenario, grid, out=None, force=False, resume=False, jobs=0, quiet=True, figures=False):
    """`usvtrack sweep` of the scenario over grid {key: values} (the Cartesian product, as
    repeated --grid options; values a list, or a string in --grid's syntax). jobs: threads (0:
    every core). out: the study's folder (None: a temporary one, removed once runs.csv is read);
    force=True replaces what a usvtrack study wrote there; resume=True runs only the runs the
    journal of an interrupted study in out lacks (usvtrack.Interrupted says when). figures=True
    draws the command's figures into out/figures/."""
    grids = [_grid_item(key, values) for key, values in grid.items()]
    return _study(lambda folder, mode: _core.run_sweep(scenario, grids, folder, mode, jobs, quiet),
                  "runs.csv", out, force, resume, figures, "usvtrack-sweep-")


def montecarlo(scenario, seeds, first_seed=1, seed_key=None, out=None, force=False, resume=False, jobs=0,
               quiet=True, figures=False):
    """`usvtrack montecarlo`: seeds realizations of the scenario's disturbance, seeds first_seed ..
    first_seed + seeds - 1 of seed_key (None: <disturbance.type>.seed). Its runs are those of
    runs.csv; tables["statistics.csv"] holds the statistics of every metric (the settled fraction
    with its 95% interval, the Kaplan-Meier median settling time, means with 95% intervals,
    quantiles) and tables["envelope.csv"] the error envelope over the realizations. The other
    arguments are sweep()'s."""
    if isinstance(seeds, bool) or not isinstance(seeds, int):
        raise _core.ConfigError(f"seeds = {seeds!r}: allowed: a whole number of realizations, at least 1")
    if isinstance(first_seed, bool) or not isinstance(first_seed, int):
        raise _core.ConfigError(f"first_seed = {first_seed!r}: allowed: a whole number")
    key = "" if seed_key is None else str(seed_key)
    return _study(lambda folder, mode: _core.run_montecarlo(scenario, seeds, first_seed, key, folder, mode, jobs,
                                                            quiet),
                  "runs.csv", out, force, resume, figures, "usvtrack-montecarlo-",
                  other_tables=("statistics.csv", "envelope.csv"))


def ensemble(scenario, members, vary, design="random", seed=1, controllers=None, claims=(), out=None, force=False,
             resume=False, jobs=0, quiet=True, figures=False):
    """`usvtrack ensemble`: members members, each drawing the keys of vary ({key: "distribution"}, or
    "KEY ~ DISTRIBUTION" strings as --vary takes them: uniform(LOW, HIGH), normal(MEAN, SD[, LOW,
    HIGH]), lognormal(MU, SIGMA), choice(A, B, ...), integer(FIRST, LAST), sequence(FIRST); a
    3-vector key by component, "initial.eta.x") by design ("random", "lhs", "sobol", "saltelli": then
    members counts base points, members (k + 2) runs per controller for k drawn keys) from seed.
    controllers (names or "name[key=value,...]" variants): a paired comparison, every controller on
    each member's same draws and sea; claims ("A reduces iae_x by at least 10% against B") are
    judged. Its runs are those of runs.csv; tables["statistics.csv"] the statistics per controller,
    tables["comparison.csv"] the paired differences, ratios and win rates with their 95% intervals,
    tables["claims.csv"] the verdicts, tables["sensitivity.csv"] (design "saltelli") the first-order and
    total Sobol indices of every metric for every drawn key. The other arguments are sweep()'s."""
    if isinstance(members, bool) or not isinstance(members, int):
        raise _core.ConfigError(f"members = {members!r}: allowed: a whole number of members, at least 1")
    if isinstance(seed, bool) or not isinstance(seed, int):
        raise _core.ConfigError(f"seed = {seed!r}: allowed: a whole number")
    if isinstance(vary, dict):
        items = [f"{key} ~ {value}" for key, value in vary.items()]
    elif isinstance(vary, str):
        items = [vary]
    else:
        items = [str(v) for v in vary]
    names = [] if controllers is None else list(controllers)
    claim_texts = [claims] if isinstance(claims, str) else [str(c) for c in claims]
    return _study(lambda folder, mode: _core.run_ensemble(scenario, members, items, str(design), seed, names,
                                                          claim_texts, folder, mode, jobs, quiet),
                  "runs.csv", out, force, resume, figures, "usvtrack-ensemble-",
                  other_tables=("statistics.csv", "comparison.csv", "claims.csv", "sensitivity.csv"))
