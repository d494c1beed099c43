#!/usr/bin/python3
"""Every CSV table of a study loads with Python's csv module and pandas.read_csv as it is, a text cell
holding a ',' or a '"' quoted as RFC 4180 has it reads back exactly as it was written, and a table with no
such cell loads with numpy.genfromtxt(names=True, delimiter=',') too (docs/OUTPUTS.md, "CSV tables").

usage: load_tables.py USVTRACK SOURCE_DIR

Writes a sweep with a 3-vector grid key and a run that fails with commas in its reason, a comparison with
a controller variant whose label has commas, a sweep over wave files whose paths have quotes and a comma,
a Monte Carlo study and an ensemble comparing a controller with that variant; loads each table with the csv module and pandas and checks that every record has
the header's number of cells, that the numbers read back as numbers and the texts as the texts the run
folders' summary.json and the command line hold.
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
import pandas as pd

cli, source = sys.argv[1], sys.argv[2]
work = tempfile.mkdtemp(prefix="usvtrack-load-tables-")
paper51 = os.path.join(source, "configs", "paper-5.1.ini")
paper52 = os.path.join(source, "configs", "paper-5.2.ini")
problems = []


def run(*args, ok=(0,)):
    r = subprocess.run([cli] + list(args), capture_output=True, text=True, cwd=work)
    if r.returncode not in ok:
        sys.exit("usvtrack %s exited %d:\n%s%s" % (" ".join(args), r.returncode, r.stdout, r.stderr))


def summary(folder):
    with open(os.path.join(work, folder, "summary.json")) as f:
        return json.load(f)


# Run 1 fails: one solver step per output interval (CV_TOO_MUCH_WORK, whose message has commas).
run("sweep", "--config", paper51, "--controller", "pt-ntsmc", "--grid", "initial.eta=-1,-2,-pi/6;-0.5,-6,pi/6",
    "--grid", "solver.max_steps=100000,1", "--set", "simulation.duration=0.3", "--set", "output.timeseries=false",
    "--no-figures", "--quiet", "--out", os.path.join(work, "sweep"), ok=(1,))
variant = "ftsmc[anti_windup=clamp,integral_limit=(1,1,0.5)]"
run("compare", "--config", paper52, "--controllers", "ftsmc," + variant,
    "--set", "simulation.duration=0.3", "--no-figures", "--quiet", "--out", os.path.join(work, "compare"))
# Two small seas in files whose names hold quotes (a grid value cannot hold a ',').
seas = ['sea "one".csv', 'sea ""two"" \'b\'.csv']
for seed, name in enumerate(seas, start=1):
    run("waves", "--config", paper52, "--seed", str(seed), "--set", "waves.frequency_bands=4", "--set",
        "waves.directions=3", "--export", name)
run("sweep", "--config", paper52, "--controller", "pt-ntsmc", "--grid", "waves.file=" + ",".join(seas),
    "--set", "simulation.duration=0.2", "--set", "output.timeseries=false", "--no-figures", "--quiet",
    "--out", os.path.join(work, "seas"))
run("montecarlo", "--config", paper52, "--seeds", "3", "--set", "simulation.duration=0.5", "--no-figures", "--quiet",
    "--out", os.path.join(work, "mc"))

run("ensemble", "--config", paper52, "--members", "2", "--vary", "initial.eta.x ~ uniform(-2, 2)", "--vary",
    "waves.seed ~ sequence(3)", "--controllers", "ftsmc," + variant, "--claim",
    variant + " reduces iae_x by at least 1% against ftsmc", "--set", "simulation.duration=0.3", "--no-figures",
    "--quiet", "--out", os.path.join(work, "ensemble"))

tables = ["ensemble/runs.csv", "ensemble/statistics.csv", "ensemble/comparison.csv", "ensemble/claims.csv",
          "sweep/runs.csv", "sweep/timings.csv", "compare/metrics.csv", "compare/timings.csv", "seas/runs.csv",
          "mc/runs.csv", "mc/statistics.csv", "mc/envelope.csv", "mc/runs/0/errors.csv"]
# The tables none of whose texts holds a ',' or a '"': numpy.genfromtxt, which does not read quotes, loads them.
unquoted = ["sweep/timings.csv", "mc/runs.csv", "mc/statistics.csv", "mc/envelope.csv",
            "mc/runs/0/errors.csv"]
for name in tables:
    path = os.path.join(work, name)
    with open(path, newline="") as f:
        records = list(csv.reader(f))
    header = records[0]
    for n, record in enumerate(records[1:], start=2):
        if len(record) != len(header):
            problems.append("%s record %d: %d cells, the header has %d" % (name, n, len(record), len(header)))
    with open(path) as f:
        quoted = '"' in f.read()
    if quoted == (name in unquoted):
        problems.append("%s: %s" % (name, "a quoted cell where none was expected" if quoted else "no quoted cell"))
    if name in unquoted:
        try:
            a = np.genfromtxt(path, names=True, delimiter=",", dtype=None, encoding="utf-8")
            if len(a.dtype.names) != len(header):
                problems.append("%s: numpy reads %d columns of %d" % (name, len(a.dtype.names), len(header)))
        except Exception as e:  # noqa: BLE001 - any failure to load is the finding
            problems.append("%s: numpy.genfromtxt failed: %s" % (name, e))
    try:
        frame = pd.read_csv(path)
        if list(frame.columns) != header:
            problems.append("%s: pandas reads the columns %s" % (name, list(frame.columns)))
        if len(frame) != len(records) - 1:
            problems.append("%s: pandas reads %d rows of %d" % (name, len(frame), len(records) - 1))
    except Exception as e:  # noqa: BLE001
        problems.append("%s: pandas.read_csv failed: %s" % (name, e))


def texts(name, column):
    """The column as the csv module and as pandas read it."""
    path = os.path.join(work, name)
    with open(path, newline="") as f:
        by_csv = [row[column] for row in csv.DictReader(f)]
    by_pandas = list(pd.read_csv(path, dtype=str, keep_default_na=False)[column])
    return by_csv, by_pandas


def same_texts(name, column, expected):
    for reader, got in zip(("csv", "pandas"), texts(name, column)):
        if got != expected:
            problems.append("%s: %s reads the column %s as %r, written %r" % (name, reader, column, got, expected))


runs = pd.read_csv(os.path.join(work, "sweep", "runs.csv"))
if runs["initial.eta.psi"].dtype.kind != "f" or abs(runs["initial.eta.psi"][0] + 0.5235987755982988) > 1e-15:
    problems.append("sweep/runs.csv: initial.eta.psi is not the number -pi/6: %s" % list(runs["initial.eta.psi"]))
if runs["status"][1] != "failed" or "CV_TOO_MUCH_WORK" not in runs["reason"][1] or "," not in runs["reason"][1]:
    problems.append("sweep/runs.csv: run 1 is not the failed run with its reason and its commas: %s" % list(runs["reason"]))
if not np.isnan(runs["iae_x"][1]) or np.isnan(runs["iae_x"][0]):
    problems.append("sweep/runs.csv: a failed run's metrics must be empty, a completed run's numbers")
# The reasons read back as summary.json holds them, commas included.
same_texts("sweep/runs.csv", "reason",
           [summary(os.path.join("sweep", "runs", str(i))).get("failure_reason", "") for i in range(len(runs))])
# The variant's label, commas included, as it was given.
same_texts("compare/metrics.csv", "run", ["ftsmc", variant])
same_texts("ensemble/runs.csv", "variant", ["ftsmc", variant] * 2)
same_texts("ensemble/comparison.csv", "b", [variant] * len(pd.read_csv(os.path.join(work, "ensemble", "comparison.csv"))))
same_texts("ensemble/claims.csv", "claim", [variant + " reduces iae_x by at least 1% against ftsmc"])
# The paths, quotes included, as the runs read them.
same_texts("seas/runs.csv", "waves.file", seas)
same_texts("seas/runs.csv", "waves.file",
           [summary(os.path.join("seas", "runs", str(i)))["scenario"]["waves.file"] for i in range(len(seas))])

if problems:
    print("\n".join(problems))
    sys.exit(1)
print("%d tables load with the csv module and pandas, %d with numpy too" % (len(tables), len(unquoted)))
