#!/usr/bin/python3
"""Every CSV table of a study loads with numpy.genfromtxt(names=True, delimiter=',') and with
pandas.read_csv as it is (docs/OUTPUTS.md, "CSV tables").

usage: load_tables.py USVTRACK SOURCE_DIR

Writes a sweep with a 3-vector grid key and a run that fails with a comma in its reason, a
comparison with a controller variant, and a Monte Carlo study; loads each table both ways and checks
that every row has the header's number of cells, that the numbers read back as numbers and the
failed run's reason as text.
"""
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
    r = subprocess.run([cli] + list(args), capture_output=True, text=True)
    if r.returncode not in ok:
        sys.exit("usvtrack %s exited %d:\n%s%s" % (" ".join(args), r.returncode, r.stdout, r.stderr))


# Run 1 fails: one solver step per output interval (CV_TOO_MUCH_WORK, whose message has commas).
run("sweep", "--config", paper51, "--controller", "pt-ntsmc", "--grid", "initial.eta=-1,-2,-pi/6;-0.5,-6,pi/6",
    "--grid", "solver.max_steps=100000,1", "--set", "simulation.duration=0.3", "--set", "output.timeseries=false",
    "--no-figures", "--quiet", "--out", os.path.join(work, "sweep"), ok=(1,))
run("compare", "--config", paper52, "--controllers", "ftsmc,ftsmc[anti_windup=clamp,integral_limit=(1,1,0.5)]",
    "--set", "simulation.duration=0.3", "--no-figures", "--quiet", "--out", os.path.join(work, "compare"))
run("montecarlo", "--config", paper52, "--seeds", "3", "--set", "simulation.duration=0.5", "--no-figures", "--quiet",
    "--out", os.path.join(work, "mc"))

tables = ["sweep/runs.csv", "sweep/timings.csv", "compare/metrics.csv", "compare/timings.csv", "mc/runs.csv",
          "mc/statistics.csv", "mc/envelope.csv", "mc/runs/0/errors.csv"]
for name in tables:
    path = os.path.join(work, name)
    with open(path) as f:
        header = f.readline().rstrip("\n").split(",")
        for n, line in enumerate(f, start=2):
            if len(line.rstrip("\n").split(",")) != len(header):
                problems.append("%s line %d: %d cells, the header has %d" % (name, n, len(line.split(",")), len(header)))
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
    except Exception as e:  # noqa: BLE001
        problems.append("%s: pandas.read_csv failed: %s" % (name, e))

runs = pd.read_csv(os.path.join(work, "sweep", "runs.csv"))
if runs["initial.eta.psi"].dtype.kind != "f" or abs(runs["initial.eta.psi"][0] + 0.5235987755982988) > 1e-15:
    problems.append("sweep/runs.csv: initial.eta.psi is not the number -pi/6: %s" % list(runs["initial.eta.psi"]))
if runs["status"][1] != "failed" or "CV_TOO_MUCH_WORK" not in runs["reason"][1]:
    problems.append("sweep/runs.csv: run 1 is not the failed run with its reason: %s" % list(runs["reason"]))
if not np.isnan(runs["iae_x"][1]) or np.isnan(runs["iae_x"][0]):
    problems.append("sweep/runs.csv: a failed run's metrics must be empty, a completed run's numbers")
numeric = np.genfromtxt(os.path.join(work, "sweep", "runs.csv"), names=True, delimiter=",")
if not np.isfinite(numeric["iae_x"][0]) or numeric["censored_x"][0] not in (0.0, 1.0):
    problems.append("sweep/runs.csv: numpy's default float read loses iae_x or censored_x")
compare = pd.read_csv(os.path.join(work, "compare", "metrics.csv"))
if len(compare) != 2 or not compare["run"][1].startswith("ftsmc[anti_windup=clamp"):
    problems.append("compare/metrics.csv: the variant's row: %s" % list(compare["run"]))

if problems:
    print("\n".join(problems))
    sys.exit(1)
print("%d tables load with numpy and pandas" % len(tables))
