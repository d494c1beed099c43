#!/usr/bin/python3
"""Work-precision figure of a `usvtrack work-precision` folder.

usage: scripts/plot_work_precision.py FOLDER [--out DIR] [--formats png,svg]

Reads FOLDER/work_precision.csv and draws, on log-log axes, the error against the reference
(max over the output grid of |eta - eta_ref|, left; relative IAE error, right) against the
number of right-hand-side evaluations, one line per method (CVODE BDF, CVODE Adams, RK4), each
point labelled with its rtol or step. Settings that failed are left out. Writes
FOLDER/figures/work_precision.{png,svg} (or --out). Needs python3-matplotlib.
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

LABELS = {"bdf": "CVODE BDF", "adams": "CVODE Adams", "rk4": "RK4 (fixed step)"}
MARKERS = {"bdf": "o", "adams": "s", "rk4": "^"}


def read_points(path):
    lines = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            method = row["method"]
            if method == "reference" or row["status"] != "completed":
                continue
            setting = row["step"] if method == "rk4" else row["rtol"]
            lines.setdefault(method, []).append(
                (float(row["rhs_evals"]), float(row["max_eta_error"]), float(row["iae_relative_error"]), setting))
    for points in lines.values():
        points.sort(key=lambda p: -float(p[3]))  # coarse to fine setting, as the line runs
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder")
    parser.add_argument("--out", help="figure folder (default FOLDER/figures)")
    parser.add_argument("--formats", default="png,svg")
    args = parser.parse_args()
    csv_path = os.path.join(args.folder, "work_precision.csv")
    if not os.path.exists(csv_path):
        print("plot_work_precision.py: %s does not exist" % csv_path, file=sys.stderr)
        return 2
    lines = read_points(csv_path)
    if not lines:
        print("plot_work_precision.py: no completed setting in %s" % csv_path, file=sys.stderr)
        return 1
    out = args.out or os.path.join(args.folder, "figures")
    os.makedirs(out, exist_ok=True)

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5))
    panels = [(1, "max over the output grid of |eta - eta_ref| (m, rad)"), (2, "relative IAE error (largest DOF)")]
    for ax, (column, ylabel) in zip(axes, panels):
        for method in ("bdf", "adams", "rk4"):
            points = [p for p in lines.get(method, []) if p[column] > 0.0]
            if not points:
                continue
            xs = [p[0] for p in points]
            ys = [p[column] for p in points]
            ax.loglog(xs, ys, marker=MARKERS[method], label=LABELS[method])
            for x, y, p in zip(xs, ys, points):
                ax.annotate(p[3], (x, y), textcoords="offset points", xytext=(4, 4), fontsize=7)
        ax.set_xlabel("right-hand-side evaluations")
        ax.set_ylabel(ylabel)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.suptitle("Work-precision: %s" % os.path.basename(os.path.normpath(args.folder)))
    fig.tight_layout()
    for fmt in args.formats.split(","):
        path = os.path.join(out, "work_precision." + fmt.strip())
        fig.savefig(path, dpi=150)
        print("wrote", path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
