"""The result of one run: what `usvtrack run` prints and writes, as Python data."""
import csv
import json
import os

import numpy

from . import _core


def read_timeseries(path):
    """timeseries.csv as {column: numpy array of float64}, in the file's column order.

    The file writes every number in its shortest exact form, so each array holds the doubles
    the run computed; an empty field (a signal without a value) reads as NaN.
    """
    with open(path, newline="") as f:
        header = next(csv.reader(f))
        has_rows = f.readline() != ""
    # A run that failed at its start writes the header alone.
    table = (numpy.genfromtxt(path, delimiter=",", skip_header=1, dtype=numpy.float64, ndmin=2) if has_rows
             else numpy.empty((0, len(header))))
    return {name: numpy.ascontiguousarray(table[:, i]) for i, name in enumerate(header)}


class Result:
    """One run.

    status, reason, failure: how it ended ("completed" or "failed"; the solver's flag, code,
        message and time when it failed), as summary.json says.
    metrics: every field of the result (docs/OUTPUTS.md), a 3-component one as a list of three
        (iae, itae: x, y, psi), an empty one as None; the run's doubles.
    events: the witness and time events, as summary.json's "events".
    summary: summary.json as a dict.
    timeseries: timeseries.csv as {column: numpy array}, or None when output.timeseries is off.
    controller, t_final, steps, rhs_evals, wall_s: what ran and what it cost.
    folder: where the files are, or None when the run wrote into a temporary folder.
    """

    def __init__(self, record, summary, timeseries, folder):
        self.controller = record["controller"]
        self.status = record["status"]
        self.reason = record["reason"]
        self.failure = record["failure"]
        self.metrics = record["metrics"]
        self.events = record["events"]
        self.t_final = record["t_final"]
        self.steps = record["steps"]
        self.rhs_evals = record["rhs_evals"]
        self.wall_s = record["wall_s"]
        self.summary = summary
        self.timeseries = timeseries
        self.folder = folder

    @classmethod
    def read(cls, record, folder, keep_folder):
        """The result of a run that wrote into folder, with its files read into memory."""
        _core.open_finished_folder(os.fspath(folder))  # another process may have taken it since the call ended
        with open(os.path.join(folder, "summary.json")) as f:
            summary = json.load(f)
        series_path = os.path.join(folder, "timeseries.csv")
        timeseries = read_timeseries(series_path) if os.path.exists(series_path) else None
        return cls(record, summary, timeseries, os.fspath(folder) if keep_folder else None)

    @property
    def completed(self):
        return self.status == "completed"

    def to_pandas(self):
        """The time series as a pandas.DataFrame (needs pandas; Debian: python3-pandas)."""
        if self.timeseries is None:
            raise ValueError("this run wrote no time series (output.timeseries = false)")
        try:
            import pandas
        except ImportError as e:
            raise ImportError("Result.to_pandas needs pandas (Debian: python3-pandas)") from e
        return pandas.DataFrame(self.timeseries)

    def __repr__(self):
        iae = ", ".join(f"{v:.6g}" for v in self.metrics["iae"])
        return f"<usvtrack.Result {self.controller}: {self.status} at t = {self.t_final:g} s; IAE = [{iae}]>"
