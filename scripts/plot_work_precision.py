#!/usr/bin/python3
"""Work-precision figure of a `usvtrack work-precision` folder.

usage: scripts/plot_work_precision.py FOLDER [--out DIR] [--formats png,svg]

Reads FOLDER/work_precision.csv and draws, on log-log axes, the error against the reference
(max over the output grid of |eta - eta_ref|, left; relative IAE error, right) against the
number of right-hand-side evaluations, one line per method (CVODE BDF, CVODE Adams, each ARKODE
explicit Runge-Kutta pair, RK4), each point labelled with its rtol or step. Settings that failed are left out. Writes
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
PAIR_LABELS = {"bogacki_shampine_3": "Bogacki-Shampine 3(2)", "dormand_prince_5": "Dormand-Prince 5(4)",
               "fehlberg_8": "Fehlberg 8(7)"}
PAIR_MARKERS = {"bogacki_shampine_3": "v", "dormand_prince_5": "D", "fehlberg_8": "X"}


def line_key(row):
    """bdf, adams, rk4, or erk:PAIR (one line per explicit pair)."""
    pair = row.get("erk_pair", "")
    return "erk:" + pair if row["method"] == "erk" and pair else row["method"]


def label(key):
    if key.startswith("erk:"):
        pair = key[4:]
        return "ARKODE ERK " + PAIR_LABELS.get(pair, pair)
    return LABELS.get(key, key)


def marker(key):
    return PAIR_MARKERS.get(key[4:], "*") if key.startswith("erk:") else MARKERS.get(key, "*")


def read_points(path):
    lines = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            method = row["method"]
            if method == "reference" or row["status"] != "completed":
                continue
            setting = row["step"] if method == "rk4" else row["rtol"]
            lines.setdefault(line_key(row), []).append(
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

    fig, axes = plt.subplots(1, 2, figsize=(11, 5.2))
    panels = [(1, "max over the output grid of |eta - eta_ref| (m, rad)"), (2, "relative IAE error (largest DOF)")]
    for ax, (column, ylabel) in zip(axes, panels):
        order = ["bdf", "adams"] + sorted(k for k in lines if k.startswith("erk:")) + ["rk4"]
        for key in order:
            points = [p for p in lines.get(key, []) if p[column] > 0.0]
            if not points:
                continue
            xs = [p[0] for p in points]
            ys = [p[column] for p in points]
            ax.loglog(xs, ys, marker=marker(key), label=label(key))
            for x, y, p in zip(xs, ys, points):
                ax.annotate(p[3], (x, y), textcoords="offset points", xytext=(4, 4), fontsize=7)
        ax.set_xlabel("right-hand-side evaluations")
        ax.set_ylabel(ylabel)
        ax.grid(True, which="both", alpha=0.3)
    # One legend for both panels, below them, where it hides no point.
    handles, labels = axes[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=min(3, max(1, len(labels))), fontsize=8, frameon=False)
    fig.suptitle("Work-precision: %s" % os.path.basename(os.path.normpath(args.folder)))
    fig.tight_layout(rect=(0, 0.12, 1, 1))
    for fmt in args.formats.split(","):
        path = os.path.join(out, "work_precision." + fmt.strip())
        fig.savefig(path, dpi=150)
        print("wrote", path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
